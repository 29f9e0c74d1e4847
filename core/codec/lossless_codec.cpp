// Lossless-connectivity encoder and incremental decoder (see lossless_codec.h).
#include "codec/lossless_codec.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <optional>
#include <string>

#include "bitstream/byte_io.h"
#include "bitstream/container.h"
#include "codec/payload_feed.h"
#include "common/assert.h"
#include "common/checks.h"
#include "common/numeric.h"
#include "edgebreaker/clers_decoder.h"
#include "edgebreaker/clers_lengths.h"
#include "edgebreaker/clers_traversal.h"
#include "entropy/models.h"
#include "entropy/range_coder.h"
#include "mesh/corner_table.h"
#include "mesh/mesh_checks.h"
#include "mesh/topology.h"

namespace sww {
namespace {

// A unit (one symbol with its merge data, one gap, or one vertex) never needs more input bytes
// than this: at most 3 x (6 + 2 + 2) adaptive decisions and 3 x 4 bytes of direct bits.
constexpr size_t kMaxUnitBytes = 2 * 40 + 16;
// An adaptive decision costs at least -log2(max p) bits, about 0.0032 for BitModel's clamp, so
// a payload cannot hold more than about 2,500 symbols per byte; counts above that are corrupt.
constexpr uint64_t kMaxSymbolsPerPayloadByte = 2600;
constexpr uint32_t kNoSymbol = kNumClersSymbols;  // context for "no previous symbol"

struct ClersModels {
  BitTreeModel<3> by_context[kNumClersSymbols + 1][kNumClersSymbols + 1];
  AdaptiveUIntCoder merge_depth, merge_offset, merge_length;
};

// Residual contexts: parallelograms used (0-3) x neighbourhood activity (the mean bit length of
// the decoded neighbours' largest residuals, 0-7) x axis.
constexpr int kActivityBuckets = 8;

struct GeometryModels {
  AdaptiveSIntCoder residual[4][kActivityBuckets][3];
  AdaptiveUIntCoder hole_gap;
};

using QPoint = std::array<int32_t, 3>;

// Rounds sum / count to the nearest integer, halves away from zero (exact integer math).
int64_t rounded_mean(int64_t sum, int64_t count) {
  return sum >= 0 ? (sum + count / 2) / count : -((-sum + count / 2) / count);
}

// What encoder and decoder both know about the decoded mesh while positions arrive.
//
// Positions are coded in prediction-degree order (as Draco's high compression levels do): the
// next vertex is always one with the most parallelograms available among the vertices decoded
// so far, so that most predictions average two or three parallelograms.
//
// A vertex w's priority is 4 min(P, 3) + min(N, 3) (capped at 15), where, over the corners c of
// w, N counts the corners whose next vertex x is decoded and P those whose parallelogram
// (x, y = prev vertex, z = the vertex across the edge xy) is complete:
//
//        x
//      / | \    w is predicted as x + y - z, the parallelogram across the edge xy
//     w  |  z
//      \ | /    (a corner c of w: x = V[next(c)], y = V[prev(c)], z = V[O[c]])
//        y
//
// Every vertex's work runs on its fan, gathered once (load_fan): swinging from c_0, corner c_i
// has next vertex r_i and prev vertex r_(i-1) (the ring, cyclic), and across from it the far
// vertex f_i. Face i is (v, r_i, r_(i-1)); the face across the edge (v, r_i) holds r_(i+1).
//
//      r_(i-1) ----- r_i            decoding v completes, for each i, at most three corners:
//        / \  face i  / \           prev(c_i) (vertex r_(i-1); v is its x, r_i its y,
//       /   \       /   \            r_(i+1) its z), next(c_i) (vertex r_i; v is its y,
//      ...    \     /   r_(i+1)       r_(i-1) its x, r_(i-2) its z) and O[c_i] (vertex f_i;
//              \   /                 v is its z, r_i and r_(i-1) its x and y)
//                v
//
// So the counts are kept incrementally, and decoding v re-queues only v's ring, as the original
// recount by swinging did (two rings away counts grow too, but their queue entries wait for a
// neighbour, which keeps the coding order of the recount and thus the output bytes).
struct PredictionMesh {
  static constexpr int kPriorities = 16;

  std::vector<uint32_t> corner_vertex;  // V: the vertex of each corner
  const uint32_t* opposite = nullptr;   // O, borrowed from the traversal or the decoder
  uint32_t num_corners = 0;
  std::vector<uint32_t> vertex_corner;  // a corner of each vertex
  std::vector<uint8_t> is_dummy;
  std::vector<uint8_t> decoded;
  std::vector<QPoint> q;               // quantized positions of decoded vertices
  std::vector<uint8_t> residual_bits;  // bit length of each decoded vertex's largest residual
  std::vector<uint8_t> priority;
  std::vector<uint8_t> neighbours;      // N of each vertex, saturating at 3
  std::vector<uint8_t> parallelograms;  // P of each vertex, saturating at 3
  std::vector<uint32_t> queue[kPriorities];
  uint32_t scan = 0;  // no vertex below it is still waiting
  int32_t max_q = 0;
  uint32_t last_real = kInvalidIndex;  // the last decoded vertex
  // The fan of the vertex being coded (load_fan): corners c_i, ring r_i, far vertices f_i.
  std::vector<uint32_t> fan_corner, fan_ring, fan_far;

  void init(const std::vector<Triangle>& tris, const std::vector<uint32_t>& opp,
            uint32_t num_vertices) {
    num_corners = static_cast<uint32_t>(tris.size() * 3);
    corner_vertex.resize(num_corners);
    vertex_corner.assign(num_vertices, kInvalidIndex);
    for (uint32_t f = 0; f < tris.size(); ++f) {
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t v = tris[f][k];
        corner_vertex[3 * f + k] = v;
        if (vertex_corner[v] == kInvalidIndex) vertex_corner[v] = 3 * f + k;
      }
    }
    opposite = opp.data();
    is_dummy.assign(num_vertices, 0);
    decoded.assign(num_vertices, 0);
    q.assign(num_vertices, QPoint{0, 0, 0});
    residual_bits.assign(num_vertices, 0);
    priority.assign(num_vertices, 0);
    neighbours.assign(num_vertices, 0);
    parallelograms.assign(num_vertices, 0);
    for (std::vector<uint32_t>& bucket : queue) bucket.reserve(num_vertices / 8 + 16);
  }

  static uint32_t next(uint32_t c) { return CornerTable::next(c); }
  static uint32_t prev(uint32_t c) { return CornerTable::prev(c); }

  // Gathers v's fan, swinging from vertex_corner[v]. The fan of a valid corner table is a
  // cycle; the corner count bounds the walk all the same. fan_ring holds r_(k-2), r_(k-1),
  // r_0 .. r_(k-1), r_0, so that ring() can index i - 2 .. i + 1 without wrapping.
  void load_fan(uint32_t v) {
    fan_corner.clear();
    fan_far.clear();
    fan_ring.resize(2);
    const uint32_t start = vertex_corner[v];
    uint32_t c = start;
    do {
      fan_corner.push_back(c);
      fan_ring.push_back(corner_vertex[next(c)]);
      fan_far.push_back(corner_vertex[opposite[c]]);
      c = prev(opposite[prev(c)]);
    } while (c != start && fan_corner.size() < num_corners);
    const size_t k = fan_corner.size();
    fan_ring[0] = fan_ring[2 + (2 * k - 2) % k];
    fan_ring[1] = fan_ring[2 + k - 1];
    fan_ring.push_back(fan_ring[2]);
  }
  // r_0 of the loaded fan; valid from index -2 to k.
  const uint32_t* ring() const { return fan_ring.data() + 2; }
  size_t fan_size() const { return fan_corner.size(); }

  uint8_t current_priority(uint32_t w) const {
    return static_cast<uint8_t>(std::min(kPriorities - 1, 4 * parallelograms[w] + neighbours[w]));
  }

  static void bump(std::vector<uint8_t>& counts, uint32_t w) {
    if (counts[w] < 3) ++counts[w];
  }

  // The vertex to code next, or kInvalidIndex when all are done.
  uint32_t next_vertex() {
    for (int p = kPriorities - 1; p >= 0; --p) {
      std::vector<uint32_t>& bucket = queue[p];
      while (!bucket.empty()) {
        const uint32_t v = bucket.back();
        bucket.pop_back();
        if (!decoded[v] && priority[v] == p) return v;
      }
    }
    while (scan < decoded.size() && (decoded[scan] || is_dummy[scan])) ++scan;
    return scan < decoded.size() ? scan : kInvalidIndex;
  }

  // Records v (whose fan is loaded) as decoded, completes the counts it takes part in and
  // re-queues its ring.
  void mark_decoded(uint32_t v) {
    decoded[v] = 1;
    last_real = v;
    const auto k = static_cast<ptrdiff_t>(fan_size());
    const uint32_t* r = ring();
    const uint32_t* far = fan_far.data();
    for (ptrdiff_t i = 0; i < k; ++i) {
      bump(neighbours, r[i - 1]);
      if (decoded[r[i]] && decoded[r[i + 1]]) bump(parallelograms, r[i - 1]);
      if (decoded[r[i - 1]] && decoded[r[i - 2]]) bump(parallelograms, r[i]);
      if (decoded[r[i]] && decoded[r[i - 1]]) bump(parallelograms, far[i]);
    }
    for (ptrdiff_t i = 0; i < k; ++i) {
      const uint32_t w = r[i];
      if (decoded[w] || is_dummy[w]) continue;
      const uint8_t p = current_priority(w);
      if (p != priority[w] || p == 0) {
        priority[w] = p;
        queue[p].push_back(w);
      }
    }
  }

  // Predicts vertex v (whose fan is loaded) from the decoded vertices; returns the number of
  // parallelograms used (capped at 3; 0 when it fell back to a neighbour or the previous
  // vertex) and sets the neighbourhood's activity bucket.
  int predict(QPoint* prediction, int* activity) const {
    int64_t sum[3] = {0, 0, 0};
    int64_t count = 0;
    int activity_sum = 0, activity_count = 0;
    uint32_t neighbour = kInvalidIndex;
    const auto k = static_cast<ptrdiff_t>(fan_size());
    const uint32_t* r = ring();
    const uint32_t* far = fan_far.data();
    for (ptrdiff_t i = 0; i < k; ++i) {
      const uint32_t x = r[i];
      if (!decoded[x]) continue;
      if (neighbour == kInvalidIndex) neighbour = x;
      activity_sum += residual_bits[x];
      ++activity_count;
      const uint32_t y = r[i - 1], z = far[i];
      if (decoded[y] && decoded[z]) {
        for (size_t a = 0; a < 3; ++a) sum[a] += int64_t{q[x][a]} + q[y][a] - q[z][a];
        ++count;
      }
    }
    if (activity_count > 0) {
      *activity =
          std::min(kActivityBuckets - 1, (activity_sum + activity_count / 2) / activity_count);
    } else if (last_real != kInvalidIndex) {
      *activity = std::min<int>(kActivityBuckets - 1, residual_bits[last_real]);
    } else {
      *activity = kActivityBuckets - 1;
    }
    if (count > 0) {
      for (size_t a = 0; a < 3; ++a) {
        const int64_t p = rounded_mean(sum[a], count);
        (*prediction)[a] = static_cast<int32_t>(std::clamp<int64_t>(p, 0, max_q));
      }
      return static_cast<int>(std::min<int64_t>(count, 3));
    }
    if (neighbour != kInvalidIndex) {
      *prediction = q[neighbour];
    } else if (last_real != kInvalidIndex) {
      *prediction = q[last_real];
    } else {
      *prediction = {max_q / 2, max_q / 2, max_q / 2};
    }
    return 0;
  }
};

// Codes one vertex's position against its prediction (encoder side).
void encode_vertex(RangeEncoder& encoder, GeometryModels& models, PredictionMesh& pm, uint32_t v) {
  QPoint prediction;
  int activity = 0;
  pm.load_fan(v);
  const int count = pm.predict(&prediction, &activity);
  uint32_t largest = 0;
  for (size_t k = 0; k < 3; ++k) {
    const int32_t residual = pm.q[v][k] - prediction[k];
    models.residual[count][activity][k].encode(encoder, residual);
    largest = std::max(largest, static_cast<uint32_t>(std::abs(residual)));
  }
  pm.residual_bits[v] = static_cast<uint8_t>(bit_length(largest));
  pm.mark_decoded(v);
}

// Decodes one vertex's position; false when it leaves the quantization grid.
bool decode_vertex(RangeDecoder& decoder, GeometryModels& models, PredictionMesh& pm, uint32_t v) {
  QPoint prediction;
  int activity = 0;
  pm.load_fan(v);
  const int count = pm.predict(&prediction, &activity);
  uint32_t largest = 0;
  for (size_t k = 0; k < 3; ++k) {
    const int32_t residual = models.residual[count][activity][k].decode(decoder);
    const int64_t value = int64_t{prediction[k]} + residual;
    if (value < 0 || value > pm.max_q) return false;
    pm.q[v][k] = static_cast<int32_t>(value);
    largest = std::max(largest, static_cast<uint32_t>(std::abs(residual)));
  }
  pm.residual_bits[v] = static_cast<uint8_t>(bit_length(largest));
  pm.mark_decoded(v);
  return true;
}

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

struct Quantizer {
  glm::dvec3 min{0.0};
  double step = 1;
  int32_t max_q = 0;

  static Quantizer fit(const std::vector<glm::dvec3>& points, int bits) {
    Quantizer qz;
    glm::dvec3 lo = points[0], hi = points[0];
    for (const glm::dvec3& p : points) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    qz.min = lo;
    qz.max_q = static_cast<int32_t>((1u << bits) - 1);
    qz.step = extent > 0 ? extent / qz.max_q : 1.0;
    return qz;
  }

  QPoint quantize(const glm::dvec3& p) const {
    QPoint r;
    for (int k = 0; k < 3; ++k) {
      const double t = std::round((p[k] - min[k]) / step);
      r[static_cast<size_t>(k)] =
          static_cast<int32_t>(std::clamp(t, 0.0, static_cast<double>(max_q)));
    }
    return r;
  }

  glm::dvec3 dequantize(const QPoint& q) const {
    return {min.x + q[0] * step, min.y + q[1] * step, min.z + q[2] * step};
  }
};

Status check_input(const IndexedMesh& mesh, const LosslessEncodeOptions& options) {
  SWW_RETURN_IF_ERROR(
      check_in_range(options.quantization_bits, 1, kMaxQuantizationBits, "quantization bits"));
  if (mesh.triangles.empty()) return Status(StatusCode::kInvalidMesh, "the mesh has no faces");
  if (mesh.positions.size() >= kInvalidIndex / 2) {
    return Status(StatusCode::kInvalidMesh, "too many vertices");
  }
  return check_finite_positions(mesh.positions);
}

}  // namespace

Result<std::vector<uint8_t>> encode_lossless(const IndexedMesh& mesh,
                                             const LosslessEncodeOptions& options,
                                             LosslessEncodeStats* stats,
                                             std::vector<uint32_t>* vertex_order) {
  SWW_RETURN_IF_ERROR(check_input(mesh, options));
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

  // Close the holes and traverse.
  const ClosedMesh closed = close_holes(mesh, *table);
  Result<CornerTable> closed_table = CornerTable::build(closed.triangles, closed.num_vertices);
  if (!closed_table.is_ok()) return closed_table.status().with_context("closing holes");
  Result<ClersTraversal> traversal = traverse_clers(*closed_table);
  if (!traversal.is_ok()) return traversal.status();
  const ClersTraversal& t = *traversal;

  // Quantize, in decode order.
  const Quantizer quantizer = Quantizer::fit(mesh.positions, options.quantization_bits);
  PredictionMesh pm;
  pm.init(t.triangles, t.opposites, closed.num_vertices);
  pm.max_q = quantizer.max_q;
  std::vector<uint32_t> dummies;
  for (uint32_t i = 0; i < closed.num_vertices; ++i) {
    const uint32_t input = t.vertex_order[i];
    if (input >= num_vertices) {
      pm.is_dummy[i] = 1;
      dummies.push_back(i);
    } else {
      pm.q[i] = quantizer.quantize(mesh.positions[input]);
    }
  }

  // Payload header.
  ByteWriter header;
  header.put_varint(closed.num_vertices);
  header.put_varint(t.triangles.size());
  header.put_varint(t.clers.component_starts.size());
  header.put_varint(closed.num_dummies);
  header.put_u8(static_cast<uint8_t>(options.quantization_bits));
  header.put_f64(quantizer.min.x);
  header.put_f64(quantizer.min.y);
  header.put_f64(quantizer.min.z);
  header.put_f64(quantizer.step);

  // Connectivity.
  RangeEncoder encoder;
  auto clers_models = std::make_unique<ClersModels>();
  uint32_t prev1 = kNoSymbol, prev2 = kNoSymbol;
  size_t merge = 0;
  for (size_t k = 0; k < t.clers.symbols.size(); ++k) {
    const auto symbol = static_cast<uint32_t>(t.clers.symbols[k]);
    clers_models->by_context[prev2][prev1].encode(encoder, symbol);
    if (t.clers.symbols[k] == Clers::kM) {
      const MergeInfo& info = t.clers.merges[merge++];
      clers_models->merge_depth.encode(encoder, info.depth);
      clers_models->merge_offset.encode(encoder, info.offset);
      clers_models->merge_length.encode(encoder, info.length);
    }
    prev2 = prev1;
    prev1 = symbol;
  }
  auto geometry_models = std::make_unique<GeometryModels>();
  uint32_t previous_dummy = 0;
  for (uint32_t d : dummies) {
    geometry_models->hole_gap.encode(encoder, d - previous_dummy);
    previous_dummy = d;
  }
  const size_t connectivity_bytes = encoder.size();

  // Geometry.
  std::vector<uint32_t> geometry_order;
  geometry_order.reserve(closed.num_vertices);
  for (uint32_t v = pm.next_vertex(); v != kInvalidIndex; v = pm.next_vertex()) {
    encode_vertex(encoder, *geometry_models, pm, v);
    geometry_order.push_back(v);
  }
  const std::vector<uint8_t> body = encoder.finish();
  std::vector<uint8_t> file = wrap_container(ContainerMode::kLossless, header.bytes(), body);

  if (stats != nullptr) {
    *stats = LosslessEncodeStats{};
    stats->total_bytes = file.size();
    stats->header_bytes = kContainerHeaderSize + header.size();
    stats->connectivity_bytes = std::min(connectivity_bytes, body.size());
    stats->geometry_bytes = body.size() - stats->connectivity_bytes;
    stats->triangles = mesh.num_triangles();
    stats->vertices = mesh.num_vertices();
    stats->components = t.clers.component_starts.size();
    stats->holes = closed.num_dummies;
    stats->handles = t.clers.merges.size();
    for (Clers s : t.clers.symbols) ++stats->labels[static_cast<size_t>(s)];
    stats->quantization_step = quantizer.step;
  }
  if (vertex_order != nullptr) {
    vertex_order->clear();
    for (uint32_t v : geometry_order) vertex_order->push_back(t.vertex_order[v]);
  }
  return file;
}

// ---------------------------------------------------------------------------------------------
// Incremental decoder.

struct LosslessPayloadDecoder::State : PayloadFeed {
  enum class Phase { kHeader, kSymbols, kHoles, kGeometry, kDone, kFailed };

  Phase phase = Phase::kHeader;

  // Header.
  uint64_t num_vertices = 0, num_faces = 0, num_components = 0, num_dummies = 0;
  Quantizer quantizer;

  // Connectivity.
  std::unique_ptr<ClersModels> clers_models = std::make_unique<ClersModels>();
  ClersString clers;
  uint32_t prev1 = kNoSymbol, prev2 = kNoSymbol;
  ClersDecoder connectivity;

  // Holes and geometry.
  std::unique_ptr<GeometryModels> geometry_models = std::make_unique<GeometryModels>();
  uint64_t dummies_read = 0;
  uint32_t previous_dummy = 0;
  PredictionMesh pm;
  std::vector<uint32_t> output_id;
  std::vector<glm::dvec3> positions;
  std::vector<Triangle> triangles;
  size_t real_faces = 0;

  Status fail(Status status) {
    phase = Phase::kFailed;
    error = std::move(status);
    return error;
  }

  Status decode_available();
  Status read_header();
  Status read_symbols();
  Status read_holes();
  Status read_geometry();
  Status finish_connectivity();
  void expose_triangles_of(uint32_t v);
};

Status LosslessPayloadDecoder::State::decode_available() {
  if (phase == Phase::kHeader) SWW_RETURN_IF_ERROR(read_header());
  if (phase == Phase::kSymbols) SWW_RETURN_IF_ERROR(read_symbols());
  if (phase == Phase::kHoles) SWW_RETURN_IF_ERROR(read_holes());
  if (phase == Phase::kGeometry) SWW_RETURN_IF_ERROR(read_geometry());
  return Status::ok();
}

Result<LosslessHeader> read_lossless_header(const uint8_t* payload, size_t size) {
  ByteReader reader(payload, size);
  LosslessHeader h;
  uint64_t* const counts[4] = {&h.vertices, &h.faces, &h.components, &h.holes};
  const char* const names[4] = {"vertex count", "face count", "component count", "hole count"};
  for (int i = 0; i < 4; ++i) {
    Result<uint64_t> value = reader.get_varint(names[i]);
    if (!value.is_ok()) return value.status();
    *counts[i] = *value;
  }
  Result<uint8_t> bits = reader.get_u8("quantization bits");
  if (!bits.is_ok()) return bits.status();
  h.quantization_bits = *bits;
  double fields[4] = {0, 0, 0, 0};
  for (double& field : fields) {
    Result<double> value = reader.get_f64("quantizer");
    if (!value.is_ok()) return value.status();
    field = *value;
  }
  h.grid_min = {fields[0], fields[1], fields[2]};
  h.quantization_step = fields[3];
  h.header_bytes = reader.position();
  return h;
}

Status LosslessPayloadDecoder::State::read_header() {
  Result<LosslessHeader> h = read_lossless_header(buffer.data(), buffer.size());
  if (!h.is_ok() && h.status().code() != StatusCode::kTruncated) {
    return fail(h.status().with_context("lossless header"));
  }
  if (!h.is_ok()) {
    if (last) {
      return fail(Status(StatusCode::kTruncated, "lossless header: " + h.status().message()));
    }
    return Status::ok();  // wait for more bytes
  }
  num_vertices = h->vertices;
  num_faces = h->faces;
  num_components = h->components;
  num_dummies = h->holes;
  const int bits = h->quantization_bits;
  const uint64_t max_faces = (payload_size + 16) * kMaxSymbolsPerPayloadByte;
  if (num_faces == 0 || num_faces > max_faces || num_faces >= kInvalidIndex / 3) {
    return fail(Status(StatusCode::kCorruptData,
                       "lossless header: " + std::to_string(num_faces) + " faces cannot fit in " +
                           std::to_string(payload_size) + " payload bytes"));
  }
  if (num_components == 0 || num_components * 4 > num_faces) {
    return fail(Status(StatusCode::kCorruptData,
                       "lossless header: " + std::to_string(num_components) + " components for " +
                           std::to_string(num_faces) + " faces"));
  }
  if (num_vertices < 4 || num_vertices > num_faces / 2 + 2 * num_components ||
      num_dummies >= num_vertices) {
    return fail(Status(StatusCode::kCorruptData,
                       "lossless header: " + std::to_string(num_vertices) + " vertices and " +
                           std::to_string(num_dummies) + " holes do not fit " +
                           std::to_string(num_faces) + " faces"));
  }
  if (Status range = check_in_range(bits, 1, kMaxQuantizationBits, "quantization bits",
                                    StatusCode::kCorruptData);
      !range.is_ok()) {
    return fail(range.with_context("lossless header"));
  }
  quantizer.min = h->grid_min;
  quantizer.step = h->quantization_step;
  quantizer.max_q = static_cast<int32_t>((1u << bits) - 1);
  // Every grid point must dequantize to a finite coordinate: the far corner of the grid too.
  const double fields[4] = {h->grid_min.x, h->grid_min.y, h->grid_min.z, h->quantization_step};
  bool finite = std::isfinite(fields[3]) && fields[3] > 0;
  for (int k = 0; k < 3 && finite; ++k) {
    finite = std::isfinite(fields[k]) && std::isfinite(fields[k] + quantizer.max_q * fields[3]);
  }
  if (!finite) {
    return fail(Status(StatusCode::kCorruptData,
                       "lossless header: the quantization grid (min " + std::to_string(fields[0]) +
                           ", " + std::to_string(fields[1]) + ", " + std::to_string(fields[2]) +
                           ", step " + std::to_string(fields[3]) +
                           ") does not map to finite coordinates"));
  }
  body_offset = h->header_bytes;
  // The declared counts are only bounded by the declared payload size, which a streamed file
  // may not live up to: reserve for what the bytes present can hold, grow with what decodes.
  clers.symbols.reserve(static_cast<size_t>(
      std::min<uint64_t>(num_faces - num_components, uint64_t{buffer.size()} * 64)));
  phase = Phase::kSymbols;
  return Status::ok();
}

Status LosslessPayloadDecoder::State::read_symbols() {
  if (!start_body(kMaxUnitBytes)) return Status::ok();
  const uint64_t expected = num_faces - num_components;
  while (clers.symbols.size() < expected && unit_available(kMaxUnitBytes)) {
    const uint32_t symbol = clers_models->by_context[prev2][prev1].decode(*rd);
    if (symbol >= kNumClersSymbols) {
      return fail(Status(
          StatusCode::kCorruptData,
          "lossless connectivity: invalid symbol at face " + std::to_string(clers.symbols.size())));
    }
    clers.symbols.push_back(static_cast<Clers>(symbol));
    if (symbol == static_cast<uint32_t>(Clers::kM)) {
      MergeInfo info;
      info.depth = clers_models->merge_depth.decode(*rd);
      info.offset = clers_models->merge_offset.decode(*rd);
      info.length = clers_models->merge_length.decode(*rd);
      clers.merges.push_back(info);
    }
    prev2 = prev1;
    prev1 = symbol;
  }
  if (clers.symbols.size() < expected) return Status::ok();
  return finish_connectivity();
}

Status LosslessPayloadDecoder::State::finish_connectivity() {
  if (Status status = rd->check("lossless connectivity"); !status.is_ok()) return fail(status);
  Result<std::vector<uint32_t>> starts = find_component_starts(clers.symbols, clers.merges);
  if (!starts.is_ok()) return fail(starts.status().with_context("lossless connectivity"));
  if (starts->size() != num_components) {
    return fail(Status(StatusCode::kCorruptData,
                       "lossless connectivity: " + std::to_string(starts->size()) +
                           " components, header says " + std::to_string(num_components)));
  }
  clers.component_starts = std::move(*starts);
  Result<std::vector<uint32_t>> offsets = compute_s_offsets(clers);
  if (!offsets.is_ok()) return fail(offsets.status().with_context("lossless connectivity"));
  connectivity.reserve(static_cast<size_t>(num_faces), static_cast<size_t>(num_vertices));
  size_t s = 0, m = 0;
  for (size_t k = 0; k < clers.symbols.size(); ++k) {
    if (connectivity.needs_component()) connectivity.start_component();
    const Clers symbol = clers.symbols[k];
    const uint32_t s_offset = symbol == Clers::kS ? (*offsets)[s++] : 0;
    const MergeInfo merge = symbol == Clers::kM ? clers.merges[m++] : MergeInfo{};
    Status status = connectivity.step(symbol, s_offset, merge);
    if (!status.is_ok()) {
      return fail(status.with_context("lossless connectivity, face " + std::to_string(k)));
    }
    if (connectivity.num_vertices() > num_vertices) break;
  }
  if (connectivity.num_vertices() != num_vertices) {
    return fail(Status(StatusCode::kCorruptData, "lossless connectivity: the clers string makes " +
                                                     std::to_string(connectivity.num_vertices()) +
                                                     " vertices, header says " +
                                                     std::to_string(num_vertices)));
  }
  // The geometry pass swings around every vertex: each edge must be glued to exactly one other
  // (a closed surface), which a consistent string guarantees; check rather than trust it.
  const std::vector<uint32_t>& opposites = connectivity.opposites();
  if (opposites.size() != connectivity.triangles().size() * 3) {
    return fail(
        Status(StatusCode::kCorruptData, "lossless connectivity: the surface is not closed"));
  }
  for (size_t c = 0; c < opposites.size(); ++c) {
    if (opposites[c] >= opposites.size() || opposites[opposites[c]] != c) {
      return fail(Status(StatusCode::kCorruptData, "lossless connectivity: corner " +
                                                       std::to_string(c) + " has no opposite"));
    }
  }
  pm.init(connectivity.triangles(), opposites, static_cast<uint32_t>(num_vertices));
  pm.max_q = quantizer.max_q;
  phase = Phase::kHoles;
  return read_holes();
}

Status LosslessPayloadDecoder::State::read_holes() {
  while (dummies_read < num_dummies && unit_available(kMaxUnitBytes)) {
    const uint64_t gap = geometry_models->hole_gap.decode(*rd);
    const uint64_t id = uint64_t{previous_dummy} + gap;
    if ((dummies_read > 0 && gap == 0) || id >= num_vertices) {
      return fail(Status(StatusCode::kCorruptData,
                         "lossless holes: dummy vertex " + std::to_string(id) + " out of order"));
    }
    pm.is_dummy[id] = 1;
    previous_dummy = static_cast<uint32_t>(id);
    ++dummies_read;
  }
  if (dummies_read < num_dummies) return Status::ok();
  for (const Triangle& f : connectivity.triangles()) {
    if (!pm.is_dummy[f[0]] && !pm.is_dummy[f[1]] && !pm.is_dummy[f[2]]) ++real_faces;
  }
  output_id.assign(static_cast<size_t>(num_vertices), kInvalidIndex);
  triangles.reserve(real_faces);
  positions.reserve(static_cast<size_t>(num_vertices - num_dummies));
  phase = Phase::kGeometry;
  return read_geometry();
}

Status LosslessPayloadDecoder::State::read_geometry() {
  const uint64_t real_vertices = num_vertices - num_dummies;
  while (positions.size() < real_vertices && unit_available(kMaxUnitBytes)) {
    const uint32_t v = pm.next_vertex();
    if (v == kInvalidIndex) break;
    if (!decode_vertex(*rd, *geometry_models, pm, v)) {
      return fail(Status(StatusCode::kCorruptData, "lossless geometry: vertex " +
                                                       std::to_string(positions.size()) +
                                                       " leaves the quantization grid"));
    }
    output_id[v] = static_cast<uint32_t>(positions.size());
    positions.push_back(quantizer.dequantize(pm.q[v]));
    expose_triangles_of(v);
  }
  if (positions.size() < real_vertices) return Status::ok();
  Status status = rd->check("lossless geometry");
  if (!status.is_ok()) return fail(status);
  // The range coder reads exactly the bytes its encoder wrote: anything left is not ours.
  if (body_offset + rd->position() != payload_size) {
    return fail(Status(StatusCode::kCorruptData, "lossless payload: the body ends after " +
                                                     std::to_string(body_offset + rd->position()) +
                                                     " of " + std::to_string(payload_size) +
                                                     " bytes"));
  }
  phase = Phase::kDone;
  return Status::ok();
}

// Hands out the faces around v that v completes.
void LosslessPayloadDecoder::State::expose_triangles_of(uint32_t /*v*/) {
  const std::vector<Triangle>& all = connectivity.triangles();
  for (const uint32_t c : pm.fan_corner) {
    const Triangle& f = all[c / 3];
    if (pm.decoded[f[0]] && pm.decoded[f[1]] && pm.decoded[f[2]]) {
      triangles.push_back({output_id[f[0]], output_id[f[1]], output_id[f[2]]});
    }
  }
}

LosslessPayloadDecoder::LosslessPayloadDecoder(size_t payload_size)
    : state_(std::make_unique<State>()) {
  state_->payload_size = payload_size;
}
LosslessPayloadDecoder::~LosslessPayloadDecoder() = default;
LosslessPayloadDecoder::LosslessPayloadDecoder(LosslessPayloadDecoder&&) noexcept = default;
LosslessPayloadDecoder& LosslessPayloadDecoder::operator=(LosslessPayloadDecoder&&) noexcept =
    default;

Status LosslessPayloadDecoder::feed(const uint8_t* data, size_t size) {
  return feed_payload(*state_, "lossless", data, size);
}

bool LosslessPayloadDecoder::done() const {
  return state_->phase == State::Phase::kDone;
}
const std::vector<glm::dvec3>& LosslessPayloadDecoder::positions() const {
  return state_->positions;
}
const std::vector<Triangle>& LosslessPayloadDecoder::triangles() const {
  return state_->triangles;
}
size_t LosslessPayloadDecoder::expected_triangles() const {
  return state_->real_faces;
}
size_t LosslessPayloadDecoder::bytes_consumed() const {
  return state_->rd ? state_->body_offset + state_->rd->position() : 0;
}

}  // namespace sww
