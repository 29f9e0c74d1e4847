// sww_decode_dump: what the native decoder makes of a file, in the form the WebAssembly
// decoder's tests (web/test/) compare with byte for byte.
//
//   sww_decode_dump [--stream] [--sharpen auto|on|off] IN.swg OUT.bin
//
// Whole (default): decode_swg(), as `swingwrapper decode`. --stream: one StreamDecoder fed the
// whole file, and its lists (positions with the vertices of hole faces, labels); "done" says
// whether the file was complete (a truncated file is no error to a stream).
// OUT.bin: a little-endian uint32 n, then n bytes of JSON {"code", "message", "done", "vertices",
// "triangles", "labels"}, then the positions as doubles, the indices as uint32, the labels as
// bytes. A file the decoder refuses gives its code and message and no lists.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "common/file_io.h"
#include "sww.h"

namespace {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

template <class T>
void append(std::vector<uint8_t>& out, const T* data, size_t count) {
  const auto* bytes = reinterpret_cast<const uint8_t*>(data);
  out.insert(out.end(), bytes, bytes + count * sizeof(T));
}

std::vector<uint8_t> dump(const sww::Status& status, bool done,
                          const std::vector<glm::dvec3>& positions,
                          const std::vector<sww::Triangle>& triangles,
                          const std::vector<uint8_t>& labels) {
  const std::string json =
      std::string("{\"code\":") + json_string(sww::status_code_name(status.code())) +
      ",\"message\":" + json_string(status.message()) + ",\"done\":" + (done ? "true" : "false") +
      ",\"vertices\":" + std::to_string(positions.size()) +
      ",\"triangles\":" + std::to_string(triangles.size()) +
      ",\"labels\":" + std::to_string(labels.size()) + "}";
  std::vector<uint8_t> out;
  const auto n = static_cast<uint32_t>(json.size());
  const uint8_t length[4] = {static_cast<uint8_t>(n), static_cast<uint8_t>(n >> 8),
                             static_cast<uint8_t>(n >> 16), static_cast<uint8_t>(n >> 24)};
  append(out, length, 4);
  append(out, json.data(), json.size());
  append(out, &positions.data()->x, 3 * positions.size());
  append(out, triangles.data()->data(), 3 * triangles.size());
  append(out, labels.data(), labels.size());
  return out;
}

int usage() {
  std::fprintf(stderr,
               "usage: sww_decode_dump [--stream] [--sharpen auto|on|off] IN.swg OUT.bin\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  static_assert(sizeof(glm::dvec3) == 3 * sizeof(double));
  bool stream = false;
  sww::DecodeOptions options;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--stream") {
      stream = true;
    } else if (arg == "--sharpen" && i + 1 < argc) {
      const std::string mode = argv[++i];
      if (mode == "on")
        options.sharpen = sww::SharpenMode::kOn;
      else if (mode == "off")
        options.sharpen = sww::SharpenMode::kOff;
      else if (mode != "auto")
        return usage();
    } else {
      files.push_back(arg);
    }
  }
  if (files.size() != 2) return usage();
  sww::Result<std::vector<uint8_t>> file = sww::read_file(files[0]);
  if (!file) {
    std::fprintf(stderr, "sww_decode_dump: %s\n", file.status().message().c_str());
    return 1;
  }
  std::vector<uint8_t> out;
  if (stream) {
    sww::StreamDecoder decoder(options);
    const sww::Status status = decoder.feed(file->data(), file->size());
    out = status.is_ok() ? dump(status, decoder.done(), decoder.positions(), decoder.triangles(),
                                decoder.labels())
                         : dump(status, false, {}, {}, {});
  } else {
    sww::Result<sww::IndexedMesh> mesh = sww::decode_swg(*file, options);
    out = mesh ? dump(sww::Status::ok(), true, mesh->positions, mesh->triangles, {})
               : dump(mesh.status(), false, {}, {}, {});
  }
  const sww::Status saved = sww::write_file_atomic(files[1], out);
  if (!saved.is_ok()) {
    std::fprintf(stderr, "sww_decode_dump: %s\n", saved.message().c_str());
    return 1;
  }
  return 0;
}
