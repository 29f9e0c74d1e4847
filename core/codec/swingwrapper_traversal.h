// SwTraversal: the decoded mesh while it grows, shared by the SwingWrapper encoder
// (swingwrapper_encoder.cpp) and decoder (swingwrapper_decoder.cpp), with its two I/O policies.
// Internal to the codec module: include it from those two files only.
//
// Encoder and decoder run one and the same traversal, SwTraversal::code_face(), templated on
// an I/O policy: the encoder's writes the values it is given, the decoder's reads them. Every
// context, prediction and candidate list is computed from the decoded state only, so the two
// sides cannot drift apart.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "codec/swingwrapper_codec.h"
#include "common/numeric.h"
#include "edgebreaker/active_boundary.h"
#include "entropy/models.h"
#include "entropy/range_coder.h"
#include "geometry/dihedral.h"
#include "geometry/sizing.h"
#include "mesh/corner_table.h"

namespace sww {
namespace swingwrapper_internal {

constexpr uint32_t kNoSymbol = kNumClersSymbols;
constexpr uint32_t kSymbolContexts = 30 * (kNumClersSymbols + 1);
// 5 sizes of the previous residual x 3 prediction neighbour counts (residual_context()), per
// quantizer of the gate (k, k - 1, k + 1 with matched angles; k alone otherwise).
constexpr uint32_t kResidualContextsPerBits = 5 * 3;
constexpr uint32_t kResidualContexts = kResidualContextsPerBits * 3;

struct SwModels {
  BitTreeModel<1> hole[3];  // behind the gate: not a hole, a hole; a component's first face
  // Dummy-vertex holes: the flag before the symbol (context: dummies at the L and R tips), the
  // symbols of hole faces (context: the same), whether a C tip has a height code (context: gate
  // vertices on a hole) and the code.
  BitTreeModel<1> hole_gate[3];
  BitTreeModel<3> hole_symbol[3];
  BitTreeModel<1> has_height[3];
  AdaptiveUIntCoder height;
  AdaptiveSIntCoder lateral;
  BitTreeModel<3> symbol[kSymbolContexts];
  AdaptiveSIntCoder residual[kResidualContexts];
  AdaptiveUIntCoder s_rank, merge_depth, merge_offset;
  // A signalled field's code per C vertex (0, 1, 2 for -1, 0, +1); context: the previous code.
  BitTreeModel<2> sizing_code[3];
};

inline double distance(const glm::dvec3& p, const glm::dvec3& q) {
  const glm::dvec3 d = p - q;
  return std::sqrt(glm::dot(d, d));
}

inline uint32_t float_bits(double value) {
  const auto f = static_cast<float>(value);
  uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof(bits));
  return bits;
}

inline double from_float_bits(uint32_t bits) {
  float f = 0;
  std::memcpy(&f, &bits, sizeof(f));
  return static_cast<double>(f);
}

// What one face carries: given to the encoder, filled in by the decoder.
struct FaceValues {
  Clers symbol = Clers::kC;
  uint32_t hole = 0;  // the face closes a hole of M
  uint32_t angle_code = 0;
  uint32_t height_code = 0;  // dummy-vertex holes: the C tip's tip_height() code
  int32_t lateral_code = 0;  // and its tip_lateral() code
  int32_t sizing_code = 0;   // a signalled sizing field's code, -1..1
  uint32_t s_offset = 0;
  MergeInfo merge;
};

// Byte attribution of the encoder's output (see SwingWrapperEncodeStats).
enum class Part { kFirstVertices, kConnectivity, kGeometry, kSizing };

class EncodeIO {
 public:
  static constexpr bool kDecoding = false;

  template <int kBits>
  void tree(BitTreeModel<kBits>& model, uint32_t& value, Part part) {
    const size_t before = encoder.size();
    model.encode(encoder, value);
    account(part, before);
  }
  void uint(AdaptiveUIntCoder& model, uint32_t& value, Part part) {
    const size_t before = encoder.size();
    model.encode(encoder, value);
    account(part, before);
  }
  void sint(AdaptiveSIntCoder& model, int32_t& value, Part part) {
    const size_t before = encoder.size();
    model.encode(encoder, value);
    account(part, before);
  }
  void direct(uint32_t& value, int nbits, Part part) {
    const size_t before = encoder.size();
    encoder.encode_direct(value, nbits);
    account(part, before);
  }

  RangeEncoder encoder;
  size_t bytes[4] = {0, 0, 0, 0};

 private:
  void account(Part part, size_t before) {
    bytes[static_cast<int>(part)] += encoder.size() - before;
  }
};

class DecodeIO {
 public:
  static constexpr bool kDecoding = true;

  explicit DecodeIO(RangeDecoder* d) : decoder(d) {}
  template <int kBits>
  void tree(BitTreeModel<kBits>& model, uint32_t& value, Part) {
    value = model.decode(*decoder);
  }
  void uint(AdaptiveUIntCoder& model, uint32_t& value, Part) { value = model.decode(*decoder); }
  void sint(AdaptiveSIntCoder& model, int32_t& value, Part) { value = model.decode(*decoder); }
  void direct(uint32_t& value, int nbits, Part) { value = decoder->decode_direct(nbits); }

  RangeDecoder* decoder;
};

inline Status corrupt(const std::string& message) {
  return Status(StatusCode::kCorruptData, "swingwrapper: " + message);
}

// The decoded mesh while it grows, and everything both sides derive from it.
class SwTraversal {
 public:
  SwTraversal(const SwingWrapperHeader& header)
      : header_(header),
        quantizers_(header.angle_bits, header.sizing.matched_angles()),
        boundary_(false) {
    boundary_.enable_opposites();
    models_ = std::make_unique<SwModels>();
  }

  void reserve(size_t faces, size_t vertices) {
    boundary_.reserve(faces, vertices);
    positions_.reserve(vertices);
  }

  bool needs_component() const { return !boundary_.has_gate(); }
  size_t num_faces() const { return boundary_.triangles().size(); }
  size_t components() const { return components_; }
  double edge_length() const { return edge_length_; }
  const std::vector<glm::dvec3>& positions() const { return positions_; }
  const std::vector<Triangle>& triangles() const { return boundary_.triangles(); }
  size_t zero_residuals() const { return zero_residuals_; }

  // A component's first triangle; `first` holds the float bit patterns (encoder: from the
  // retiling, decoder: read). Derives L from the first component.
  template <class IO>
  Status code_component_start(IO& io, std::array<uint32_t, 9>& first, uint32_t& hole) {
    for (uint32_t& bits : first) io.direct(bits, 32, Part::kFirstVertices);
    std::array<glm::dvec3, 3> p;
    for (size_t k = 0; k < 9; ++k) {
      const double value = from_float_bits(first[k]);
      if (!std::isfinite(value)) return corrupt("a first vertex is not finite");
      p[k / 3][static_cast<glm::length_t>(k % 3)] = value;
    }
    if (components_ == 0) {
      edge_length_ = std::sqrt(glm::dot(p[1] - p[0], p[1] - p[0]));
      // The same constant and expression as the retiler's height (retile/retiler.cpp).
      height_ = edge_length_ * kSqrt3 / 2;
      if (!(edge_length_ > 0) || !std::isfinite(height_)) {
        return corrupt("the first two vertices coincide (L = 0)");
      }
      sizing_.reset(header_.sizing, edge_length_);
    }
    const auto v = static_cast<uint32_t>(positions_.size());
    positions_.insert(positions_.end(), p.begin(), p.end());
    boundary_.start_component(v, v + 1, v + 2);
    ++components_;
    prev1_ = prev2_ = kNoSymbol;
    face_label_ = kFirstFaceLabel;
    code_hole(io, 2, hole);
    sync_sizing();
    return Status::ok();
  }

  // Feeds the faces added since the last call to the sizing field, in order, as the retiler
  // does (retile/growth.cpp): all but those touching a hole's dummy vertex.
  void sync_sizing() {
    if (!header_.sizing.enabled()) return;  // a uniform L reads nothing of the field
    const std::vector<Triangle>& tris = boundary_.triangles();
    for (; sized_faces_ < tris.size(); ++sized_faces_) {
      const Triangle& t = tris[sized_faces_];
      if (boundary_.is_dummy(t[0]) || boundary_.is_dummy(t[1]) || boundary_.is_dummy(t[2]))
        continue;
      sizing_.add_face(t[0], t[1], t[2], positions_[t[0]], positions_[t[1]], positions_[t[2]]);
    }
  }

  // The hole flag of the face just added (with_holes streams only); context: the flag of the
  // face behind its gate, or 2 for a component's first face.
  template <class IO>
  void code_hole(IO& io, uint32_t context, uint32_t& hole) {
    if (header_.has_holes) {
      io.tree(models_->hole[context], hole, Part::kConnectivity);
    } else {
      hole = 0;
    }
    record_hole(hole);
  }

  // Keeps the hole flag of the face just added; only the other faces are delivered.
  void record_hole(uint32_t hole) {
    holes_.push_back(static_cast<uint8_t>(hole));
    if (hole == 0) {
      visible_.push_back(boundary_.triangles().back());
      visible_labels_.push_back(face_label_);
    }
  }

  const std::vector<Triangle>& visible_triangles() const { return visible_; }
  // The label of each of visible_triangles() (see PayloadDecoder::labels()).
  const std::vector<uint8_t>& visible_labels() const { return visible_labels_; }
  const std::vector<uint8_t>& hole_flags() const { return holes_; }

  // One face across the current gate: its symbol, then what the symbol carries, then the
  // hole bookkeeping.
  template <class IO>
  Status code_face(IO& io, FaceValues& values) {
    const ActiveBoundary::Gate gate = boundary_.gate();
    set_gate_length(gate);
    const Prediction p = predict(gate);
    uint32_t symbol = static_cast<uint32_t>(values.symbol);
    const bool hole_first = code_symbol(io, gate, p, values, symbol);
    if (symbol >= kNumClersSymbols) return corrupt("invalid clers symbol");
    values.symbol = static_cast<Clers>(symbol);
    face_label_ = static_cast<uint8_t>(symbol);
    const Result<uint32_t> face = apply_symbol(io, gate, p, hole_first, values);
    if (!face.is_ok()) return face.status();
    SWW_RETURN_IF_ERROR(code_face_hole(io, gate, values));
    sync_sizing();
    prev2_ = prev1_;
    prev1_ = symbol;
    return Status::ok();
  }

 private:
  struct Prediction {
    GateFrame frame;
    uint32_t code = 0;
    int neighbours = 0;  // dihedral angles the prediction averaged
    glm::dvec3 tip{0.0};
  };

  // L_g and its height at the gate (L when uniform).
  void set_gate_length(const ActiveBoundary::Gate& gate) {
    if (header_.sizing.enabled()) {
      gate_length_ = sizing_.gate_length(gate.a, gate.b, gate.behind);
      gate_height_ = SizingField::height_of(gate_length_);
    } else {
      gate_length_ = edge_length_;
      gate_height_ = height_;
    }
    gate_quantizer_ = quantizers_.index_for(gate_length_, edge_length_);
  }

  const AngleQuantizer& gate_quantizer() const { return quantizers_[gate_quantizer_]; }
  // The last angle code as a code of the gate's quantizer.
  uint32_t last_code_in_gate_bits() const {
    return quantizers_.convert(last_code_, last_quantizer_, gate_quantizer_);
  }

  // The face's symbol, after its hole flag with dummy-vertex holes. Returns whether the face
  // closes a hole with its flag coded first (its symbol then has the hole contexts).
  template <class IO>
  bool code_symbol(IO& io, const ActiveBoundary::Gate& gate, const Prediction& p,
                   FaceValues& values, uint32_t& symbol) {
    const bool dummies = header_.has_dummies;
    uint32_t dummy_context = 0;
    if (dummies) {
      dummy_context =
          (boundary_.is_dummy(boundary_.node_vertex(boundary_.left_tip_node())) ? 1u : 0u) +
          (boundary_.is_dummy(boundary_.node_vertex(boundary_.right_tip_node())) ? 1u : 0u);
      io.tree(models_->hole_gate[dummy_context], values.hole, Part::kConnectivity);
    }
    const bool hole_first = dummies && values.hole != 0;
    if (hole_first) {
      io.tree(models_->hole_symbol[dummy_context], symbol, Part::kConnectivity);
    } else {
      io.tree(models_->symbol[symbol_context(gate, p)], symbol, Part::kConnectivity);
    }
    return hole_first;
  }

  // Codes what the symbol carries and adds its face; returns the face.
  template <class IO>
  Result<uint32_t> apply_symbol(IO& io, const ActiveBoundary::Gate& gate, const Prediction& p,
                                bool hole_first, FaceValues& values) {
    switch (values.symbol) {
      case Clers::kC:
        return apply_c(io, gate, p, hole_first, values);
      case Clers::kL:
        return boundary_.apply_l();
      case Clers::kR:
        return boundary_.apply_r();
      case Clers::kE:
        return boundary_.apply_e();
      case Clers::kS:
        SWW_RETURN_IF_ERROR(code_s_tip(io, gate, p, hole_first, values));
        return boundary_.apply_s(values.s_offset);
      case Clers::kM:
        io.uint(models_->merge_depth, values.merge.depth, Part::kConnectivity);
        io.uint(models_->merge_offset, values.merge.offset, Part::kConnectivity);
        if (values.merge.depth >= boundary_.stack_size()) {
          return corrupt("M names stacked loop " + std::to_string(values.merge.depth) + " of " +
                         std::to_string(boundary_.stack_size()));
        }
        return boundary_.apply_m(values.merge.depth, values.merge.offset);
    }
    return 0u;
  }

  // A C face: its new tip, from the angle (and height) codes or, for a hole, a dummy vertex.
  template <class IO>
  Result<uint32_t> apply_c(IO& io, const ActiveBoundary::Gate& gate, const Prediction& p,
                           bool hole_first, FaceValues& values) {
    const auto v = static_cast<uint32_t>(positions_.size());
    if (hole_first) {
      // A hole's dummy vertex: no geometry, kept at the gate's midpoint.
      positions_.push_back(p.frame.mid);
      boundary_.mark_dummy(v);
      return boundary_.apply_c(v);
    }
    if (header_.sizing.signalled()) SWW_RETURN_IF_ERROR(code_sizing(io, values));
    SWW_RETURN_IF_ERROR(code_angle(io, p, values));
    if (header_.has_dummies) SWW_RETURN_IF_ERROR(code_height(io, gate, values));
    positions_.push_back(gate_quantizer().place_tip(p.frame,
                                                    tip_height(gate_height_, values.height_code),
                                                    values.angle_code) +
                         tip_lateral(gate_height_, values.lateral_code) * p.frame.e);
    sizing_.set_vertex_length(v, gate_length_);
    return boundary_.apply_c(v);
  }

  // After the face is added: its hole flag (coded here unless it came before the symbol), and
  // with dummy-vertex holes the marks near holes and the skip past gates of hole faces.
  template <class IO>
  Status code_face_hole(IO& io, const ActiveBoundary::Gate& gate, FaceValues& values) {
    if (!header_.has_dummies) {
      code_hole(io, holes_[gate.face], values.hole);
      return Status::ok();
    }
    record_hole(values.hole);
    if (values.hole != 0) {
      if (near_hole_.size() < positions_.size()) near_hole_.resize(positions_.size(), 0);
      near_hole_[gate.a] = near_hole_[gate.b] = 1;
    }
    if (Status skipped = boundary_.skip_dummy_gates(); !skipped.is_ok())
      return corrupt(skipped.message());
    return Status::ok();
  }

  // The predicted C tip at the gate.
  Prediction predict(const ActiveBoundary::Gate& gate) const {
    Prediction p;
    p.frame = gate_frame(positions_[gate.a], positions_[gate.b], positions_[gate.behind]);
    switch (header_.angle_prediction) {
      case SwAnglePrediction::kZero:
        break;
      case SwAnglePrediction::kPrevious:
        p.code = last_code_in_gate_bits();
        break;
      case SwAnglePrediction::kNeighbours:
        p.code = neighbour_prediction(gate, &p.neighbours);
        break;
    }
    p.tip = gate_quantizer().place_tip(p.frame, gate_height_, p.code);
    return p;
  }

  // The dihedral angles across the two other edges of the face behind the gate, averaged.
  uint32_t neighbour_prediction(const ActiveBoundary::Gate& gate, int* used) const {
    const std::vector<Triangle>& tris = boundary_.triangles();
    const std::vector<uint32_t>& opp = boundary_.opposites();
    double sum = 0;
    int count = 0;
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t c = 3 * gate.face + k;
      if (tris[gate.face][k] == gate.behind || opp[c] == kInvalidIndex) continue;
      const uint32_t x = tris[gate.face][CornerTable::next(c) % 3];
      const uint32_t y = tris[gate.face][CornerTable::prev(c) % 3];
      const uint32_t n = tris[opp[c] / 3][opp[c] % 3];
      const GateFrame f = gate_frame(positions_[x], positions_[y], positions_[tris[gate.face][k]]);
      sum += tip_angle(f, positions_[n]);
      ++count;
    }
    *used = count;
    if (count == 0) return last_code_in_gate_bits();
    return gate_quantizer().quantize(sum / count);
  }

  // Where the predicted tip falls relative to the L and R tips, with the previous symbol.
  uint32_t symbol_context(const ActiveBoundary::Gate& gate, const Prediction& p) const {
    if (header_.clers_context == SwClersContext::kOrder2) return prev2_ * 7 + prev1_;
    const uint32_t left = boundary_.left_tip_node(), right = boundary_.right_tip_node();
    const auto bucket = [&](uint32_t node) {
      const double d = distance(p.tip, positions_[boundary_.node_vertex(node)]) / gate_length_;
      return d < 0.25 ? 0u : d < 0.5 ? 1u : d < 0.75 ? 2u : d < 1.0 ? 3u : 4u;
    };
    (void)gate;
    const uint32_t where =
        left == right ? 25 + std::min(bucket(right), 4u) : bucket(left) * 5 + bucket(right);
    return where * 7 + prev1_;
  }

  uint32_t residual_context(const Prediction& p) const {
    const auto size = static_cast<uint32_t>(
        std::min(bit_length(static_cast<uint32_t>(std::abs(prev_residual_))), 4));
    return size * 3 + static_cast<uint32_t>(std::min(p.neighbours, 2));
  }

  // A signalled field's code, which sets L_g (and the tip's height) for this C vertex.
  template <class IO>
  Status code_sizing(IO& io, FaceValues& values) {
    uint32_t symbol = static_cast<uint32_t>(values.sizing_code + 1);
    io.tree(models_->sizing_code[last_sizing_symbol_], symbol, Part::kSizing);
    if (symbol > 2) return corrupt("sizing code " + std::to_string(symbol) + " is not 0..2");
    values.sizing_code = static_cast<int32_t>(symbol) - 1;
    last_sizing_symbol_ = symbol;
    gate_length_ = sizing_.coded_length(gate_length_, values.sizing_code);  // from gate_length()
    gate_height_ = SizingField::height_of(gate_length_);
    return Status::ok();
  }

  template <class IO>
  Status code_angle(IO& io, const Prediction& p, FaceValues& values) {
    const int bits = gate_quantizer().bits();
    const uint32_t mask = (1u << bits) - 1;
    const int32_t half = 1 << (bits - 1);
    int32_t residual = 0;
    if (!IO::kDecoding) {
      residual =
          static_cast<int32_t>((values.angle_code - p.code + static_cast<uint32_t>(half)) & mask) -
          half;
    }
    // The gate's quantizer picks the contexts' group (k alone: the first).
    const auto group = static_cast<uint32_t>(gate_quantizer_);
    io.sint(models_->residual[residual_context(p) + kResidualContextsPerBits * group], residual,
            Part::kGeometry);
    if (residual < -half || residual >= half) {
      return corrupt("angle residual " + std::to_string(residual) + " exceeds " +
                     std::to_string(bits) + " bits");
    }
    values.angle_code = (p.code + static_cast<uint32_t>(residual)) & mask;
    prev_residual_ = residual;
    last_code_ = values.angle_code;
    last_quantizer_ = gate_quantizer_;
    if (residual == 0) ++zero_residuals_;
    return Status::ok();
  }

  // A C tip's height code (dummy-vertex holes): 0 but for tips on M's boundary.
  template <class IO>
  Status code_height(IO& io, const ActiveBoundary::Gate& gate, FaceValues& values) {
    const auto on_hole = [&](uint32_t v) { return v < near_hole_.size() && near_hole_[v] != 0; };
    const uint32_t context = (on_hole(gate.a) ? 1u : 0u) + (on_hole(gate.b) ? 1u : 0u);
    uint32_t coded = values.height_code != 0 ? 1u : 0u;
    io.tree(models_->has_height[context], coded, Part::kGeometry);
    if (coded == 0) {
      values.height_code = 0;
      values.lateral_code = 0;
      return Status::ok();
    }
    uint32_t code = values.height_code - 1;
    io.uint(models_->height, code, Part::kGeometry);
    if (code + 1 > kMaxTipHeightCode) {
      return corrupt("tip height code " + std::to_string(code + 1) + " exceeds " +
                     std::to_string(kMaxTipHeightCode));
    }
    values.height_code = code + 1;
    io.sint(models_->lateral, values.lateral_code, Part::kGeometry);
    if (values.lateral_code < -kMaxTipLateral || values.lateral_code > kMaxTipLateral) {
      return corrupt("tip lateral code " + std::to_string(values.lateral_code) + " exceeds " +
                     std::to_string(kMaxTipLateral));
    }
    return Status::ok();
  }

  // An S tip: its rank among the current loop's possible tips by distance to the prediction
  // (with dummy-vertex holes: among the dummy vertices for a hole face, the others otherwise).
  template <class IO>
  Status code_s_tip(IO& io, const ActiveBoundary::Gate& gate, const Prediction& p, bool hole,
                    FaceValues& values) {
    std::vector<std::pair<double, uint32_t>>& cands = candidates_;
    cands.clear();
    const uint32_t h = boundary_.node_next(gate.node);
    uint32_t offset = 0;
    const uint32_t left = boundary_.left_tip_node();
    // Offsets 0 and 1 are the gate's end and the R tip; the L tip and the gate node end the loop.
    for (uint32_t n = h; n != left && n != gate.node; n = boundary_.node_next(n), ++offset) {
      const uint32_t v = boundary_.node_vertex(n);
      if (offset >= 2 && v != gate.a && v != gate.b &&
          (!header_.has_dummies || boundary_.is_dummy(v) == hole)) {
        const glm::dvec3 d = positions_[v] - p.tip;
        const double key = glm::dot(d, d);
        // NaN (from a damaged file) sorts last, so that the order is total on every platform.
        cands.emplace_back(std::isnan(key) ? HUGE_VAL : key, offset);
      }
    }
    // The rank of the tip among the candidates by distance to the prediction, then offset (a
    // total order: offsets differ), without sorting them all: the encoder counts, the decoder
    // selects.
    uint32_t rank = 0;
    if (!IO::kDecoding) {
      const auto tip = std::find_if(cands.begin(), cands.end(),
                                    [&](const auto& c) { return c.second == values.s_offset; });
      if (tip == cands.end()) return Status(StatusCode::kInternal, "S tip not on the loop");
      const std::pair<double, uint32_t> key = *tip;
      rank = static_cast<uint32_t>(
          std::count_if(cands.begin(), cands.end(), [&](const auto& c) { return c < key; }));
    }
    io.uint(models_->s_rank, rank, Part::kConnectivity);
    if (rank >= cands.size()) {
      return corrupt("S rank " + std::to_string(rank) + " of " + std::to_string(cands.size()));
    }
    if (IO::kDecoding) {
      std::nth_element(cands.begin(), cands.begin() + rank, cands.end());
      values.s_offset = cands[rank].second;
    }
    return Status::ok();
  }

  SwingWrapperHeader header_;
  GateQuantizers quantizers_;
  int gate_quantizer_ = 0;  // the current gate's, in quantizers_ (set_gate_length())
  int last_quantizer_ = 0;  // last_code_'s
  ActiveBoundary boundary_;
  std::unique_ptr<SwModels> models_;
  uint32_t last_sizing_symbol_ = 1;  // the previous sizing code's symbol (1: code 0)
  std::vector<uint8_t> holes_;       // per face
  std::vector<uint8_t> near_hole_;   // per vertex: on a hole face (dummy-vertex holes)
  std::vector<Triangle> visible_;    // the faces that are not holes, in order
  std::vector<uint8_t> visible_labels_;
  uint8_t face_label_ = kFirstFaceLabel;  // of the face being coded
  std::vector<glm::dvec3> positions_;
  std::vector<std::pair<double, uint32_t>> candidates_;
  double edge_length_ = 0, height_ = 0;
  double gate_length_ = 0, gate_height_ = 0;  // L_g at the current gate (L when uniform)
  SizingField sizing_;
  size_t sized_faces_ = 0;
  size_t components_ = 0;
  uint32_t prev1_ = kNoSymbol, prev2_ = kNoSymbol;
  int32_t prev_residual_ = 0;
  uint32_t last_code_ = 0;
  size_t zero_residuals_ = 0;
};

}  // namespace swingwrapper_internal
}  // namespace sww
