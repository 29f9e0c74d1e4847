// SwingWrapper encoder and incremental decoder (see swingwrapper_codec.h).
//
// Encoder and decoder run one and the same traversal, SwTraversal::code_face(), templated on
// an I/O policy: the encoder's writes the values it is given, the decoder's reads them. Every
// context, prediction and candidate list is computed from the decoded state only, so the two
// sides cannot drift apart.
#include "codec/swingwrapper_codec.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <optional>
#include <string>
#include <utility>

#include "bitstream/byte_io.h"
#include "bitstream/container.h"
#include "codec/payload_feed.h"
#include "common/checks.h"
#include "common/numeric.h"
#include "edgebreaker/active_boundary.h"
#include "entropy/models.h"
#include "entropy/range_coder.h"
#include "geometry/dihedral.h"
#include "mesh/corner_table.h"
#include "retile/retiler.h"

namespace sww {
namespace {

// One face with its data, or one component start, never needs more input bytes than this:
// a symbol (3 decisions) plus an M (two integers of 8 decisions and 4 direct bytes each), or
// 36 bytes of first vertices (see kMaxBytesPerDecision).
constexpr size_t kMaxUnitBytes = 128;
// An adaptive decision costs at least about 0.0032 bits, a symbol three of them.
constexpr uint64_t kMaxSymbolsPerPayloadByte = 1000;
constexpr size_t kFirstVertexBytes = 36;
constexpr uint32_t kNoSymbol = kNumClersSymbols;
constexpr uint32_t kSymbolContexts = 30 * (kNumClersSymbols + 1);
constexpr uint32_t kResidualContexts = 5 * 3;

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
};

double distance(const glm::dvec3& p, const glm::dvec3& q) {
  const glm::dvec3 d = p - q;
  return std::sqrt(glm::dot(d, d));
}

uint32_t float_bits(double value) {
  const auto f = static_cast<float>(value);
  uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof(bits));
  return bits;
}

double from_float_bits(uint32_t bits) {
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
  uint32_t s_offset = 0;
  MergeInfo merge;
};

// Byte attribution of the encoder's output (see SwingWrapperEncodeStats).
enum class Part { kFirstVertices, kConnectivity, kGeometry };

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
  size_t bytes[3] = {0, 0, 0};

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

Status corrupt(const std::string& message) {
  return Status(StatusCode::kCorruptData, "swingwrapper: " + message);
}

// The decoded mesh while it grows, and everything both sides derive from it.
class SwTraversal {
 public:
  SwTraversal(const SwingWrapperHeader& header)
      : header_(header), quantizer_(header.angle_bits), boundary_(false) {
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
    code_hole(io, 2, hole);
    sync_sizing();
    return Status::ok();
  }

  // Feeds the faces added since the last call to the sizing field, in order, as the retiler
  // does (retile/growth.cpp): all but those touching a hole's dummy vertex.
  void sync_sizing() {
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
    if (hole == 0) visible_.push_back(boundary_.triangles().back());
  }

  const std::vector<Triangle>& visible_triangles() const { return visible_; }
  const std::vector<uint8_t>& hole_flags() const { return holes_; }

  // One face across the current gate.
  template <class IO>
  Status code_face(IO& io, FaceValues& values) {
    const ActiveBoundary::Gate gate = boundary_.gate();
    if (header_.sizing.enabled()) {
      gate_length_ = sizing_.gate_length(gate.a, gate.b, gate.behind);
      gate_height_ = SizingField::height_of(gate_length_);
    } else {
      gate_length_ = edge_length_;
      gate_height_ = height_;
    }
    const Prediction p = predict(gate);
    uint32_t symbol = static_cast<uint32_t>(values.symbol);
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
    if (symbol >= kNumClersSymbols) return corrupt("invalid clers symbol");
    values.symbol = static_cast<Clers>(symbol);
    Result<uint32_t> face = 0u;
    switch (values.symbol) {
      case Clers::kC: {
        const auto v = static_cast<uint32_t>(positions_.size());
        if (hole_first) {
          // A hole's dummy vertex: no geometry, kept at the gate's midpoint.
          positions_.push_back(p.frame.mid);
          boundary_.mark_dummy(v);
          face = boundary_.apply_c(v);
          break;
        }
        SWW_RETURN_IF_ERROR(code_angle(io, p, values));
        if (dummies) SWW_RETURN_IF_ERROR(code_height(io, gate, values));
        positions_.push_back(quantizer_.place_tip(p.frame,
                                                  tip_height(gate_height_, values.height_code),
                                                  values.angle_code) +
                             tip_lateral(gate_height_, values.lateral_code) * p.frame.e);
        sizing_.set_vertex_length(v, gate_length_);
        face = boundary_.apply_c(v);
        break;
      }
      case Clers::kL:
        face = boundary_.apply_l();
        break;
      case Clers::kR:
        face = boundary_.apply_r();
        break;
      case Clers::kE:
        face = boundary_.apply_e();
        break;
      case Clers::kS:
        SWW_RETURN_IF_ERROR(code_s_tip(io, gate, p, hole_first, values));
        face = boundary_.apply_s(values.s_offset);
        break;
      case Clers::kM:
        io.uint(models_->merge_depth, values.merge.depth, Part::kConnectivity);
        io.uint(models_->merge_offset, values.merge.offset, Part::kConnectivity);
        if (values.merge.depth >= boundary_.stack_size()) {
          return corrupt("M names stacked loop " + std::to_string(values.merge.depth) + " of " +
                         std::to_string(boundary_.stack_size()));
        }
        face = boundary_.apply_m(values.merge.depth, values.merge.offset);
        break;
    }
    if (!face.is_ok()) return face.status();
    if (dummies) {
      record_hole(values.hole);
      if (values.hole != 0) {
        if (near_hole_.size() < positions_.size()) near_hole_.resize(positions_.size(), 0);
        near_hole_[gate.a] = near_hole_[gate.b] = 1;
      }
      if (Status skipped = boundary_.skip_dummy_gates(); !skipped.is_ok())
        return corrupt(skipped.message());
    } else {
      code_hole(io, holes_[gate.face], values.hole);
    }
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

  // The predicted C tip at the gate.
  Prediction predict(const ActiveBoundary::Gate& gate) const {
    Prediction p;
    p.frame = gate_frame(positions_[gate.a], positions_[gate.b], positions_[gate.behind]);
    switch (header_.angle_prediction) {
      case SwAnglePrediction::kZero:
        break;
      case SwAnglePrediction::kPrevious:
        p.code = last_code_;
        break;
      case SwAnglePrediction::kNeighbours:
        p.code = neighbour_prediction(gate, &p.neighbours);
        break;
    }
    p.tip = quantizer_.place_tip(p.frame, gate_height_, p.code);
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
    if (count == 0) return last_code_;
    return quantizer_.quantize(sum / count);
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

  template <class IO>
  Status code_angle(IO& io, const Prediction& p, FaceValues& values) {
    const int bits = header_.angle_bits;
    const uint32_t mask = (1u << bits) - 1;
    const int32_t half = 1 << (bits - 1);
    int32_t residual = 0;
    if (!IO::kDecoding) {
      residual =
          static_cast<int32_t>((values.angle_code - p.code + static_cast<uint32_t>(half)) & mask) -
          half;
    }
    io.sint(models_->residual[residual_context(p)], residual, Part::kGeometry);
    if (residual < -half || residual >= half) {
      return corrupt("angle residual " + std::to_string(residual) + " exceeds " +
                     std::to_string(bits) + " bits");
    }
    values.angle_code = (p.code + static_cast<uint32_t>(residual)) & mask;
    prev_residual_ = residual;
    last_code_ = values.angle_code;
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
        cands.emplace_back(glm::dot(d, d), offset);
      }
    }
    std::sort(cands.begin(), cands.end());
    uint32_t rank = 0;
    if (!IO::kDecoding) {
      while (rank < cands.size() && cands[rank].second != values.s_offset) ++rank;
      if (rank == cands.size()) return Status(StatusCode::kInternal, "S tip not on the loop");
    }
    io.uint(models_->s_rank, rank, Part::kConnectivity);
    if (rank >= cands.size()) {
      return corrupt("S rank " + std::to_string(rank) + " of " + std::to_string(cands.size()));
    }
    values.s_offset = cands[rank].second;
    return Status::ok();
  }

  SwingWrapperHeader header_;
  AngleQuantizer quantizer_;
  ActiveBoundary boundary_;
  std::unique_ptr<SwModels> models_;
  std::vector<uint8_t> holes_;      // per face
  std::vector<uint8_t> near_hole_;  // per vertex: on a hole face (dummy-vertex holes)
  std::vector<Triangle> visible_;   // the faces that are not holes, in order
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

void write_header(ByteWriter& w, const SwingWrapperHeader& h) {
  w.put_u8(static_cast<uint8_t>(
      static_cast<uint8_t>(h.clers_context) | (static_cast<uint8_t>(h.angle_prediction) << 4) |
      (h.sizing.enabled() ? 0x08 : 0) | (h.has_dummies ? 0x40 : 0) | (h.has_holes ? 0x80 : 0)));
  w.put_u8(static_cast<uint8_t>(h.angle_bits));
  if (h.sizing.enabled()) {
    for (uint8_t b :
         {h.sizing.strength, h.sizing.range, h.sizing.reference, h.sizing.grading, h.sizing.rule})
      w.put_u8(b);
  }
  w.put_varint(h.vertices);
  w.put_varint(h.faces);
  w.put_varint(h.components);
}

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

// ---------------------------------------------------------------------------------------------
// Encoder.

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
  write_header(writer, header);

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

// ---------------------------------------------------------------------------------------------
// Header.

Result<SwingWrapperHeader> parse_swingwrapper_header(const uint8_t* payload, size_t size,
                                                     size_t payload_size) {
  ByteReader reader(payload, size);
  Result<uint8_t> format = reader.get_u8("format");
  if (!format.is_ok()) return format.status().with_context("swingwrapper header");
  Result<uint8_t> bits = reader.get_u8("angle bits");
  if (!bits.is_ok()) return bits.status().with_context("swingwrapper header");
  SizingParams sizing;
  if ((*format & 0x08) != 0) {
    uint8_t* fields[5] = {&sizing.strength, &sizing.range, &sizing.reference, &sizing.grading,
                          &sizing.rule};
    for (uint8_t* field : fields) {
      Result<uint8_t> b = reader.get_u8("sizing parameters");
      if (!b.is_ok()) return b.status().with_context("swingwrapper header");
      *field = *b;
    }
  }
  Result<uint64_t> counts[3] = {reader.get_varint("vertex count"), 0u, 0u};
  if (counts[0].is_ok()) counts[1] = reader.get_varint("face count");
  if (counts[0].is_ok() && counts[1].is_ok()) counts[2] = reader.get_varint("component count");
  for (const Result<uint64_t>& count : counts) {
    if (!count.is_ok()) return count.status().with_context("swingwrapper header");
  }
  SwingWrapperHeader h;
  const uint8_t clers_context = *format & 0x07;
  const auto prediction = static_cast<uint8_t>((*format >> 4) & 0x03);
  h.has_holes = (*format & 0x80) != 0;
  h.has_dummies = (*format & 0x40) != 0;
  if (h.has_dummies && !h.has_holes) {
    return Status(StatusCode::kUnsupported,
                  "swingwrapper header: dummy-vertex holes without hole flags (format byte " +
                      std::to_string(*format) + ")");
  }
  if (clers_context >= kNumSwClersContexts || prediction >= kNumSwAnglePredictions) {
    return Status(StatusCode::kUnsupported,
                  "swingwrapper header: unknown format byte " + std::to_string(*format));
  }
  if ((*format & 0x08) != 0 && sizing.strength == 0) {
    return corrupt("header: the adaptive edge length flag is set with strength 0");
  }
  SWW_RETURN_IF_ERROR(check_sizing_params(sizing).with_context("swingwrapper: header"));
  h.clers_context = static_cast<SwClersContext>(clers_context);
  h.angle_prediction = static_cast<SwAnglePrediction>(prediction);
  h.angle_bits = *bits;
  h.sizing = sizing;
  h.vertices = *counts[0];
  h.faces = *counts[1];
  h.components = *counts[2];
  h.header_bytes = reader.position();
  SWW_RETURN_IF_ERROR(check_in_range(h.angle_bits, kMinAngleBits, kMaxAngleBits, "angle bits",
                                     StatusCode::kCorruptData)
                          .with_context("swingwrapper: header"));
  const uint64_t body = payload_size > h.header_bytes ? payload_size - h.header_bytes : 0;
  if (h.components == 0 || h.components * kFirstVertexBytes > body) {
    return corrupt("header: " + std::to_string(h.components) + " components need " +
                   std::to_string(kFirstVertexBytes) + " bytes each, " + std::to_string(body) +
                   " body bytes remain");
  }
  if (h.faces < 4 * h.components || h.faces > (body + 16) * kMaxSymbolsPerPayloadByte ||
      h.faces >= kInvalidIndex / 3) {
    return corrupt("header: " + std::to_string(h.faces) + " faces cannot fit in " +
                   std::to_string(body) + " body bytes");
  }
  if (h.vertices < 4 * h.components || h.vertices > h.faces / 2 + 2 * h.components) {
    return corrupt("header: " + std::to_string(h.vertices) + " vertices do not fit " +
                   std::to_string(h.faces) + " faces");
  }
  return h;
}

// ---------------------------------------------------------------------------------------------
// Incremental decoder.

struct SwingWrapperPayloadDecoder::State : PayloadFeed {
  enum class Phase { kHeader, kBody, kDone, kFailed };

  Phase phase = Phase::kHeader;
  SwingWrapperHeader header;
  std::optional<SwTraversal> traversal;

  Status fail(Status status) {
    phase = Phase::kFailed;
    error = std::move(status);
    return error;
  }
  Status decode_available();
  Status read_header();
  Status read_body();
};

Status SwingWrapperPayloadDecoder::State::decode_available() {
  if (phase == Phase::kHeader) SWW_RETURN_IF_ERROR(read_header());
  if (phase == Phase::kBody) SWW_RETURN_IF_ERROR(read_body());
  return Status::ok();
}

Status SwingWrapperPayloadDecoder::State::read_header() {
  Result<SwingWrapperHeader> h =
      parse_swingwrapper_header(buffer.data(), buffer.size(), payload_size);
  if (!h.is_ok()) {
    if (h.status().code() == StatusCode::kTruncated && !last) return Status::ok();
    return fail(h.status());
  }
  header = *h;
  body_offset = header.header_bytes;
  traversal.emplace(header);
  // Counts are bounded by the payload, but a streamed header may promise a payload that never
  // comes: reserve only for what the bytes present can hold.
  const size_t cap = buffer.size() * 64 + 1024;
  traversal->reserve(std::min<size_t>(static_cast<size_t>(header.faces), cap),
                     std::min<size_t>(static_cast<size_t>(header.vertices), cap));
  phase = Phase::kBody;
  return Status::ok();
}

Status SwingWrapperPayloadDecoder::State::read_body() {
  if (!start_body(kMaxUnitBytes)) return Status::ok();
  DecodeIO io(&*rd);
  SwTraversal& t = *traversal;
  while (t.num_faces() < header.faces && unit_available(kMaxUnitBytes)) {
    Status status;
    if (t.needs_component()) {
      if (t.components() == header.components) {
        return fail(
            corrupt("more components than the header's " + std::to_string(header.components)));
      }
      std::array<uint32_t, 9> first{};
      uint32_t hole = 0;
      status = t.code_component_start(io, first, hole);
    } else {
      FaceValues values;
      status = t.code_face(io, values);
      if (status.is_ok() && t.positions().size() > header.vertices) {
        status = corrupt("more vertices than the header's " + std::to_string(header.vertices));
      }
    }
    if (status.is_ok() && rd->overrun() && last) status = rd->check("swingwrapper body");
    if (!status.is_ok()) {
      if (status.code() == StatusCode::kCorruptData && rd->overrun()) {
        status = rd->check("swingwrapper body");
      }
      return fail(status.with_context("face " + std::to_string(t.num_faces())));
    }
  }
  if (t.num_faces() < header.faces) return Status::ok();
  if (Status status = rd->check("swingwrapper body"); !status.is_ok()) return fail(status);
  if (!t.needs_component() || t.components() != header.components ||
      t.positions().size() != header.vertices) {
    return fail(corrupt("the body ends with " + std::to_string(t.components()) +
                        " components and " + std::to_string(t.positions().size()) +
                        " vertices, the header says " + std::to_string(header.components) +
                        " and " + std::to_string(header.vertices)));
  }
  // The range coder reads exactly the bytes its encoder wrote: anything left is not ours.
  const size_t used = header.header_bytes + rd->position();
  if (used != payload_size) {
    return fail(corrupt("the body ends after " + std::to_string(used) + " of the payload's " +
                        std::to_string(payload_size) + " bytes"));
  }
  phase = Phase::kDone;
  return Status::ok();
}

SwingWrapperPayloadDecoder::SwingWrapperPayloadDecoder(size_t payload_size)
    : state_(std::make_unique<State>()) {
  state_->payload_size = payload_size;
}
SwingWrapperPayloadDecoder::~SwingWrapperPayloadDecoder() = default;
SwingWrapperPayloadDecoder::SwingWrapperPayloadDecoder(SwingWrapperPayloadDecoder&&) noexcept =
    default;
SwingWrapperPayloadDecoder& SwingWrapperPayloadDecoder::operator=(
    SwingWrapperPayloadDecoder&&) noexcept = default;

Status SwingWrapperPayloadDecoder::feed(const uint8_t* data, size_t size) {
  return feed_payload(*state_, "swingwrapper", data, size);
}

bool SwingWrapperPayloadDecoder::done() const {
  return state_->phase == State::Phase::kDone;
}

const std::vector<glm::dvec3>& SwingWrapperPayloadDecoder::positions() const {
  return state_->traversal ? state_->traversal->positions() : kNoPositions;
}
const std::vector<Triangle>& SwingWrapperPayloadDecoder::triangles() const {
  return state_->traversal ? state_->traversal->visible_triangles() : kNoTriangles;
}
size_t SwingWrapperPayloadDecoder::expected_triangles() const {
  return state_->phase == State::Phase::kHeader ? 0 : static_cast<size_t>(state_->header.faces);
}
double SwingWrapperPayloadDecoder::edge_length() const {
  return state_->traversal ? state_->traversal->edge_length() : 0;
}

}  // namespace sww
