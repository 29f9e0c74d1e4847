// The incremental SwingWrapper decoder (SwingWrapperPayloadDecoder): it parses the payload
// header, then decodes faces with the shared traversal (swingwrapper_traversal.h) while a whole
// unit of input is at hand, and checks the body's counts and length at its end; with a lift in
// the header, positions() are the lifted ones once the last face is in, and with sharpening
// (header or override) positions() and triangles() are the sharpened mesh.
#include <algorithm>
#include <optional>
#include <string>
#include <utility>

#include "codec/payload_feed.h"
#include "codec/swingwrapper_codec.h"
#include "codec/swingwrapper_traversal.h"
#include "geometry/denoise.h"
#include "geometry/lift.h"
#include "sharpen/sharpen.h"

namespace sww {
namespace {

// One face with its data, or one component start, never needs more input bytes than this:
// a symbol (3 decisions) plus an M (two integers of 8 decisions and 4 direct bytes each), or
// 36 bytes of first vertices (see kMaxBytesPerDecision).
constexpr size_t kMaxUnitBytes = 128;

}  // namespace

using namespace swingwrapper_internal;

struct SwingWrapperPayloadDecoder::State : PayloadFeed {
  enum class Phase { kHeader, kBody, kDone, kFailed };

  Phase phase = Phase::kHeader;
  SwingWrapperHeader header;
  std::optional<SwTraversal> traversal;
  DecodeOptions options;
  uint8_t version = kFormatVersion;
  bool face_splits() const { return version < kFirstSharpenPlanVersion; }
  // Once done with a lift or sharpening: the positions after them, and with sharpening
  // (sharpen_code != 0) its faces.
  uint8_t sharpen_code = 0;
  std::vector<glm::dvec3> final_positions;
  std::vector<Triangle> sharp_triangles;
  std::vector<uint8_t> sharp_labels;

  bool has_last_steps() const {
    return header.lift != 0 || sharpen_code != 0 || header.denoise != 0;
  }
  // The sharpening code the decoder runs with at its end: the header's, or the options'
  // override (known once the header is in).
  uint8_t planned_sharpen_code() const {
    if (options.sharpen == SharpenMode::kOff) return 0;
    if (options.sharpen == SharpenMode::kOn && header.sharpen == 0) {
      return face_splits() ? kDefaultFaceSplitCode : kDefaultSharpenCode;
    }
    return header.sharpen;
  }

  Status fail(Status status) {
    phase = Phase::kFailed;
    error = std::move(status);
    return error;
  }
  Status decode_available();
  Status read_header();
  Status read_body();
  void finish();
};

// The decoder's last steps, once every face is in: the lift, the sharpener, the denoiser.
void SwingWrapperPayloadDecoder::State::finish() {
  const SwTraversal& t = *traversal;
  sharpen_code = planned_sharpen_code();
  if (has_last_steps()) {
    final_positions = t.positions();
    apply_lift(final_positions, t.visible_triangles(), header.lift);
    if (sharpen_code != 0) {
      sharp_triangles = t.visible_triangles();
      if (face_splits()) {
        sharpen_face_splits(final_positions, sharp_triangles, sharpen_code);
      } else {
        sharpen_mesh(final_positions, sharp_triangles, sharpen_code);
      }
      sharp_labels = t.visible_labels();
      sharp_labels.resize(sharp_triangles.size(), kSplitFaceLabel);
    }
    denoise_mesh(final_positions, sharpen_code != 0 ? sharp_triangles : t.visible_triangles(),
                 header.denoise);
  }
  phase = Phase::kDone;
}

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
  if (!face_splits() && header.sharpen != 0 && !valid_sharpen_code(header.sharpen)) {
    return fail(corrupt("header: sharpening code " + std::to_string(header.sharpen) +
                        " has no threshold or no plan"));
  }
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
  finish();
  return Status::ok();
}

SwingWrapperPayloadDecoder::SwingWrapperPayloadDecoder(size_t payload_size,
                                                       const DecodeOptions& options,
                                                       uint8_t version)
    : state_(std::make_unique<State>()) {
  state_->payload_size = payload_size;
  state_->options = options;
  state_->version = version;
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
  if (state_->phase == State::Phase::kDone && state_->has_last_steps()) {
    return state_->final_positions;
  }
  return state_->traversal ? state_->traversal->positions() : kNoPositions;
}
const std::vector<Triangle>& SwingWrapperPayloadDecoder::triangles() const {
  if (state_->phase == State::Phase::kDone && state_->sharpen_code != 0) {
    return state_->sharp_triangles;
  }
  return state_->traversal ? state_->traversal->visible_triangles() : kNoTriangles;
}
const std::vector<uint8_t>& SwingWrapperPayloadDecoder::labels() const {
  if (state_->phase == State::Phase::kDone && state_->sharpen_code != 0) {
    return state_->sharp_labels;
  }
  return state_->traversal ? state_->traversal->visible_labels() : kNoLabels;
}
// The header's face count is the finished mesh's only when no face closes a hole (those are
// not delivered, and are only flagged face by face) and the decoder does not sharpen (which
// appends the parts of the faces it splits); otherwise the count is known once done.
size_t SwingWrapperPayloadDecoder::announced_triangles() const {
  const size_t exact = expected_triangles();
  if (exact != 0 || state_->phase == State::Phase::kHeader) return exact;
  return static_cast<size_t>(state_->header.faces);
}

size_t SwingWrapperPayloadDecoder::expected_triangles() const {
  const State& s = *state_;
  if (s.phase == State::Phase::kDone) return triangles().size();
  if (!s.traversal || s.header.has_holes || s.planned_sharpen_code() != 0) return 0;
  return static_cast<size_t>(s.header.faces);
}
uint8_t SwingWrapperPayloadDecoder::sharpened_with() const {
  return state_->phase == State::Phase::kDone ? state_->sharpen_code : 0;
}
double SwingWrapperPayloadDecoder::edge_length() const {
  return state_->traversal ? state_->traversal->edge_length() : 0;
}

}  // namespace sww
