// The lossless-connectivity coder: Edgebreaker connectivity plus quantized, predicted positions.
//
// Based on J. Rossignac, "Edgebreaker" (1999) with its hole and handle extensions, and on the
// parallelogram rule of C. Touma and C. Gotsman, "Triangle mesh compression" (1998), averaged
// over the parallelograms available at a vertex that the encoder chooses to use (constrained
// multi-parallelogram prediction, as Draco's high compression levels do: on CAD parts the
// parallelograms across creases, slivers and fans predict poorly). This is the baseline the
// SwingWrapper paper compares itself with (its Table 3).
//
// Holes are closed with one dummy vertex per boundary loop (a fan), so that the traversal sees
// closed components; the dummies have no position and their faces are dropped on decoding.
//
// Payload layout (container mode kLossless), all of it in stream order so that a prefix decodes:
//   varint  vertices (with dummies), faces (with dummy faces), components, dummies
//   u8      quantization bits q in bits 0-6; bit 7 (kCompactGridFlag) set for a compact grid
//   f64 x4  bounding-box minimum (x, y, z) and quantization step, or with bit 7 set
//   f32 x4  the same rounded to floats (the minimum towards -infinity, the step towards
//           +infinity; fit_lossless_grid() in lossless_grid.h), 16 bytes fewer, from format
//           version 4 (a version 3 file with bit 7 set is corrupt)
//   range-coded body:
//     connectivity  one clers symbol per face after each component's first, each coded with the
//                   two previous symbols as context; an M is followed by its stacked loop's
//                   depth, the tip's offset on it and the loop's length
//     holes         the dummy vertices' decode indices, as increasing gaps
//     geometry      per vertex in prediction-degree order, except dummies: when it has two or
//                   more parallelograms available (at most four, in fan order), a use flag per
//                   parallelogram (constrained multi-parallelogram prediction; the last flag is
//                   implied when no earlier one is set), then the residual of each coordinate
//                   against the mean of the parallelograms used, with the number available
//                   and the neighbours' residual sizes as context
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "bitstream/container.h"
#include "codec/lossless_grid.h"
#include "codec/payload_decoder.h"
#include "common/status.h"
#include "edgebreaker/clers.h"
#include "mesh/indexed_mesh.h"

namespace sww {

constexpr int kDefaultQuantizationBits = 12;

// Bit 7 of the payload header's quantization bits byte: the grid is stored as floats.
constexpr uint8_t kCompactGridFlag = 0x80;

struct LosslessEncodeOptions {
  int quantization_bits = kDefaultQuantizationBits;
  // Store the grid in floats (16 bytes fewer) where the float grid holds every position within
  // half a step (fit_lossless_grid() with compact; otherwise the double grid, as without): the
  // file is then format version 4. Worth it for files of a few hundred bytes (the
  // simplification's); off, files stay as version 3 wrote them, byte for byte.
  bool compact_grid = false;
};

struct LosslessEncodeStats {
  size_t total_bytes = 0;         // the whole .swg file
  size_t header_bytes = 0;        // container and payload headers
  size_t connectivity_bytes = 0;  // clers string, merges and holes
  size_t geometry_bytes = 0;      // positions
  size_t triangles = 0, vertices = 0;
  size_t components = 0, holes = 0, handles = 0;
  std::array<size_t, kNumClersSymbols> labels{};  // C, L, E, R, S, M counts (dummy faces too)
  double quantization_step = 0;  // the grid spacing; each coordinate is within step / 2
  bool compact_grid = false;     // the grid went into the header as floats (version 4 file)
};

// Encodes a manifold, consistently oriented mesh (see load_mesh). `vertex_order`, when given,
// receives for each decoded vertex the index of the input vertex it comes from.
Result<std::vector<uint8_t>> encode_lossless(const IndexedMesh& mesh,
                                             const LosslessEncodeOptions& options,
                                             LosslessEncodeStats* stats = nullptr,
                                             std::vector<uint32_t>* vertex_order = nullptr);

// The payload header, readable without decoding the body: the fields as stored.
struct LosslessHeader {
  uint64_t vertices = 0;  // with one dummy vertex per hole
  uint64_t faces = 0;     // with the faces of the hole fans
  uint64_t components = 0;
  uint64_t holes = 0;            // dummy vertices
  int quantization_bits = 0;     // bits 0-6 of the byte
  bool compact_grid = false;     // bit 7: the grid stored as floats
  glm::dvec3 grid_min{0.0};      // the quantization grid's origin (bounding-box minimum)
  double quantization_step = 0;  // its spacing
  size_t header_bytes = 0;       // bytes of the payload header
};

// Reads the payload header from the first `size` bytes of a lossless payload (without the
// container header), its grid as doubles or floats as bit 7 of the bits byte says. kTruncated
// when they end inside it, kCorruptData for an overlong varint; the values are not checked
// against each other, the payload size or the format version (the decoder does that).
Result<LosslessHeader> read_lossless_header(const uint8_t* payload, size_t size);

// Decodes a lossless payload (without the container header) fed in chunks of any size.
// After each feed(), triangles() holds the faces whose three vertices are decoded, in traversal
// order, indexing positions(); their number never decreases. Errors are sticky.
class LosslessPayloadDecoder final : public PayloadDecoder {
 public:
  // `payload_size` is the payload's declared size (from the container header): it bounds the
  // counts the header may claim, and the payload is complete once that many bytes are fed.
  // `version`: the container's format version; a compact grid is kCorruptData before
  // kFirstCompactGridVersion.
  explicit LosslessPayloadDecoder(size_t payload_size, uint8_t version = kFormatVersion);
  ~LosslessPayloadDecoder() override;
  LosslessPayloadDecoder(LosslessPayloadDecoder&&) noexcept;
  LosslessPayloadDecoder& operator=(LosslessPayloadDecoder&&) noexcept;

  // Appends bytes and decodes as far as they allow.
  Status feed(const uint8_t* data, size_t size) override;

  bool done() const override;
  const std::vector<glm::dvec3>& positions() const override;
  const std::vector<Triangle>& triangles() const override;
  // The number of triangles of the finished mesh, once the holes are decoded (0 before).
  size_t expected_triangles() const override;
  size_t bytes_consumed() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sww
