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
                                   r.lateral_codes.size() != r.angle_codes.size()))) {
    return Status(StatusCode::kInvalidArgument,
                  "retiling: angle codes, S offsets or merges do not match the symbols");
  }
  return Status::ok();
}

}  // namespace

Result<std::vector<uint8_t>> encode_swingwrapper(const RetileResult& result,
                                                 const SwingWrapperEncodeOptions& options,
                                                 SwingWrapperEncodeStats* stats) {
  SWW_RETURN_IF_ERROR(check_options(options));
  SWW_RETURN_IF_ERROR(check_result(result));
  const ClersString& clers = result.clers;
  SwingWrapperHeader header;
  header.clers_context = options.clers_context;
  header.angle_prediction = options.angle_prediction;
  header.angle_bits = options.angle_bits;
  header.sizing = result.sizing;
  SWW_RETURN_IF_ERROR(check_sizing_params(header.sizing, StatusCode::kInvalidArgument)
                          .with_context("swingwrapper encode"));
  header.vertices = result.mesh.num_vertices();
  header.faces = result.mesh.num_triangles();
  header.components = result.clers.component_starts.size();
  for (uint8_t hole : result.hole_faces) header.has_holes = header.has_holes || hole != 0;
  header.has_dummies = header.has_holes && !clers.dummy_symbols.empty();
  if (header.has_holes && result.hole_faces.size() != result.mesh.num_triangles()) {
    return Status(StatusCode::kInvalidArgument,
                  "swingwrapper encode: hole flags do not match the faces");
  }
  ByteWriter writer;
  write_swingwrapper_header(writer, header);

  // Replay the decoder, writing each step's values.
  SwTraversal traversal(header);
  traversal.reserve(result.mesh.num_triangles(), result.mesh.num_vertices());
  EncodeIO io;
  size_t symbol = 0, code = 0, s = 0, m = 0, dummies = 0;
  for (size_t c = 0; c < header.components; ++c) {
    if (symbol != clers.component_starts[c]) {
      return Status(StatusCode::kInvalidArgument,
                    "swingwrapper encode: component " + std::to_string(c) + " starts at symbol " +
                        std::to_string(clers.component_starts[c]) + ", traversal is at " +
                        std::to_string(symbol));
    }
    std::array<uint32_t, 9> first{};
    for (size_t k = 0; k < 9; ++k) {
      first[k] = float_bits(result.first_vertices[c][k / 3][static_cast<glm::length_t>(k % 3)]);
    }
    uint32_t first_hole = header.has_holes ? result.hole_faces[traversal.num_faces()] : 0;
    SWW_RETURN_IF_ERROR(traversal.code_component_start(io, first, first_hole));
    while (!traversal.needs_component()) {
      if (symbol >= clers.symbols.size()) {
        return Status(StatusCode::kInvalidArgument, "swingwrapper encode: symbols run out");
      }
      FaceValues values;
      const bool dummy =
          dummies < clers.dummy_symbols.size() && clers.dummy_symbols[dummies] == symbol;
      if (dummy) ++dummies;
      values.symbol = clers.symbols[symbol++];
      if (values.symbol == Clers::kC && !dummy) {
        if (!result.height_codes.empty()) {
          values.height_code = result.height_codes[code];
          values.lateral_code = result.lateral_codes[code];
        }
        values.angle_code = result.angle_codes[code++];
      }
      if (values.symbol == Clers::kS) values.s_offset = clers.s_offsets[s++];
      if (values.symbol == Clers::kM) values.merge = clers.merges[m++];
      if (header.has_holes) values.hole = result.hole_faces[traversal.num_faces()];
      Status status = traversal.code_face(io, values);
      if (!status.is_ok()) {
        return Status(
            StatusCode::kInvalidArgument,
            "swingwrapper encode, symbol " + std::to_string(symbol - 1) + ": " + status.message());
      }
    }
  }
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
  const std::vector<uint8_t> body = io.encoder.finish();
  std::vector<uint8_t> file = wrap_container(ContainerMode::kSwingWrapper, writer.bytes(), body);

  if (stats != nullptr) {
    *stats = SwingWrapperEncodeStats{};
    stats->total_bytes = file.size();
    stats->header_bytes = kContainerHeaderSize + writer.size();
    stats->first_vertex_bytes = io.bytes[0];
    stats->connectivity_bytes = io.bytes[1];
    // The final flush belongs to the last symbols, mostly angles.
    stats->geometry_bytes = body.size() - std::min(body.size(), io.bytes[0] + io.bytes[1]);
    stats->triangles = result.mesh.num_triangles();
    stats->vertices = result.mesh.num_vertices();
    stats->components = header.components;
    stats->handles = clers.merges.size();
    for (Clers sym : clers.symbols) ++stats->labels[static_cast<size_t>(sym)];
    stats->zero_residuals = traversal.zero_residuals();
    stats->edge_length = traversal.edge_length();
    stats->angle_bits = options.angle_bits;
  }
  return file;
}

}  // namespace sww
