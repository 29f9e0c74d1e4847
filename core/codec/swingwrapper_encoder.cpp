// The SwingWrapper encoder (encode_swingwrapper): it checks a finished retiling, writes the
// payload header, replays the decoder's traversal (swingwrapper_traversal.h) writing each
// face's values, checks that the replay rebuilt the retiling bit for bit and wraps the body
// in the container.
#include <algorithm>
#include <array>
#include <cstring>
#include <string>
#include <vector>

#include "bitstream/byte_io.h"
#include "bitstream/container.h"
#include "codec/swingwrapper_codec.h"
#include "codec/swingwrapper_traversal.h"
#include "common/checks.h"
#include "retile/retiler.h"
#include "sharpen/sharpen.h"

namespace sww {

using namespace swingwrapper_internal;

namespace {

// The encoder's options, each within its range.
Status check_options(const SwingWrapperEncodeOptions& options) {
  SWW_RETURN_IF_ERROR(check_in_range(options.angle_bits, kMinAngleBits, kMaxAngleBits, "angle bits")
                          .with_context("swingwrapper encode"));
  SWW_RETURN_IF_ERROR(check_in_range(static_cast<uint8_t>(options.clers_context), 0,
                                     kNumSwClersContexts - 1, "clers context")
                          .with_context("swingwrapper encode"));
  if (options.sharpen != 0 && !valid_sharpen_code(options.sharpen)) {
    return Status(StatusCode::kInvalidArgument,
                  "swingwrapper encode: sharpening code " + std::to_string(options.sharpen) +
                      " has no threshold or no plan (sharpen/sharpen.h)");
  }
  return check_in_range(static_cast<uint8_t>(options.angle_prediction), 0,
                        kNumSwAnglePredictions - 1, "angle prediction")
      .with_context("swingwrapper encode");
}

// Checks the retiling's own counts before encoding it.
Status check_result(const RetileResult& r) {
  const ClersString& clers = r.clers;
  const size_t components = clers.component_starts.size();
  if (components == 0 || r.first_vertices.size() != components) {
    return Status(StatusCode::kInvalidArgument, "retiling: no components or first vertices");
  }
  if (clers.symbols.size() + components != r.mesh.num_triangles()) {
    return Status(StatusCode::kInvalidArgument, "retiling: symbol and face counts differ");
  }
  size_t c = 0, s = 0, m = 0;
  for (Clers symbol : clers.symbols) {
    c += symbol == Clers::kC ? 1 : 0;
    s += symbol == Clers::kS ? 1 : 0;
    m += symbol == Clers::kM ? 1 : 0;
  }
  if (c != r.angle_codes.size() + clers.dummy_symbols.size() || s != clers.s_offsets.size() ||
      m != clers.merges.size() ||
      (!r.height_codes.empty() && (r.height_codes.size() != r.angle_codes.size() ||
                                   r.lateral_codes.size() != r.angle_codes.size())) ||
      (r.sizing.signalled() && r.sizing_codes.size() != r.angle_codes.size())) {
    return Status(StatusCode::kInvalidArgument,
                  "retiling: angle codes, S offsets or merges do not match the symbols");
  }
  return Status::ok();
}

// The payload header for the retiling, from the options and the retiling's counts.
Result<SwingWrapperHeader> make_header(const RetileResult& result,
                                       const SwingWrapperEncodeOptions& options) {
  SwingWrapperHeader header;
  header.clers_context = options.clers_context;
  header.angle_prediction = options.angle_prediction;
  header.angle_bits = options.angle_bits;
  header.sizing = result.sizing;
  header.lift = options.lift;
  header.sharpen = options.sharpen;
  header.denoise = options.denoise;
  SWW_RETURN_IF_ERROR(check_sizing_params(header.sizing, StatusCode::kInvalidArgument)
                          .with_context("swingwrapper encode"));
  header.vertices = result.mesh.num_vertices();
  header.faces = result.mesh.num_triangles();
  header.components = result.clers.component_starts.size();
  for (uint8_t hole : result.hole_faces) header.has_holes = header.has_holes || hole != 0;
  header.has_dummies = header.has_holes && !result.clers.dummy_symbols.empty();
  if (header.has_holes && result.hole_faces.size() != result.mesh.num_triangles()) {
    return Status(StatusCode::kInvalidArgument,
                  "swingwrapper encode: hole flags do not match the faces");
  }
  return header;
}

// How far the replay has read each of the retiling's lists.
struct ReplayCursor {
  size_t symbol = 0, code = 0, s = 0, m = 0, dummies = 0;
};

// The values of the next face of the retiling, at the traversal's next face.
FaceValues next_face_values(const RetileResult& result, const SwingWrapperHeader& header,
                            size_t face, ReplayCursor& at) {
  const ClersString& clers = result.clers;
  FaceValues values;
  const bool dummy =
      at.dummies < clers.dummy_symbols.size() && clers.dummy_symbols[at.dummies] == at.symbol;
  if (dummy) ++at.dummies;
  values.symbol = clers.symbols[at.symbol++];
  if (values.symbol == Clers::kC && !dummy) {
    if (!result.height_codes.empty()) {
      values.height_code = result.height_codes[at.code];
      values.lateral_code = result.lateral_codes[at.code];
    }
    if (header.sizing.signalled()) values.sizing_code = result.sizing_codes[at.code];
    values.angle_code = result.angle_codes[at.code++];
  }
  if (values.symbol == Clers::kS) values.s_offset = clers.s_offsets[at.s++];
  if (values.symbol == Clers::kM) values.merge = clers.merges[at.m++];
  if (header.has_holes) values.hole = result.hole_faces[face];
  return values;
}

// One component: its first vertices, then its faces until the traversal closes it.
Status replay_component(const RetileResult& result, const SwingWrapperHeader& header, size_t c,
                        SwTraversal& traversal, EncodeIO& io, ReplayCursor& at) {
  const ClersString& clers = result.clers;
  if (at.symbol != clers.component_starts[c]) {
    return Status(StatusCode::kInvalidArgument,
                  "swingwrapper encode: component " + std::to_string(c) + " starts at symbol " +
                      std::to_string(clers.component_starts[c]) + ", traversal is at " +
                      std::to_string(at.symbol));
  }
  std::array<uint32_t, 9> first{};
  for (size_t k = 0; k < 9; ++k) {
    first[k] = float_bits(result.first_vertices[c][k / 3][static_cast<glm::length_t>(k % 3)]);
  }
  uint32_t first_hole = header.has_holes ? result.hole_faces[traversal.num_faces()] : 0;
  SWW_RETURN_IF_ERROR(traversal.code_component_start(io, first, first_hole));
  while (!traversal.needs_component()) {
    if (at.symbol >= clers.symbols.size()) {
      return Status(StatusCode::kInvalidArgument, "swingwrapper encode: symbols run out");
    }
    FaceValues values = next_face_values(result, header, traversal.num_faces(), at);
    Status status = traversal.code_face(io, values);
    if (!status.is_ok()) {
      return Status(
          StatusCode::kInvalidArgument,
          "swingwrapper encode, symbol " + std::to_string(at.symbol - 1) + ": " + status.message());
    }
  }
  return Status::ok();
}

// Whether the replay rebuilt the retiling: L, connectivity and every position bit for bit.
Status check_replay(const RetileResult& result, const SwingWrapperEncodeOptions& options,
                    const SwTraversal& traversal) {
  if (traversal.edge_length() != result.edge_length) {
    return Status(StatusCode::kInvalidArgument,
                  "swingwrapper encode: L from the first vertices differs from the retiler's");
  }
  if (traversal.positions().size() != result.mesh.num_vertices() ||
      traversal.triangles() != result.mesh.triangles) {
    return Status(StatusCode::kInvalidArgument,
                  "swingwrapper encode: the replayed connectivity differs from the retiling");
  }
  for (size_t v = 0; v < result.mesh.num_vertices(); ++v) {
    if (std::memcmp(&traversal.positions()[v], &result.mesh.positions[v], sizeof(glm::dvec3)) !=
        0) {
      return Status(StatusCode::kInvalidArgument,
                    "swingwrapper encode: decoded vertex " + std::to_string(v) +
                        " differs from the retiler's (were the angle bits " +
                        std::to_string(options.angle_bits) + "?)");
    }
  }
  return Status::ok();
}

// Sizes and counts of the finished file.
SwingWrapperEncodeStats encode_stats(const RetileResult& result,
                                     const SwingWrapperEncodeOptions& options,
                                     const SwingWrapperHeader& header, const SwTraversal& traversal,
                                     const EncodeIO& io, size_t header_bytes, size_t body_bytes,
                                     size_t file_bytes) {
  SwingWrapperEncodeStats stats;
  stats.total_bytes = file_bytes;
  stats.header_bytes = kContainerHeaderSize + header_bytes;
  stats.first_vertex_bytes = io.bytes[0];
  stats.connectivity_bytes = io.bytes[1];
  // The final flush belongs to the last symbols, mostly angles.
  stats.sizing_bytes = io.bytes[3];
  stats.geometry_bytes = body_bytes - std::min(body_bytes, io.bytes[0] + io.bytes[1] + io.bytes[3]);
  stats.triangles = result.mesh.num_triangles();
  stats.vertices = result.mesh.num_vertices();
  stats.components = header.components;
  stats.handles = result.clers.merges.size();
  for (Clers sym : result.clers.symbols) ++stats.labels[static_cast<size_t>(sym)];
  stats.zero_residuals = traversal.zero_residuals();
  stats.lift = options.lift;
  stats.sharpen = options.sharpen;
  stats.denoise = options.denoise;
  stats.edge_length = traversal.edge_length();
  stats.angle_bits = options.angle_bits;
  return stats;
}

}  // namespace

size_t max_triangles_for_bytes(size_t bytes) {
  const double triangles = 8.0 * static_cast<double>(bytes) / kMinSwingWrapperBitsPerTriangle;
  return static_cast<size_t>(std::min(triangles, 1e15));
}

Result<std::vector<uint8_t>> encode_swingwrapper(const RetileResult& result,
                                                 const SwingWrapperEncodeOptions& options,
                                                 SwingWrapperEncodeStats* stats) {
  // Check the options and the retiling's counts.
  SWW_RETURN_IF_ERROR(check_options(options));
  SWW_RETURN_IF_ERROR(check_result(result));
  // Write the payload header.
  Result<SwingWrapperHeader> header = make_header(result, options);
  if (!header.is_ok()) return header.status();
  ByteWriter writer;
  write_swingwrapper_header(writer, *header);
  // Replay the decoder, writing each step's values.
  SwTraversal traversal(*header);
  traversal.reserve(result.mesh.num_triangles(), result.mesh.num_vertices());
  EncodeIO io;
  ReplayCursor at;
  for (size_t c = 0; c < header->components; ++c) {
    SWW_RETURN_IF_ERROR(replay_component(result, *header, c, traversal, io, at));
  }
  // Check that the decoder will rebuild the retiling.
  SWW_RETURN_IF_ERROR(check_replay(result, options, traversal));
  // Wrap the body in the container.
  const std::vector<uint8_t> body = io.encoder.finish();
  std::vector<uint8_t> file = wrap_container(ContainerMode::kSwingWrapper, writer.bytes(), body);
  if (stats != nullptr) {
    *stats = encode_stats(result, options, *header, traversal, io, writer.size(), body.size(),
                          file.size());
  }
  return file;
}

}  // namespace sww
