// The .swg container: a 16-byte header that identifies the file and guards the payload.
//
//   offset  size  field
//   0       4     magic "SWG\x1a" (0x53 0x57 0x47 0x1A; the ^Z stops `type` on DOS consoles and
//                 catches text-mode transfers that mangle bytes, as in PNG)
//   4       1     format version, at most kFormatVersion (container_version() of the mode)
//   5       1     mode, ContainerMode
//   6       2     flags, u16 little-endian, must be 0 in version 1
//   8       4     payload size in bytes, u32 little-endian
//   12      4     CRC-32 (IEEE, as zlib) of bytes 4..11 followed by the payload, u32
//                 little-endian: a damaged version, mode, flags or size field fails the check
//                 like a damaged payload byte
//   16      ...   payload
//
// The payload's own layout belongs to the mode (see codec/); the container only frames it.
//
// Streaming decoders CRC the payload as it arrives. So that they need not know about the
// header bytes, parse_container_header() folds those out of the stored value: CRC-32 is linear,
// crc(h || p) = crc(h) * x^(8 |p|) mod P + crc(p), so the CRC the payload alone must have follows
// from the stored CRC, the header bytes and the payload size. A changed header byte changes
// that expected value, and the payload check fails.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/status.h"

namespace sww {

constexpr uint8_t kContainerMagic[4] = {'S', 'W', 'G', 0x1A};
// Version 2: lossless payloads choose their parallelograms per vertex (codec/lossless_codec.h);
// SwingWrapper payloads are the same in versions 1 and 2 (their new fields are flagged).
// Version 3: a SwingWrapper payload's sharpening byte is a plan of crease and face-split passes
// (sharpen/sharpen.h); version 2 payloads keep their two face-split passes. Lossless payloads
// are the same in versions 2 and 3.
// Version 4: files of several parts (ContainerMode::kParts, codec/parts_codec.h), each a
// lossless or SwingWrapper payload read as in version 3; and lossless payloads whose grid is
// stored as floats (the compact grid, bit 7 of the quantization bits byte: codec/
// lossless_codec.h), in lossless files and parts alike. Lossless files without a compact grid
// and SwingWrapper files are still written as version 3 (container_version()), so that they
// stay what they were.
constexpr uint8_t kFormatVersion = 4;
// The first version whose SwingWrapper sharpening byte is a plan (SharpenPlan).
constexpr uint8_t kFirstSharpenPlanVersion = 3;
// The first version with files of several parts.
constexpr uint8_t kFirstPartsVersion = 4;
// The first version whose lossless payloads may store their grid as floats.
constexpr uint8_t kFirstCompactGridVersion = 4;
// The first version whose lossless payloads this decoder reads: version 1's averaged every
// parallelogram, and its files are refused with kUnsupported rather than misread.
constexpr uint8_t kFirstLosslessVersion = 2;
constexpr size_t kContainerHeaderSize = 16;

enum class ContainerMode : uint8_t {
  kLossless = 0,      // the input mesh's connectivity, geometry quantized
  kSwingWrapper = 1,  // the retiled mesh
  kParts = 2,         // parts of either mode, one after the other (from version 4)
};

// The version a file of `mode` is written with: the oldest that reads it (3 for lossless and
// SwingWrapper files, 4 for parts and for lossless files whose payload has a compact grid).
uint8_t container_version(ContainerMode mode, bool compact_grid = false);

// "lossless", "swingwrapper", "parts" or "unknown".
const char* container_mode_name(ContainerMode mode);

struct ContainerHeader {
  uint8_t version = kFormatVersion;
  ContainerMode mode = ContainerMode::kLossless;
  uint16_t flags = 0;
  uint32_t payload_size = 0;  // bytes following the header
  uint32_t stored_crc = 0;    // the CRC field as stored (header bytes 4..11 and the payload)
  // The crc32() the payload bytes alone must have, derived from stored_crc and the header
  // fields by parse_container_header(); compare it with crc32(payload).
  uint32_t payload_crc = 0;
};

// A parsed, verified container. `payload` points into the caller's buffer (no copy) and lives
// as long as that buffer.
struct ContainerView {
  ContainerHeader header;
  const uint8_t* payload = nullptr;
  size_t payload_size = 0;

  ContainerMode mode() const { return header.mode; }
  uint8_t version() const { return header.version; }
};

// Header plus payload. The payload must be smaller than 4 GiB (a u32 size field); that is the
// caller's invariant (SWW_ASSERT), not a runtime error.
std::vector<uint8_t> wrap_container(ContainerMode mode, const std::vector<uint8_t>& payload);
// The same for a payload written as its own header followed by its body, as the coders do.
std::vector<uint8_t> wrap_container(ContainerMode mode, const std::vector<uint8_t>& payload_header,
                                    const std::vector<uint8_t>& body);
// The same in a container of format `version`, from container_version(mode) to kFormatVersion
// (the caller's invariant, SWW_ASSERT).
std::vector<uint8_t> wrap_container(ContainerMode mode, const std::vector<uint8_t>& payload_header,
                                    const std::vector<uint8_t>& body, uint8_t version);

// Checks the first kContainerHeaderSize bytes only, so that a streaming decoder can learn the
// mode and payload size before the payload arrives. Fails with:
//   kUnsupported  "not a .swg file (magic ...)" (the bytes up to the first that differs),
//                 "format version 7 is newer than this decoder (1)", an unknown mode,
//                 or nonzero flags;
//   kTruncated    fewer than 16 bytes (unless the bytes present already contradict the magic).
// Does not check the payload size against anything: do not allocate payload_size bytes before
// that many have arrived.
Result<ContainerHeader> parse_container_header(const uint8_t* data, size_t size);

// Checks that `payload` (size bytes) matches header.payload_size and header.payload_crc, for
// streaming decoders once the last byte has arrived. kTruncated / kCorruptData as below.
// (A streaming decoder may instead compare crc32_update() over the payload with payload_crc.)
Status check_container_payload(const ContainerHeader& header, const uint8_t* payload, size_t size);

// Parses a complete file: the header as parse_container_header(), then
//   kTruncated    "payload is 1200 bytes, 800 present";
//   kCorruptData  bytes after the payload ("... trailing bytes after the payload"), or
//                 "CRC mismatch in the header or the payload (stored 0x..., computed 0x...)".
Result<ContainerView> parse_container(const uint8_t* data, size_t size);

}  // namespace sww
