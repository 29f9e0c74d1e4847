// Whole-file reads and atomic (temporary file + rename) writes.
#include "common/file_io.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace sww {
namespace {

std::string temporary_name(const std::string& path) {
  // Same folder, so that the rename stays on one file system; pid plus a counter keeps
  // concurrent writers apart.
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" +
         std::to_string(counter++);
}

}  // namespace

Result<std::vector<uint8_t>> read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return Status(StatusCode::kIoError, path + ": is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return Status(StatusCode::kIoError, path + ": cannot open: " + std::strerror(errno));
  }
  std::vector<uint8_t> bytes;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) return Status(StatusCode::kIoError, path + ": cannot determine the file size");
  in.seekg(0, std::ios::beg);
  bytes.resize(static_cast<size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    return Status(StatusCode::kIoError, path + ": read failed");
  }
  return bytes;
}

Status write_file_atomic(const std::string& path, const std::vector<uint8_t>& bytes) {
  // Messages name the user's file first, the temporary one after.
  return write_file_atomic(path, [&path, &bytes](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      return Status(StatusCode::kIoError, path + ": cannot create the temporary file " + tmp +
                                              ": " + std::strerror(errno));
    }
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) return Status(StatusCode::kIoError, path + ": write failed (to " + tmp + ")");
    return Status::ok();
  });
}

Status write_file_atomic(const std::string& path,
                         const std::function<Status(const std::string& tmp_path)>& write_to) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return Status(StatusCode::kIoError, path + ": is a directory");
  }
  const std::string tmp = temporary_name(path);
  Status status = write_to(tmp);
  if (status.is_ok() && std::rename(tmp.c_str(), path.c_str()) != 0) {
    status =
        Status(StatusCode::kIoError, path + ": cannot replace the file: " + std::strerror(errno));
  }
  if (!status.is_ok()) std::filesystem::remove(tmp, ec);
  return status;
}

}  // namespace sww
