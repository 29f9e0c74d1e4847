// .swg container framing: writing the 16-byte header and validating it field by field, most
// telling check first (magic, version, mode, flags, size, CRC).
#include "bitstream/container.h"

#include <array>
#include <cstdio>
#include <limits>
#include <string>

#include "bitstream/byte_io.h"
#include "bitstream/crc32.h"
#include "common/assert.h"
#include "common/checks.h"

namespace sww {
namespace {

// "0x0000ABCD" for digits == 8.
std::string hex(uint32_t value, int digits) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%0*X", digits, static_cast<unsigned>(value));
  return text;
}

// The first bytes as hex, e.g. "7f 45 4c 46".
std::string hex_bytes(const uint8_t* data, size_t size) {
  std::string out;
  for (size_t i = 0; i < size; ++i) {
    char text[4];
    std::snprintf(text, sizeof text, "%02x", static_cast<unsigned>(data[i]));
    if (i > 0) out += ' ';
    out += text;
  }
  return out;
}

// The message names the bytes up to the first that differs, so that it is the same however
// many bytes have arrived (a stream may hold one).
Status check_magic(const uint8_t* data, size_t size) {
  const size_t n = size < sizeof kContainerMagic ? size : sizeof kContainerMagic;
  for (size_t i = 0; i < n; ++i) {
    if (data[i] != kContainerMagic[i]) {
      return Status(StatusCode::kUnsupported,
                    "not a .swg file (magic " + hex_bytes(data, i + 1) + ", expected 53 57 47 1a)");
    }
  }
  return Status::ok();
}

// Carry-less multiplication modulo the CRC-32 polynomial, in CRC-32's reflected bit order (bit
// 31 is the coefficient of x^0, bit 0 that of x^31; 0xEDB88320 is x^32 mod P).
uint32_t multiply_mod_p(uint32_t a, uint32_t b) {
  constexpr uint32_t kReflectedPoly = 0xEDB88320u;
  uint32_t product = 0;
  uint32_t b_times_xi = b;  // b * x^i mod P
  for (int i = 0; i < 32; ++i) {
    if ((a >> (31 - i)) & 1u) product ^= b_times_xi;
    const bool overflow = (b_times_xi & 1u) != 0;
    b_times_xi = (b_times_xi >> 1) ^ (overflow ? kReflectedPoly : 0u);
  }
  return product;
}

// x^(8 n) mod P: what appending n zero bytes does to a CRC, by square and multiply.
uint32_t zero_bytes_operator(uint64_t n) {
  uint32_t result = 0x80000000u;  // x^0
  uint32_t power = 0x00800000u;   // x^8
  for (; n != 0; n >>= 1) {
    if (n & 1u) result = multiply_mod_p(result, power);
    power = multiply_mod_p(power, power);
  }
  return result;
}

// The bytes 4..11 of a header (version, mode, flags, payload size) as written.
std::array<uint8_t, 8> covered_header_bytes(uint8_t version, uint8_t mode, uint16_t flags,
                                            uint32_t payload_size) {
  return {version,
          mode,
          static_cast<uint8_t>(flags & 0xFFu),
          static_cast<uint8_t>(flags >> 8),
          static_cast<uint8_t>(payload_size & 0xFFu),
          static_cast<uint8_t>((payload_size >> 8) & 0xFFu),
          static_cast<uint8_t>((payload_size >> 16) & 0xFFu),
          static_cast<uint8_t>(payload_size >> 24)};
}

bool is_known_mode(uint8_t mode) {
  return mode == static_cast<uint8_t>(ContainerMode::kLossless) ||
         mode == static_cast<uint8_t>(ContainerMode::kSwingWrapper) ||
         mode == static_cast<uint8_t>(ContainerMode::kParts);
}

}  // namespace

const char* container_mode_name(ContainerMode mode) {
  switch (mode) {
    case ContainerMode::kLossless:
      return "lossless";
    case ContainerMode::kSwingWrapper:
      return "swingwrapper";
    case ContainerMode::kParts:
      return "parts";
  }
  return "unknown";
}

uint8_t container_version(ContainerMode mode, bool compact_grid) {
  if (mode == ContainerMode::kParts) return kFirstPartsVersion;
  if (mode == ContainerMode::kLossless && compact_grid) return kFirstCompactGridVersion;
  return kFirstSharpenPlanVersion;
}

namespace {

std::vector<uint8_t> wrap_payload(ContainerMode mode, const std::vector<uint8_t>& payload,
                                  uint8_t version) {
  SWW_ASSERT(payload.size() <= std::numeric_limits<uint32_t>::max());
  SWW_ASSERT(version >= container_version(mode) && version <= kFormatVersion);
  ByteWriter writer;
  writer.reserve(kContainerHeaderSize + payload.size());
  writer.put_bytes(kContainerMagic, sizeof kContainerMagic);
  writer.put_u8(version);
  writer.put_u8(static_cast<uint8_t>(mode));
  writer.put_u16(0);
  writer.put_u32(static_cast<uint32_t>(payload.size()));
  const std::array<uint8_t, 8> covered = covered_header_bytes(
      version, static_cast<uint8_t>(mode), 0, static_cast<uint32_t>(payload.size()));
  writer.put_u32(
      crc32_update(crc32(covered.data(), covered.size()), payload.data(), payload.size()));
  writer.put_bytes(payload);
  return writer.take();
}

}  // namespace

std::vector<uint8_t> wrap_container(ContainerMode mode, const std::vector<uint8_t>& payload) {
  return wrap_payload(mode, payload, container_version(mode));
}

std::vector<uint8_t> wrap_container(ContainerMode mode, const std::vector<uint8_t>& payload_header,
                                    const std::vector<uint8_t>& body, uint8_t version) {
  std::vector<uint8_t> payload;
  payload.reserve(payload_header.size() + body.size());
  payload.insert(payload.end(), payload_header.begin(), payload_header.end());
  payload.insert(payload.end(), body.begin(), body.end());
  return wrap_payload(mode, payload, version);
}

std::vector<uint8_t> wrap_container(ContainerMode mode, const std::vector<uint8_t>& payload_header,
                                    const std::vector<uint8_t>& body) {
  return wrap_container(mode, payload_header, body, container_version(mode));
}

Result<ContainerHeader> parse_container_header(const uint8_t* data, size_t size) {
  if (data == nullptr) size = 0;
  SWW_RETURN_IF_ERROR(check_magic(data, size));
  SWW_RETURN_IF_ERROR(check_bytes_left(kContainerHeaderSize, size, "container header"));
  ByteReader reader(data + sizeof kContainerMagic, kContainerHeaderSize - sizeof kContainerMagic);
  // The reads cannot fail: the 12 bytes are there.
  ContainerHeader header;
  header.version = *reader.get_u8("format version");
  const uint8_t mode = *reader.get_u8("mode");
  header.flags = *reader.get_u16("flags");
  header.payload_size = *reader.get_u32("payload size");
  header.stored_crc = *reader.get_u32("CRC");
  // crc(h || p) = crc(h) * x^(8 |p|) + crc(p): the payload's own CRC follows.
  const std::array<uint8_t, 8> covered =
      covered_header_bytes(header.version, mode, header.flags, header.payload_size);
  header.payload_crc = header.stored_crc ^ multiply_mod_p(crc32(covered.data(), covered.size()),
                                                          zero_bytes_operator(header.payload_size));

  if (header.version > kFormatVersion) {
    return Status(StatusCode::kUnsupported, "format version " + std::to_string(header.version) +
                                                " is newer than this decoder (" +
                                                std::to_string(kFormatVersion) + ")");
  }
  if (header.version == 0) {
    return Status(StatusCode::kUnsupported, "format version 0 is not a valid version");
  }
  if (!is_known_mode(mode)) {
    return Status(StatusCode::kUnsupported, "unknown mode " + std::to_string(mode) +
                                                " (0 lossless, 1 swingwrapper, 2 parts)");
  }
  header.mode = static_cast<ContainerMode>(mode);
  if (header.mode == ContainerMode::kParts && header.version < kFirstPartsVersion) {
    return Status(StatusCode::kUnsupported, "mode parts in a format version " +
                                                std::to_string(header.version) +
                                                " file (parts exist from version " +
                                                std::to_string(kFirstPartsVersion) + ")");
  }
  if (header.flags != 0) {
    return Status(StatusCode::kUnsupported, "flags " + hex(header.flags, 4) +
                                                " are not defined in format version " +
                                                std::to_string(header.version));
  }
  return header;
}

Status check_container_payload(const ContainerHeader& header, const uint8_t* payload, size_t size) {
  SWW_RETURN_IF_ERROR(check_bytes_left(header.payload_size, size, "payload"));
  if (size > header.payload_size) {
    return Status(StatusCode::kCorruptData, std::to_string(size - header.payload_size) +
                                                " trailing bytes after the payload of " +
                                                std::to_string(header.payload_size) + " bytes");
  }
  const uint32_t computed = crc32(payload, size);
  if (computed != header.payload_crc) {
    // Report the stored field and what it should have been for these header bytes.
    const uint32_t expected_stored = header.stored_crc ^ header.payload_crc ^ computed;
    return Status(StatusCode::kCorruptData, "CRC mismatch in the header or the payload (stored " +
                                                hex(header.stored_crc, 8) + ", computed " +
                                                hex(expected_stored, 8) + ")");
  }
  return Status::ok();
}

Result<ContainerView> parse_container(const uint8_t* data, size_t size) {
  Result<ContainerHeader> header = parse_container_header(data, size);
  if (!header) return header.status();
  const uint8_t* payload = data + kContainerHeaderSize;
  const size_t payload_size = size - kContainerHeaderSize;
  SWW_RETURN_IF_ERROR(check_container_payload(*header, payload, payload_size));
  ContainerView view;
  view.header = *header;
  view.payload = payload;
  view.payload_size = payload_size;
  return view;
}

}  // namespace sww
