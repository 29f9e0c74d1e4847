// Files of several parts (container mode kParts, format version 4): each part a payload of its
// own mode, lossless or SwingWrapper, so that the encoder can code each component of a mesh the
// way that suits it (a smooth scan retiled beside a CAD part simplified and coded losslessly).
//
// Payload layout (all of it in stream order, so that a prefix decodes part after part):
//   varint  parts, 1 to kMaxParts
//   per part, the table:
//     u8      kind: bits 0-3 the payload's ContainerMode (lossless or SwingWrapper); bit 4 set
//             when the encoder simplified the component before coding it losslessly (for
//             reports only: the decoder reads the payload as its mode says); bits 5-7 zero
//     varint  payload size in bytes, at least 1
//     varint  triangles of the decoded part, as decoded by default (checked when the part ends,
//             unless the sharpening is forced on or off, which changes a retiled part's count)
//   the parts' payloads, in table order, each exactly as a file of its mode carries it (a
//             lossless part's grid may be compact, as in a version 4 lossless file)
// The table's sizes add up to the payload size exactly. The decoded mesh is the union of the
// parts: each part's vertices follow the previous parts', its triangles likewise.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "bitstream/container.h"
#include "codec/payload_decoder.h"
#include "common/status.h"

namespace sww {

constexpr size_t kMaxParts = 64;
// The kind byte's flag for a component simplified before lossless coding.
constexpr uint8_t kPartSimplified = 0x10;
// Face label (PayloadDecoder::labels()) of the triangles of a lossless part.
constexpr uint8_t kLosslessFaceLabel = 8;

struct PartPayload {
  ContainerMode mode = ContainerMode::kLossless;
  bool simplified = false;
  size_t triangles = 0;          // of the decoded part
  std::vector<uint8_t> payload;  // without the container header
};

// A part from a complete single-mode .swg file (its payload, mode and decoded triangle count).
// kInvalidArgument for a file of several parts; the container's own errors otherwise.
Result<PartPayload> part_from_file(const std::vector<uint8_t>& file, size_t triangles,
                                   bool simplified);

// The whole .swg file of `parts` (1 to kMaxParts, each with a payload).
std::vector<uint8_t> wrap_parts(const std::vector<PartPayload>& parts);

// One entry of the table, as stored.
struct PartEntry {
  ContainerMode mode = ContainerMode::kLossless;
  bool simplified = false;
  size_t payload_size = 0;
  size_t triangles = 0;
  size_t payload_offset = 0;  // from the start of the parts payload
};

// Reads the table from the first `size` bytes of a parts payload of `payload_size` bytes.
// kTruncated while the bytes end inside it; kCorruptData for a count of 0 or over kMaxParts,
// an unknown kind, a part of 0 bytes, or sizes that do not add up to the payload size.
Result<std::vector<PartEntry>> read_parts_table(const uint8_t* payload, size_t size,
                                                size_t payload_size);

// Decodes a parts payload fed in chunks of any size: each part's bytes go to the decoder of
// its mode as they arrive, and positions(), triangles() and labels() hold the parts decoded so
// far followed by the one under way. Errors name the part ("part 2 of 3 (swingwrapper): ...")
// and are sticky.
class PartsPayloadDecoder final : public PayloadDecoder {
 public:
  PartsPayloadDecoder(size_t payload_size, const DecodeOptions& options, uint8_t version);
  ~PartsPayloadDecoder() override;
  PartsPayloadDecoder(PartsPayloadDecoder&&) noexcept;
  PartsPayloadDecoder& operator=(PartsPayloadDecoder&&) noexcept;

  Status feed(const uint8_t* data, size_t size) override;
  bool done() const override;
  const std::vector<glm::dvec3>& positions() const override;
  const std::vector<Triangle>& triangles() const override;
  // The table's sum once the table is in (0 before); with the sharpening forced on or off and a
  // retiled part, 0 until done (the table counts the default decode's triangles).
  size_t expected_triangles() const override;
  // The table's sum once the table is in, whatever the sharpening.
  size_t announced_triangles() const override;
  // Clers labels for SwingWrapper parts, kLosslessFaceLabel for lossless ones.
  const std::vector<uint8_t>& labels() const override;
  // The table, once it is in (empty before).
  const std::vector<PartEntry>& parts() const;
  // For each part decoded so far or under way, its first triangle in triangles().
  const std::vector<size_t>& part_first_triangles() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sww
