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
//   u8      quantization bits q
//   f64 x4  bounding-box minimum (x, y, z) and quantization step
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

#include "codec/lossless_grid.h"
#include "codec/payload_decoder.h"
#include "common/status.h"
#include "edgebreaker/clers.h"
#include "mesh/indexed_mesh.h"

namespace sww {

constexpr int kDefaultQuantizationBits = 12;

struct LosslessEncodeOptions {
  int quantization_bits = kDefaultQuantizationBits;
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
  uint64_t holes = 0;  // dummy vertices
  int quantization_bits = 0;
  glm::dvec3 grid_min{0.0};      // the quantization grid's origin (bounding-box minimum)
  double quantization_step = 0;  // its spacing
  size_t header_bytes = 0;       // bytes of the payload header
};

// Reads the payload header from the first `size` bytes of a lossless payload (without the
// container header). kTruncated when they end inside it, kCorruptData for an overlong varint;
// the values are not checked against each other or the payload size (the decoder does that).
Result<LosslessHeader> read_lossless_header(const uint8_t* payload, size_t size);

// Decodes a lossless payload (without the container header) fed in chunks of any size.
// After each feed(), triangles() holds the faces whose three vertices are decoded, in traversal
// order, indexing positions(); their number never decreases. Errors are sticky.
class LosslessPayloadDecoder final : public PayloadDecoder {
 public:
  // `payload_size` is the payload's declared size (from the container header): it bounds the
  // counts the header may claim, and the payload is complete once that many bytes are fed.
  explicit LosslessPayloadDecoder(size_t payload_size);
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
