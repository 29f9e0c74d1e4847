// Geometry prediction of the lossless coder (internal to core/codec), shared by its encoder and
// decoder: the quantization grid, the order in which vertices are coded and their
// constrained multi-parallelogram prediction (after C. Touma and C. Gotsman, "Triangle mesh
// compression", 1998, and Draco), and the coding of one vertex's choice of parallelograms and
// residuals. The encoder picks, per vertex, the subset of the available parallelograms whose
// mean codes in the fewest bits under the current models; the decoder reads the choice. Both sides
// run exactly this code, so that the decoder rebuilds the encoder's predictions bit for bit.
//
// Header-only on purpose: this is the per-vertex loop of both coders, and out of line (a .cpp
// of its own) it costs them some 1.5 % more instructions (callgrind, bunny).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "codec/lossless_grid.h"
#include "codec/lossless_models.h"
#include "common/numeric.h"
#include "entropy/range_coder.h"
#include "mesh/corner_table.h"
#include "mesh/indexed_mesh.h"

namespace sww::lossless {

using QPoint = std::array<int32_t, 3>;

// The quantization grid: `max_q + 1` steps of `step` per axis from `min`.
struct Quantizer {
  glm::dvec3 min{0.0};
  double step = 1;
  int32_t max_q = 0;

  // The quantizer of `grid` (fit_lossless_grid()).
  static Quantizer on(const LosslessGrid& grid) {
    Quantizer qz;
    qz.min = grid.min;
    qz.step = grid.step;
    qz.max_q = static_cast<int32_t>(grid.max_index);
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

// Rounds sum / count to the nearest integer, halves away from zero (exact integer math).
inline int64_t rounded_mean(int64_t sum, int64_t count) {
  return sum >= 0 ? (sum + count / 2) / count : -((-sum + count / 2) / count);
}

// What encoder and decoder both know about the decoded mesh while positions arrive.
//
// Positions are coded in prediction-degree order (as Draco's high compression levels do): the
// next vertex is always one with the most parallelograms available among the vertices decoded
// so far, so that most vertices have two or three parallelograms to choose from.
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

  // The parallelograms available at vertex v (whose fan is loaded), in fan order, at most
  // kMaxParallelograms of them, and a fallback prediction for when there is none.
  struct Candidates {
    int count = 0;
    std::array<std::array<int64_t, 3>, kMaxParallelograms> point{};
    // How far each candidate lies from the mean of all (largest coordinate difference), in
    // buckets 0, 1-3, 4-15, 16+: a parallelogram across a crease stands out (a flag context).
    std::array<int, kMaxParallelograms> spread{};
    QPoint fallback{0, 0, 0};
    int activity = 0;  // the neighbourhood's activity bucket
  };

  void gather(Candidates* out) const {
    Candidates& c = *out;
    c.count = 0;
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
      if (c.count < kMaxParallelograms && decoded[y] && decoded[z]) {
        for (size_t a = 0; a < 3; ++a) {
          c.point[static_cast<size_t>(c.count)][a] = int64_t{q[x][a]} + q[y][a] - q[z][a];
        }
        ++c.count;
      }
    }
    int64_t total[3] = {0, 0, 0};
    for (int i = 0; i < c.count; ++i) {
      for (size_t a = 0; a < 3; ++a) total[a] += c.point[static_cast<size_t>(i)][a];
    }
    for (int i = 0; i < c.count; ++i) {
      int64_t deviation = 0;
      for (size_t a = 0; a < 3; ++a) {
        const int64_t d = c.point[static_cast<size_t>(i)][a] * c.count - total[a];
        deviation = std::max(deviation, d < 0 ? -d : d);
      }
      deviation /= c.count;
      c.spread[static_cast<size_t>(i)] = deviation == 0   ? 0
                                         : deviation < 4  ? 1
                                         : deviation < 16 ? 2
                                                          : 3;
    }
    if (activity_count > 0) {
      c.activity =
          std::min(kActivityBuckets - 1, (activity_sum + activity_count / 2) / activity_count);
    } else if (last_real != kInvalidIndex) {
      c.activity = std::min<int>(kActivityBuckets - 1, residual_bits[last_real]);
    } else {
      c.activity = kActivityBuckets - 1;
    }
    if (neighbour != kInvalidIndex) {
      c.fallback = q[neighbour];
    } else if (last_real != kInvalidIndex) {
      c.fallback = q[last_real];
    } else {
      c.fallback = {max_q / 2, max_q / 2, max_q / 2};
    }
  }

  // The mean of the candidates in `mask` (not empty), rounded and clamped to the grid.
  QPoint combine(const Candidates& c, uint32_t mask) const {
    int64_t sum[3] = {0, 0, 0};
    int64_t count = 0;
    for (int i = 0; i < c.count; ++i) {
      if ((mask >> i & 1u) == 0) continue;
      for (size_t a = 0; a < 3; ++a) sum[a] += c.point[static_cast<size_t>(i)][a];
      ++count;
    }
    QPoint prediction;
    for (size_t a = 0; a < 3; ++a) {
      prediction[a] =
          static_cast<int32_t>(std::clamp<int64_t>(rounded_mean(sum[a], count), 0, max_q));
    }
    return prediction;
  }
};

// The residual context of a vertex: the parallelograms available, capped at 3 (0 when it fell
// back to a neighbour). It is the same for every choice of parallelograms, so that choosing
// does not favour the contexts trained most.
inline int residual_context(const PredictionMesh::Candidates& c) {
  return std::min(3, c.count);
}

// The flags of the parallelograms a prediction uses (constrained multi-parallelogram
// prediction, as in Draco): with n > 1 candidates, one adaptive flag per candidate, with the
// candidate count, its index, whether one is used already and its spread as context; the last
// flag is implied when no earlier one is set. One candidate is always used.
inline void encode_mask(RangeEncoder& encoder, GeometryModels& models,
                        const PredictionMesh::Candidates& c, uint32_t mask) {
  const int n = c.count;
  if (n <= 1) return;
  bool any = false;
  for (int i = 0; i < n; ++i) {
    if (i == n - 1 && !any) return;
    const int bit = static_cast<int>(mask >> i & 1u);
    BitModel& model = models.use[n - 2][i][any ? 1 : 0][c.spread[static_cast<size_t>(i)]];
    encoder.encode(model, bit);
    any = any || bit != 0;
  }
}

inline uint32_t decode_mask(RangeDecoder& decoder, GeometryModels& models,
                            const PredictionMesh::Candidates& c) {
  const int n = c.count;
  if (n <= 1) return n == 1 ? 1u : 0u;
  uint32_t mask = 0;
  for (int i = 0; i < n; ++i) {
    if (i == n - 1 && mask == 0) return mask | 1u << i;
    const int bit =
        decoder.decode(models.use[n - 2][i][mask != 0 ? 1 : 0][c.spread[static_cast<size_t>(i)]]);
    mask |= static_cast<uint32_t>(bit) << i;
  }
  return mask;
}

// The cost in bits of coding `bit` with `model` (encoder side only), from a table of
// -log2 p over probabilities in steps of 2^-12.
inline double flag_cost(const BitModel& model, int bit) {
  static const std::array<float, 4097> kCost = [] {
    std::array<float, 4097> t{};
    for (size_t i = 0; i < t.size(); ++i) {
      t[i] = static_cast<float>(-std::log2(std::max(0.5, static_cast<double>(i)) / 4096.0));
    }
    return t;
  }();
  const uint32_t p0 = model.p0() >> (kProbBits - 12);
  return kCost[bit != 0 ? 4096 - p0 : p0];
}

inline double mask_cost(const GeometryModels& models, const PredictionMesh::Candidates& c,
                        uint32_t mask) {
  const int n = c.count;
  if (n <= 1) return 0;
  double bits = 0;
  bool any = false;
  for (int i = 0; i < n; ++i) {
    if (i == n - 1 && !any) break;
    const int bit = static_cast<int>(mask >> i & 1u);
    bits += flag_cost(models.use[n - 2][i][any ? 1 : 0][c.spread[static_cast<size_t>(i)]], bit);
    any = any || bit != 0;
  }
  return bits;
}

// The cost in bits of coding `value` with `coder` in its current state.
inline double residual_cost(const AdaptiveSIntCoder& coder, int64_t value) {
  if (value == 0) return flag_cost(coder.is_zero, 1);
  double bits = flag_cost(coder.is_zero, 0) + flag_cost(coder.is_negative, value < 0 ? 1 : 0);
  const auto m = static_cast<uint32_t>(std::min<int64_t>(std::abs(value), INT32_MAX) - 1);
  const AdaptiveUIntCoder& u = coder.magnitude;
  const int len = m == 0 ? 0 : 32 - __builtin_clz(m);
  uint32_t node = 1;
  for (int i = 5; i >= 0; --i) {
    const int bit = len >> i & 1;
    bits += flag_cost(u.length.nodes[node], bit);
    node = node << 1 | static_cast<uint32_t>(bit);
  }
  if (len < 2) return bits;
  const int below = len - 1;
  const int adaptive = std::min(below, AdaptiveUIntCoder::kAdaptiveMantissaBits);
  const int direct = below - adaptive;
  node = 1;
  for (int i = below - 1; i >= direct; --i) {
    const int bit = static_cast<int>(m >> i & 1u);
    bits += flag_cost(u.mantissa[static_cast<size_t>(len)].nodes[node], bit);
    node = node << 1 | static_cast<uint32_t>(bit);
  }
  return bits + direct;
}

// The subset of the candidates whose prediction costs the fewest bits, flags included.
inline uint32_t choose_mask(const PredictionMesh& pm, const GeometryModels& models,
                            const PredictionMesh::Candidates& c, const QPoint& actual) {
  const uint32_t all = (1u << c.count) - 1;
  uint32_t best = all;
  double best_cost = 0;
  for (uint32_t mask = all; mask > 0; --mask) {
    const QPoint prediction = pm.combine(c, mask);
    double cost = mask_cost(models, c, mask);
    const auto& coders = models.residual[residual_context(c)][c.activity];
    for (size_t a = 0; a < 3; ++a) {
      cost += residual_cost(coders[a], int64_t{actual[a]} - prediction[a]);
    }
    if (mask == all || cost < best_cost) {
      best = mask;
      best_cost = cost;
    }
  }
  return best;
}

// Codes one vertex's position against its prediction (encoder side).
inline void encode_vertex(RangeEncoder& encoder, GeometryModels& models, PredictionMesh& pm,
                          uint32_t v) {
  PredictionMesh::Candidates c;
  pm.load_fan(v);
  pm.gather(&c);
  QPoint prediction = c.fallback;
  int context = 0;
  if (c.count > 0) {
    const uint32_t mask = choose_mask(pm, models, c, pm.q[v]);
    encode_mask(encoder, models, c, mask);
    prediction = pm.combine(c, mask);
    context = residual_context(c);
  }
  uint32_t largest = 0;
  for (size_t k = 0; k < 3; ++k) {
    const int32_t residual = pm.q[v][k] - prediction[k];
    models.residual[context][c.activity][k].encode(encoder, residual);
    largest = std::max(largest, static_cast<uint32_t>(std::abs(residual)));
  }
  pm.residual_bits[v] = static_cast<uint8_t>(bit_length(largest));
  pm.mark_decoded(v);
}

// Decodes one vertex's position; false when it leaves the quantization grid.
inline bool decode_vertex(RangeDecoder& decoder, GeometryModels& models, PredictionMesh& pm,
                          uint32_t v) {
  PredictionMesh::Candidates c;
  pm.load_fan(v);
  pm.gather(&c);
  QPoint prediction = c.fallback;
  int context = 0;
  if (c.count > 0) {
    const uint32_t mask = decode_mask(decoder, models, c);
    prediction = pm.combine(c, mask);
    context = residual_context(c);
  }
  uint32_t largest = 0;
  for (size_t k = 0; k < 3; ++k) {
    const int32_t residual = models.residual[context][c.activity][k].decode(decoder);
    const int64_t value = int64_t{prediction[k]} + residual;
    if (value < 0 || value > pm.max_q) return false;
    pm.q[v][k] = static_cast<int32_t>(value);
    largest = std::max(largest, static_cast<uint32_t>(std::abs(residual)));
  }
  pm.residual_bits[v] = static_cast<uint8_t>(bit_length(largest));
  pm.mark_decoded(v);
  return true;
}

}  // namespace sww::lossless
