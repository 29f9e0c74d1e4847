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
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bitstream/byte_io.h"
#include "common/file_io.h"
#include "sww.h"

namespace {

std::vector<uint8_t> dump(const sww::Status& status, bool done,
                          const std::vector<glm::dvec3>& positions,
                          const std::vector<sww::Triangle>& triangles,
                          const std::vector<uint8_t>& labels) {
  const std::string json = nlohmann::json{
      {"code", sww::status_code_name(status.code())},
      {"message", status.message()},
      {"done", done},
      {"vertices", positions.size()},
      {"triangles", triangles.size()},
      {"labels",
       labels.size()}}.dump();
  sww::ByteWriter out;
  out.put_u32(static_cast<uint32_t>(json.size()));
  out.put_bytes(reinterpret_cast<const uint8_t*>(json.data()), json.size());
  for (const glm::dvec3& p : positions) {
    for (int k = 0; k < 3; ++k) out.put_f64(p[k]);
  }
  for (const sww::Triangle& t : triangles) {
    for (uint32_t v : t) out.put_u32(v);
  }
  out.put_bytes(labels);
  return out.take();
}

int usage() {
  std::fprintf(stderr,
               "usage: sww_decode_dump [--stream] [--sharpen auto|on|off] IN.swg OUT.bin\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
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
