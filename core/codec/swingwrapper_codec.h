// The SwingWrapper coder: a retiled mesh M' as first vertices, clers symbols and dihedral angles.
//
// Based on M. Attene, B. Falcidieno, M. Spagnuolo and J. Rossignac, "SwingWrapper: retiling
// triangle meshes for better Edgebreaker compression" (ACM TOG 2003), section 3.4: the stream
// holds the first three vertices of each component explicitly, the clers string and one
// quantized dihedral angle per C vertex; L is the distance between the first two vertices. On
// top of the paper: every symbol goes through the adaptive range coder with contexts, and the
// angle is predicted from the decoded neighbours of the gate rather than from a constant.
//
// The decoder replays the Edgebreaker state machine (edgebreaker/active_boundary.h) and places
// each C tip with gate_frame() and AngleQuantizer::place_tip() on the decoded gate, exactly as
// the retiler did, so that it rebuilds M' bit for bit.
//
// Payload layout (container mode kSwingWrapper), all of it in traversal order so that any
// prefix decodes:
//   u8      format: clers context (low nibble, SwClersContext), angle prediction (high nibble,
//           SwAnglePrediction)
//           and bit 3: an adaptive edge length (geometry/sizing.h) whose five bytes follow
//   u8      angle bits k (kMinAngleBits..kMaxAngleBits), and bit 7: a lift strength follows,
//           bit 6: a sharpening code follows, bit 5: a denoising code follows
//   [5 x u8 with format bit 3: SizingParams strength, range, reference, grading, rule; the
//           rule's signal value 2, the retired combined field, is refused]
//   [u8 with angle-bits bit 7: the lift strength code 1..255 (geometry/lift.h), applied to
//           the decoded positions once the last face is in]
//   [u8 with angle-bits bit 6: the sharpening code (sharpen/sharpen.h): from format version 3
//           a threshold and a plan of passes (4..255), before it a face-split threshold 1..255,
//           applied to the decoded (and lifted) mesh once the last face is in]
//   [u8 with angle-bits bit 5: the denoising code (geometry/denoise.h, low nibble non-zero),
//           applied last]
//   varint  vertices, faces, components of M'
//   range-coded body, per component:
//     first vertices   9 x 32 direct bits: the float32 bit patterns of x, y, z of its three
//                      first vertices (the retiler rounded them to float)
//     per further face the clers symbol (a 3-bit tree per context), then
//       C   with a signalled sizing field (SizingSignal::kCodes), its code first
//           (0..2 for -1..1, context: the previous code), which sets L_g and the tip's height;
//           then the angle code's residual against the prediction, modulo 2^k (2^(k +- 1) at
//           gates whose bits matched_angle_bits() moves), as a signed integer (zero flag = "the
//           prediction is within tolerance", sign, magnitude), contexts by the previous
//           residual's size, by how many neighbours the prediction used and by the gate's bits;
//       S   the rank of the tip among the current loop's candidate nodes, sorted by distance to
//           the predicted C tip (ties by offset): the decoder cannot derive S offsets from a
//           string it has only partly read, but the geometry ranks the true tip near the top;
//       M   the stacked loop's depth and the tip's offset on it;
//     and, when the mesh has holes (format bit 7), after every face (the first ones too) one
//     adaptive flag: the face closes a hole of M and is not part of the delivered mesh (the
//     traversal stays closed, as with Edgebreaker's dummy vertices); its context is the flag
//     of the face behind the gate.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bitstream/container.h"
#include "codec/payload_decoder.h"
#include "common/status.h"
#include "edgebreaker/clers.h"
#include "geometry/sizing.h"
#include "mesh/indexed_mesh.h"

namespace sww {

class ByteWriter;
struct RetileResult;

// Contexts of the clers symbols.
enum class SwClersContext : uint8_t {
  kOrder2 = 0,     // the two previous symbols (as the lossless coder)
  kGeometric = 1,  // where the predicted tip falls relative to the L and R tips, and the
                   // previous symbol: a retiled mesh snaps by distance, so this nearly decides
};
constexpr uint8_t kNumSwClersContexts = 2;

// Prediction of a C vertex's angle code.
enum class SwAnglePrediction : uint8_t {
  kZero = 0,        // 180 degrees dihedral, the paper's constant
  kPrevious = 1,    // the previous C vertex's code
  kNeighbours = 2,  // the mean dihedral angle across the other two edges of the triangle
                    // behind the gate (where their neighbours are decoded), quantized
};
constexpr uint8_t kNumSwAnglePredictions = 3;

// The fewest bits per triangle a SwingWrapper file is taken to reach: a byte budget of B bytes
// holds at most max_triangles_for_bytes(B) = 8 B / kMinSwingWrapperBitsPerTriangle triangles,
// the ceiling of every retiling the size search makes for it (RetileOptions::max_triangles).
// Where it comes from: the range coder alone would allow far more, since each face's clers
// symbol is three adaptive decisions and a BitModel's probability stops at 32705 / 32768
// (1 - 63 / 2^15), so a face costs at least 3 x 0.00278 = 0.0083 bits (960 triangles per
// byte, the decoder's bound on a header's counts). No retiling comes near that: each C vertex's
// angle is quantized on the decoded gate, whose frame the previous tips' rounding tilted, so even
// on a plane the residuals scatter by about a step around the prediction (1.6 bits per C vertex,
// and half the triangles are C), and the clers string of a regular retiling costs about 0.3 bits
// per triangle. The flattest retilings measured spend 1.17 bits per triangle (a 10 x 10 square at L
// = 0.1, 43,662 triangles: 0.364 connectivity, 0.805 geometry; a unit cube at L = 0.03, 14,002
// triangles: 1.170), the bunny about 1.6. The ceiling takes a quarter of the flattest: 0.25 bits,
// 32 triangles per byte.
constexpr double kMinSwingWrapperBitsPerTriangle = 0.25;
size_t max_triangles_for_bytes(size_t bytes);

struct SwingWrapperEncodeOptions {
  // Must be the RetileOptions::angle_bits the retiling was made with (RetileResult does not
  // record it); a mismatch fails the encoder's replay check.
  int angle_bits = 8;
  SwClersContext clers_context = SwClersContext::kGeometric;
  // The constant measured best on the bunny (bench/swingwrapper_bench.cpp): the retiled
  // dihedral angles vary too much from one triangle to the next for a neighbour to predict them.
  SwAnglePrediction angle_prediction = SwAnglePrediction::kZero;
  // The lift strength code for the header (geometry/lift.h), 0: none.
  uint8_t lift = 0;
  // The sharpening code for the header (sharpen/sharpen.h: threshold and plan), 0: none.
  uint8_t sharpen = 0;
  // The denoising code for the header (geometry/denoise.h), 0: none.
  uint8_t denoise = 0;
};

struct SwingWrapperEncodeStats {
  size_t total_bytes = 0;   // the whole .swg file
  size_t header_bytes = 0;  // container and payload headers
  // The range-coded body, split by what triggered each output byte (interleaved streams have
  // no exact split; over thousands of symbols this is within a few bytes of the ideal costs).
  size_t first_vertex_bytes = 0;  // 36 per component
  size_t connectivity_bytes = 0;  // symbols, S ranks, merges
  size_t geometry_bytes = 0;      // angle residuals
  size_t sizing_bytes = 0;        // a signalled sizing field's codes
  size_t triangles = 0, vertices = 0, components = 0, handles = 0;
  std::array<size_t, kNumClersSymbols> labels{};  // C, L, E, R, S, M (first faces not counted)
  size_t zero_residuals = 0;                      // C vertices whose prediction was exact
  double edge_length = 0;
  int angle_bits = 0;
  uint8_t lift = 0;     // the lift strength code in the header
  uint8_t sharpen = 0;  // the sharpening code in the header
  uint8_t denoise = 0;  // the denoising code in the header
};

// Encodes a finished retiling into a whole .swg file. Replays the decoder while encoding and
// fails with kInvalidArgument if a decoded position differs from result.mesh in any bit (wrong
// angle bits, or a retiling that is not self-consistent), so a successful encode decodes
// exactly; kInvalidArgument also when the result's counts do not match.
Result<std::vector<uint8_t>> encode_swingwrapper(const RetileResult& result,
                                                 const SwingWrapperEncodeOptions& options,
                                                 SwingWrapperEncodeStats* stats = nullptr);

// The payload header, readable without decoding the body.
struct SwingWrapperHeader {
  SwClersContext clers_context = SwClersContext::kGeometric;
  SwAnglePrediction angle_prediction = SwAnglePrediction::kZero;
  int angle_bits = 0;
  bool has_holes = false;  // per-face hole flags follow each face (format byte bit 7)
  // Holes are fans around dummy vertices (format byte bit 6, with bit 7): each face's hole flag
  // comes before its symbol, a hole face's C creates a dummy vertex without an angle, and every
  // other C carries a tip height code (geometry/dihedral.h, tip_height()).
  bool has_dummies = false;
  // The adaptive edge length (format byte bit 3): each C tip's height is L_g·√3/2 with L_g
  // from this field; strength 0 (no bit, no bytes) keeps L uniform.
  SizingParams sizing;
  // The lift strength code (geometry/lift.h; bit 7 of the angle-bits byte, then one byte after
  // the sizing parameters): the decoder's last step; 0 (no bit, no byte) keeps M' as decoded.
  uint8_t lift = 0;
  // The sharpening code (sharpen/sharpen.h; bit 6 of the angle-bits byte, then one byte after
  // the lift's): applied after the lift; 0 (no bit, no byte) keeps M' unsharpened.
  uint8_t sharpen = 0;
  // The denoising code (geometry/denoise.h; bit 5 of the angle-bits byte, then one byte after
  // the sharpening's): the last step, on the lifted and sharpened mesh; 0 (no bit, no byte)
  // keeps M' as it is.
  uint8_t denoise = 0;
  uint64_t vertices = 0, faces = 0, components = 0;
  size_t header_bytes = 0;  // bytes of the payload header
};

// Parses and checks the payload header against the payload size (counts that cannot fit are
// kCorruptData; a short buffer is kTruncated).
Result<SwingWrapperHeader> parse_swingwrapper_header(const uint8_t* payload, size_t size,
                                                     size_t payload_size);

// Appends the payload header to w (the encoder's side of parse_swingwrapper_header()); h's
// fields must be in range, header_bytes is not read.
void write_swingwrapper_header(ByteWriter& w, const SwingWrapperHeader& h);

// Decodes a SwingWrapper payload (without the container header) fed in chunks of any size.
// After each feed(), triangles() holds every face decoded so far (all three of its vertices are
// known as soon as it is decoded), in traversal order; their number never decreases. Errors
// are sticky. Once the last face is in, the lift, the sharpener (as `options` and the header
// say) and the denoiser (as the header says) run on the visible faces: positions() gains the
// new vertices and triangles() becomes the sharpened list, whose first faces may differ from
// the partial ones.
class SwingWrapperPayloadDecoder final : public PayloadDecoder {
 public:
  // `version`: the container's format version, which says how the sharpening byte reads
  // (sharpen/sharpen.h: a plan from version 3, face splits before).
  explicit SwingWrapperPayloadDecoder(size_t payload_size, const DecodeOptions& options = {},
                                      uint8_t version = kFormatVersion);
  ~SwingWrapperPayloadDecoder() override;
  SwingWrapperPayloadDecoder(SwingWrapperPayloadDecoder&&) noexcept;
  SwingWrapperPayloadDecoder& operator=(SwingWrapperPayloadDecoder&&) noexcept;

  Status feed(const uint8_t* data, size_t size) override;

  bool done() const override;
  const std::vector<glm::dvec3>& positions() const override;
  const std::vector<Triangle>& triangles() const override;
  // The number of triangles of the finished mesh, triangles().size() once done; 0 until it is
  // known. Without holes and without sharpening (as the header and the options say) it is the
  // header's face count, known once the payload header is in; with holes (whose faces are
  // flagged one by one and not delivered) or sharpening (which appends faces at the end) it is
  // known once the last face is in, that is once done.
  size_t expected_triangles() const override;
  size_t announced_triangles() const override;
  const std::vector<uint8_t>& labels() const override;
  // L as derived from the first component (0 before it is decoded).
  double edge_length() const;
  // The code the sharpener ran with once done (0: it did not run).
  uint8_t sharpened_with() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sww
