// The lossless encoder: closes the holes of the input with dummy fans, traverses it with
// Edgebreaker, then writes the payload header, the clers string with its merges, the dummy
// vertices and the predicted positions (the layout is in lossless_codec.h; the prediction,
// which the decoder repeats, in lossless_prediction.h).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "bitstream/byte_io.h"
#include "bitstream/container.h"
#include "codec/lossless_codec.h"
#include "codec/lossless_models.h"
#include "codec/lossless_prediction.h"
#include "common/checks.h"
#include "edgebreaker/clers_traversal.h"
#include "entropy/range_coder.h"
#include "mesh/corner_table.h"
#include "mesh/mesh_checks.h"
#include "mesh/topology.h"

namespace sww {
using lossless::ClersModels;
using lossless::encode_vertex;
using lossless::GeometryModels;
using lossless::kNoSymbol;
using lossless::PredictionMesh;
using lossless::Quantizer;

namespace {

struct ClosedMesh {
  std::vector<Triangle> triangles;
  uint32_t num_vertices = 0;
  uint32_t num_dummies = 0;
};

// Closes every boundary loop with a fan around a new dummy vertex. The order of the loops and of
// the fan faces does not reach the stream: the traversal grows each component from its first
// input face across shared edges, and renumbers the vertices in the order it meets them.
ClosedMesh close_holes(const IndexedMesh& mesh, const CornerTable& table) {
  ClosedMesh closed;
  closed.triangles = mesh.triangles;
  closed.num_vertices = static_cast<uint32_t>(mesh.num_vertices());
  const TopologyInfo topology = compute_topology(table);
  for (const std::vector<uint32_t>& loop : topology.boundary_loops) {
    const uint32_t dummy = closed.num_vertices++;
    ++closed.num_dummies;
    for (size_t i = 0; i < loop.size(); ++i) {
      closed.triangles.push_back({loop[(i + 1) % loop.size()], loop[i], dummy});
    }
  }
  return closed;
}

Status check_input(const IndexedMesh& mesh, const LosslessEncodeOptions& options) {
  SWW_RETURN_IF_ERROR(
      check_in_range(options.quantization_bits, 1, kMaxQuantizationBits, "quantization bits"));
  if (mesh.triangles.empty()) return Status(StatusCode::kInvalidMesh, "the mesh has no faces");
  if (mesh.positions.size() >= kInvalidIndex / 2) {
    return Status(StatusCode::kInvalidMesh, "too many vertices");
  }
  return check_finite_positions(mesh.positions);
}

// The input's corner table; kInvalidMesh for a non-manifold vertex or one that no face uses,
// which the traversal could not code.
Result<CornerTable> build_input_table(const IndexedMesh& mesh) {
  const auto num_vertices = static_cast<uint32_t>(mesh.num_vertices());
  Result<CornerTable> table = CornerTable::build(mesh.triangles, num_vertices);
  if (!table.is_ok()) return table.status();
  if (const std::vector<uint32_t> bad = table->non_manifold_vertices(); !bad.empty()) {
    return Status(StatusCode::kInvalidMesh, std::to_string(bad.size()) +
                                                " non-manifold vertices, e.g. vertex " +
                                                std::to_string(bad[0]));
  }
  for (uint32_t v = 0; v < num_vertices; ++v) {
    if (table->corner_of_vertex(v) == kInvalidIndex) {
      return Status(StatusCode::kInvalidMesh,
                    "vertex " + std::to_string(v) + " is not used by any face");
    }
  }
  return table;
}

Result<ClersTraversal> traverse_closed(const ClosedMesh& closed) {
  Result<CornerTable> table = CornerTable::build(closed.triangles, closed.num_vertices);
  if (!table.is_ok()) return table.status().with_context("closing holes");
  return traverse_clers(*table);
}

// The prediction state with every input position quantized at its decode index, and the
// dummies (decode indices of no input vertex) flagged.
PredictionMesh quantize_in_decode_order(const IndexedMesh& mesh, const ClersTraversal& t,
                                        const Quantizer& quantizer) {
  const auto num_closed = static_cast<uint32_t>(t.vertex_order.size());
  PredictionMesh pm;
  pm.init(t.triangles, t.opposites, num_closed);
  pm.max_q = quantizer.max_q;
  for (uint32_t i = 0; i < num_closed; ++i) {
    const uint32_t input = t.vertex_order[i];
    if (input >= mesh.num_vertices()) {
      pm.is_dummy[i] = 1;
    } else {
      pm.q[i] = quantizer.quantize(mesh.positions[input]);
    }
  }
  return pm;
}

ByteWriter write_payload_header(const ClosedMesh& closed, const ClersTraversal& t,
                                int quantization_bits, const LosslessGrid& grid) {
  ByteWriter header;
  header.put_varint(closed.num_vertices);
  header.put_varint(t.triangles.size());
  header.put_varint(t.clers.component_starts.size());
  header.put_varint(closed.num_dummies);
  header.put_u8(static_cast<uint8_t>(quantization_bits | (grid.compact ? kCompactGridFlag : 0)));
  const double fields[4] = {grid.min.x, grid.min.y, grid.min.z, grid.step};
  for (double field : fields) {
    // A compact grid's values are floats: the conversion is exact.
    if (grid.compact) {
      header.put_f32(static_cast<float>(field));
    } else {
      header.put_f64(field);
    }
  }
  return header;
}

// Each symbol with the two previous ones as context, an M followed by its merge data.
void encode_clers(const ClersString& clers, RangeEncoder& encoder) {
  auto models = std::make_unique<ClersModels>();
  uint32_t prev1 = kNoSymbol, prev2 = kNoSymbol;
  size_t merge = 0;
  for (size_t k = 0; k < clers.symbols.size(); ++k) {
    const auto symbol = static_cast<uint32_t>(clers.symbols[k]);
    models->by_context[prev2][prev1].encode(encoder, symbol);
    if (clers.symbols[k] == Clers::kM) {
      const MergeInfo& info = clers.merges[merge++];
      models->merge_depth.encode(encoder, info.depth);
      models->merge_offset.encode(encoder, info.offset);
      models->merge_length.encode(encoder, info.length);
    }
    prev2 = prev1;
    prev1 = symbol;
  }
}

// The dummy vertices' decode indices, as increasing gaps.
void encode_holes(const PredictionMesh& pm, AdaptiveUIntCoder& hole_gap, RangeEncoder& encoder) {
  uint32_t previous_dummy = 0;
  for (uint32_t d = 0; d < pm.is_dummy.size(); ++d) {
    if (!pm.is_dummy[d]) continue;
    hole_gap.encode(encoder, d - previous_dummy);
    previous_dummy = d;
  }
}

// Every real vertex in prediction-degree order; returns their decode indices in that order.
std::vector<uint32_t> encode_geometry(GeometryModels& models, PredictionMesh& pm,
                                      RangeEncoder& encoder) {
  std::vector<uint32_t> geometry_order;
  geometry_order.reserve(pm.decoded.size());
  for (uint32_t v = pm.next_vertex(); v != kInvalidIndex; v = pm.next_vertex()) {
    encode_vertex(encoder, models, pm, v);
    geometry_order.push_back(v);
  }
  return geometry_order;
}

// Sizes of the parts of the encoded file.
struct PartBytes {
  size_t file = 0, payload_header = 0, connectivity = 0, body = 0;
};

LosslessEncodeStats encode_stats(const IndexedMesh& mesh, const ClosedMesh& closed,
                                 const ClersTraversal& t, const Quantizer& quantizer,
                                 const PartBytes& bytes) {
  LosslessEncodeStats stats;
  stats.total_bytes = bytes.file;
  stats.header_bytes = kContainerHeaderSize + bytes.payload_header;
  stats.connectivity_bytes = std::min(bytes.connectivity, bytes.body);
  stats.geometry_bytes = bytes.body - stats.connectivity_bytes;
  stats.triangles = mesh.num_triangles();
  stats.vertices = mesh.num_vertices();
  stats.components = t.clers.component_starts.size();
  stats.holes = closed.num_dummies;
  stats.handles = t.clers.merges.size();
  for (Clers s : t.clers.symbols) ++stats.labels[static_cast<size_t>(s)];
  stats.quantization_step = quantizer.step;
  return stats;
}

}  // namespace

// A grid that flattens an axis of the part and with it faces of positive area would decode to
// silent garbage (a needle whose width is below the cubic grid's step comes back flat): refused,
// with the bits that would keep every face. Faces smaller than a step of a grid that flattens
// no axis collapse as quantization has them do.
Status check_no_face_collapses(const IndexedMesh& mesh, const LosslessGrid& grid, int bits) {
  if (!grid_flattens_an_axis(mesh.positions, grid)) return Status::ok();
  const uint32_t face = first_collapsed_face(mesh.positions, mesh.triangles, grid);
  if (face == UINT32_MAX) return Status::ok();
  const int enough = bits_keeping_faces(mesh.positions, mesh.triangles, bits, grid.compact);
  char step[32];
  std::snprintf(step, sizeof(step), "%.6g", grid.step);
  return Status(StatusCode::kInvalidArgument,
                "lossless: at " + std::to_string(bits) + " bits (grid step " + step + ") face " +
                    std::to_string(face) + " collapses to no area; " +
                    (enough <= kMaxQuantizationBits
                         ? std::to_string(enough) + " bits keep every face"
                         : "no grid up to " + std::to_string(kMaxQuantizationBits) +
                               " bits keeps every face"));
}

Result<std::vector<uint8_t>> encode_lossless(const IndexedMesh& mesh,
                                             const LosslessEncodeOptions& options,
                                             LosslessEncodeStats* stats,
                                             std::vector<uint32_t>* vertex_order) {
  SWW_RETURN_IF_ERROR(check_input(mesh, options));
  Result<CornerTable> table = build_input_table(mesh);
  if (!table.is_ok()) return table.status();

  // Close the holes and traverse.
  const ClosedMesh closed = close_holes(mesh, *table);
  Result<ClersTraversal> traversal = traverse_closed(closed);
  if (!traversal.is_ok()) return traversal.status();
  const ClersTraversal& t = *traversal;

  // Quantize, in decode order, on the grid the header will hold.
  const LosslessGrid grid =
      fit_lossless_grid(mesh.positions, options.quantization_bits, options.compact_grid);
  SWW_RETURN_IF_ERROR(check_no_face_collapses(mesh, grid, options.quantization_bits));
  const Quantizer quantizer = Quantizer::on(grid);
  PredictionMesh pm = quantize_in_decode_order(mesh, t, quantizer);

  // Payload header.
  const ByteWriter header = write_payload_header(closed, t, options.quantization_bits, grid);

  // Connectivity: the clers string, then the holes.
  RangeEncoder encoder;
  encode_clers(t.clers, encoder);
  auto geometry_models = std::make_unique<GeometryModels>();
  encode_holes(pm, geometry_models->hole_gap, encoder);
  const size_t connectivity_bytes = encoder.size();

  // Geometry.
  const std::vector<uint32_t> geometry_order = encode_geometry(*geometry_models, pm, encoder);
  const std::vector<uint8_t> body = encoder.finish();
  std::vector<uint8_t> file =
      wrap_container(ContainerMode::kLossless, header.bytes(), body,
                     container_version(ContainerMode::kLossless, grid.compact));

  if (stats != nullptr) {
    *stats = encode_stats(mesh, closed, t, quantizer,
                          {file.size(), header.size(), connectivity_bytes, body.size()});
    stats->compact_grid = grid.compact;
  }
  if (vertex_order != nullptr) {
    vertex_order->clear();
    for (uint32_t v : geometry_order) vertex_order->push_back(t.vertex_order[v]);
  }
  return file;
}

}  // namespace sww
