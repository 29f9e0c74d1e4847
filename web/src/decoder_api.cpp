// The C interface of the WebAssembly decoder, which web/src/swingwrapper.js wraps: one
// StreamDecoder per handle (core/codec/stream_decoder.h, the same code as the native decoder),
// an input buffer that JavaScript fills before each feed, and pointers into the decoded lists
// for JavaScript to copy from.
#include <emscripten/emscripten.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "codec/stream_decoder.h"

namespace {

struct WebDecoder {
  explicit WebDecoder(const sww::DecodeOptions& options) : decoder(options) {}

  sww::StreamDecoder decoder;
  std::vector<uint8_t> input;  // the next chunk, written by JavaScript
  sww::Status status;          // of the last feed (sticky, as the decoder's)
};

// A whole file decoded by decode_swg(), as `swingwrapper decode` does: the mesh without the
// vertices of faces that close holes.
struct WebMesh {
  sww::IndexedMesh mesh;
  sww::Status status;
  int mode = 0;  // as sww_decoder_mode()
};

// Positions are 3 doubles and faces 3 indices, packed: the decoder's own lists are handed out.
static_assert(sizeof(glm::dvec3) == 3 * sizeof(double));
static_assert(sizeof(sww::Triangle) == 3 * sizeof(uint32_t));

// sharpen: 0 as the file says, 1 always, 2 never (sww::SharpenMode).
sww::DecodeOptions decode_options(int sharpen) {
  sww::DecodeOptions options;
  if (sharpen == 1) options.sharpen = sww::SharpenMode::kOn;
  if (sharpen == 2) options.sharpen = sww::SharpenMode::kOff;
  return options;
}

}  // namespace

extern "C" {

// A stream decoder; `sharpen` as decode_options().
EMSCRIPTEN_KEEPALIVE WebDecoder* sww_decoder_create(int sharpen) {
  return new WebDecoder(decode_options(sharpen));
}

EMSCRIPTEN_KEEPALIVE void sww_decoder_destroy(WebDecoder* d) {
  delete d;
}

// A buffer of `size` bytes for the next chunk (valid until the next call on this handle).
EMSCRIPTEN_KEEPALIVE uint8_t* sww_decoder_input(WebDecoder* d, size_t size) {
  d->input.resize(size);
  return d->input.data();
}

// Feeds the first `size` bytes of the input buffer; returns the StatusCode (0: fine so far).
EMSCRIPTEN_KEEPALIVE int sww_decoder_feed(WebDecoder* d, size_t size) {
  if (size > d->input.size()) size = d->input.size();
  d->status = d->decoder.feed(d->input.data(), size);
  return static_cast<int>(d->status.code());
}

EMSCRIPTEN_KEEPALIVE const char* sww_decoder_error(const WebDecoder* d) {
  return d->status.message().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* sww_decoder_error_code(const WebDecoder* d) {
  return sww::status_code_name(d->status.code());
}
EMSCRIPTEN_KEEPALIVE int sww_decoder_done(const WebDecoder* d) {
  return d->decoder.done() ? 1 : 0;
}
// 0 before the header is in, then 1 + ContainerMode: 1 lossless, 2 SwingWrapper.
EMSCRIPTEN_KEEPALIVE int sww_decoder_mode(const WebDecoder* d) {
  return d->decoder.total_bytes() == 0 ? 0 : 1 + static_cast<int>(d->decoder.mode());
}
EMSCRIPTEN_KEEPALIVE double sww_decoder_bytes_received(const WebDecoder* d) {
  return static_cast<double>(d->decoder.bytes_received());
}
EMSCRIPTEN_KEEPALIVE double sww_decoder_total_bytes(const WebDecoder* d) {
  return static_cast<double>(d->decoder.total_bytes());
}
EMSCRIPTEN_KEEPALIVE double sww_decoder_expected_triangles(const WebDecoder* d) {
  return static_cast<double>(d->decoder.expected_triangles());
}

EMSCRIPTEN_KEEPALIVE size_t sww_decoder_num_vertices(const WebDecoder* d) {
  return d->decoder.positions().size();
}
EMSCRIPTEN_KEEPALIVE const double* sww_decoder_positions(const WebDecoder* d) {
  return d->decoder.positions().empty() ? nullptr : &d->decoder.positions()[0].x;
}
EMSCRIPTEN_KEEPALIVE size_t sww_decoder_num_triangles(const WebDecoder* d) {
  return d->decoder.triangles().size();
}
EMSCRIPTEN_KEEPALIVE const uint32_t* sww_decoder_indices(const WebDecoder* d) {
  return d->decoder.triangles().empty() ? nullptr : d->decoder.triangles()[0].data();
}
EMSCRIPTEN_KEEPALIVE size_t sww_decoder_num_labels(const WebDecoder* d) {
  return d->decoder.labels().size();
}
EMSCRIPTEN_KEEPALIVE const uint8_t* sww_decoder_labels(const WebDecoder* d) {
  return d->decoder.labels().data();
}

// Decodes the `size` bytes at `data` (from malloc) as one file.
EMSCRIPTEN_KEEPALIVE WebMesh* sww_decode(int sharpen, const uint8_t* data, size_t size) {
  auto* out = new WebMesh;
  sww::Result<sww::IndexedMesh> mesh = sww::decode_swg(data, size, decode_options(sharpen));
  if (mesh.is_ok()) {
    out->mesh = std::move(*mesh);
    sww::Result<sww::ContainerHeader> header = sww::parse_container_header(data, size);
    if (header.is_ok()) out->mode = 1 + static_cast<int>(header->mode);
  } else {
    out->status = mesh.status();
  }
  return out;
}
EMSCRIPTEN_KEEPALIVE void sww_mesh_destroy(WebMesh* m) {
  delete m;
}
EMSCRIPTEN_KEEPALIVE int sww_mesh_status(const WebMesh* m) {
  return static_cast<int>(m->status.code());
}
EMSCRIPTEN_KEEPALIVE const char* sww_mesh_error(const WebMesh* m) {
  return m->status.message().c_str();
}
EMSCRIPTEN_KEEPALIVE const char* sww_mesh_error_code(const WebMesh* m) {
  return sww::status_code_name(m->status.code());
}
EMSCRIPTEN_KEEPALIVE int sww_mesh_mode(const WebMesh* m) {
  return m->mode;
}
EMSCRIPTEN_KEEPALIVE size_t sww_mesh_num_vertices(const WebMesh* m) {
  return m->mesh.positions.size();
}
EMSCRIPTEN_KEEPALIVE const double* sww_mesh_positions(const WebMesh* m) {
  return m->mesh.positions.empty() ? nullptr : &m->mesh.positions[0].x;
}
EMSCRIPTEN_KEEPALIVE size_t sww_mesh_num_triangles(const WebMesh* m) {
  return m->mesh.triangles.size();
}
EMSCRIPTEN_KEEPALIVE const uint32_t* sww_mesh_indices(const WebMesh* m) {
  return m->mesh.triangles.empty() ? nullptr : m->mesh.triangles[0].data();
}

}  // extern "C"
