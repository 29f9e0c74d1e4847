// The lossless decoder: an incremental decoder of the payload (lossless_codec.h) in phases
// (header, clers symbols, dummy vertices, positions), each of which runs as far as the bytes
// fed so far allow, checks every count against the bytes that can hold it, and hands out the
// triangles whose vertices are decoded. The geometry prediction is the encoder's
// (lossless_prediction.h).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "bitstream/byte_io.h"
#include "codec/lossless_codec.h"
#include "codec/lossless_models.h"
#include "codec/lossless_prediction.h"
#include "codec/payload_feed.h"
#include "common/checks.h"
#include "edgebreaker/clers_decoder.h"
#include "edgebreaker/clers_lengths.h"
#include "entropy/range_coder.h"

namespace sww {
using lossless::ClersModels;
using lossless::decode_vertex;
using lossless::GeometryModels;
using lossless::kNoSymbol;
using lossless::PredictionMesh;
using lossless::Quantizer;

namespace {

// A unit (one symbol with its merge data, one gap, or one vertex) never needs more input bytes
// than this: at most 3 x (6 + 2 + 2) adaptive decisions and 3 x 4 bytes of direct bits.
constexpr size_t kMaxUnitBytes = 2 * 40 + 16;
// An adaptive decision costs at least -log2(max p) bits, about 0.0032 for BitModel's clamp, so
// a payload cannot hold more than about 2,500 symbols per byte; counts above that are corrupt.
constexpr uint64_t kMaxSymbolsPerPayloadByte = 2600;

}  // namespace

struct LosslessPayloadDecoder::State : PayloadFeed {
  enum class Phase { kHeader, kSymbols, kHoles, kGeometry, kDone, kFailed };

  Phase phase = Phase::kHeader;

  uint8_t version = kFormatVersion;  // the container's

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
  h.quantization_bits = *bits & 0x7F;
  h.compact_grid = (*bits & kCompactGridFlag) != 0;
  double fields[4] = {0, 0, 0, 0};
  for (double& field : fields) {
    if (h.compact_grid) {
      Result<float> value = reader.get_f32("quantizer");
      if (!value.is_ok()) return value.status();
      field = *value;
    } else {
      Result<double> value = reader.get_f64("quantizer");
      if (!value.is_ok()) return value.status();
      field = *value;
    }
  }
  h.grid_min = {fields[0], fields[1], fields[2]};
  h.quantization_step = fields[3];
  h.header_bytes = reader.position();
  return h;
}

namespace {

// The header's counts against each other and against the payload size that must hold them.
Status check_header_counts(const LosslessHeader& h, size_t payload_size) {
  const uint64_t max_faces = (payload_size + 16) * kMaxSymbolsPerPayloadByte;
  if (h.faces == 0 || h.faces > max_faces || h.faces >= kInvalidIndex / 3) {
    return Status(StatusCode::kCorruptData, std::to_string(h.faces) + " faces cannot fit in " +
                                                std::to_string(payload_size) + " payload bytes");
  }
  if (h.components == 0 || h.components * 4 > h.faces) {
    return Status(StatusCode::kCorruptData, std::to_string(h.components) + " components for " +
                                                std::to_string(h.faces) + " faces");
  }
  if (h.vertices < 4 || h.vertices > h.faces / 2 + 2 * h.components || h.holes >= h.vertices) {
    return Status(StatusCode::kCorruptData, std::to_string(h.vertices) + " vertices and " +
                                                std::to_string(h.holes) + " holes do not fit " +
                                                std::to_string(h.faces) + " faces");
  }
  return Status::ok();
}

// The quantization grid of the header in a file of format `version`; kCorruptData for a compact
// grid before kFirstCompactGridVersion, and unless every grid point dequantizes to a finite
// coordinate, the far corner of the grid too.
Result<Quantizer> header_quantizer(const LosslessHeader& h, uint8_t version) {
  if (h.compact_grid && version < kFirstCompactGridVersion) {
    return Status(
        StatusCode::kCorruptData,
        "the quantization bits byte (" + std::to_string(h.quantization_bits | kCompactGridFlag) +
            ") sets bit 7, a compact grid, which format version " + std::to_string(version) +
            " does not have (from version " + std::to_string(kFirstCompactGridVersion) + ")");
  }
  const int bits = h.quantization_bits;
  SWW_RETURN_IF_ERROR(
      check_in_range(bits, 1, kMaxQuantizationBits, "quantization bits", StatusCode::kCorruptData));
  Quantizer quantizer;
  quantizer.min = h.grid_min;
  quantizer.step = h.quantization_step;
  quantizer.max_q = static_cast<int32_t>((1u << bits) - 1);
  const double fields[4] = {h.grid_min.x, h.grid_min.y, h.grid_min.z, h.quantization_step};
  bool finite = std::isfinite(fields[3]) && fields[3] > 0;
  for (int k = 0; k < 3 && finite; ++k) {
    finite = std::isfinite(fields[k]) && std::isfinite(fields[k] + quantizer.max_q * fields[3]);
  }
  if (!finite) {
    return Status(StatusCode::kCorruptData,
                  "the quantization grid (min " + std::to_string(fields[0]) + ", " +
                      std::to_string(fields[1]) + ", " + std::to_string(fields[2]) + ", step " +
                      std::to_string(fields[3]) + ") does not map to finite coordinates");
  }
  return quantizer;
}

}  // namespace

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
  if (Status counts = check_header_counts(*h, payload_size); !counts.is_ok()) {
    return fail(counts.with_context("lossless header"));
  }
  Result<Quantizer> grid = header_quantizer(*h, version);
  if (!grid.is_ok()) return fail(grid.status().with_context("lossless header"));
  num_vertices = h->vertices;
  num_faces = h->faces;
  num_components = h->components;
  num_dummies = h->holes;
  quantizer = *grid;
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

LosslessPayloadDecoder::LosslessPayloadDecoder(size_t payload_size, uint8_t version)
    : state_(std::make_unique<State>()) {
  state_->payload_size = payload_size;
  state_->version = version;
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
