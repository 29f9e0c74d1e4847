// Little-endian integers, IEEE-754 floats and doubles and LEB128 varints over byte buffers, with
// bounds checks that name the field, offset and bytes left on failure.
#include "bitstream/byte_io.h"

#include <cstring>
#include <string>

#include "common/checks.h"

namespace sww {
namespace {

void put_le(std::vector<uint8_t>& bytes, uint64_t value, size_t num_bytes) {
  for (size_t i = 0; i < num_bytes; ++i) {
    bytes.push_back(static_cast<uint8_t>(value >> (8 * i)));
  }
}

// "payload size (u32)" or "u32".
std::string field_name(const char* type, const char* what) {
  if (what == nullptr) return type;
  return std::string(what) + " (" + type + ")";
}

}  // namespace

void ByteWriter::put_u16(uint16_t value) {
  put_le(bytes_, value, 2);
}
void ByteWriter::put_u32(uint32_t value) {
  put_le(bytes_, value, 4);
}
void ByteWriter::put_u64(uint64_t value) {
  put_le(bytes_, value, 8);
}

void ByteWriter::put_f32(float value) {
  static_assert(sizeof(float) == sizeof(uint32_t), "binary32 floats expected");
  uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  put_u32(bits);
}

void ByteWriter::put_f64(double value) {
  static_assert(sizeof(double) == sizeof(uint64_t), "binary64 doubles expected");
  uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  put_u64(bits);
}

void ByteWriter::put_varint(uint64_t value) {
  while (value >= 0x80) {
    bytes_.push_back(static_cast<uint8_t>((value & 0x7F) | 0x80));
    value >>= 7;
  }
  bytes_.push_back(static_cast<uint8_t>(value));
}

void ByteWriter::put_bytes(const uint8_t* data, size_t size) {
  if (size == 0) return;  // data may be null for an empty span
  bytes_.insert(bytes_.end(), data, data + size);
}

std::vector<uint8_t> ByteWriter::take() {
  std::vector<uint8_t> out = std::move(bytes_);
  bytes_.clear();
  return out;
}

Status ByteReader::require(size_t num_bytes, const char* type, const char* what) const {
  if (num_bytes <= remaining()) return Status::ok();  // without building the name
  return check_bytes_left(num_bytes, remaining(),
                          field_name(type, what) + " at offset " + std::to_string(pos_));
}

uint64_t ByteReader::load_le(size_t num_bytes) {
  uint64_t value = 0;
  for (size_t i = 0; i < num_bytes; ++i) {
    value |= static_cast<uint64_t>(data_[pos_ + i]) << (8 * i);
  }
  pos_ += num_bytes;
  return value;
}

Result<uint8_t> ByteReader::get_u8(const char* what) {
  SWW_RETURN_IF_ERROR(require(1, "u8", what));
  return static_cast<uint8_t>(load_le(1));
}

Result<uint16_t> ByteReader::get_u16(const char* what) {
  SWW_RETURN_IF_ERROR(require(2, "u16", what));
  return static_cast<uint16_t>(load_le(2));
}

Result<uint32_t> ByteReader::get_u32(const char* what) {
  SWW_RETURN_IF_ERROR(require(4, "u32", what));
  return static_cast<uint32_t>(load_le(4));
}

Result<uint64_t> ByteReader::get_u64(const char* what) {
  SWW_RETURN_IF_ERROR(require(8, "u64", what));
  return load_le(8);
}

Result<float> ByteReader::get_f32(const char* what) {
  SWW_RETURN_IF_ERROR(require(4, "f32", what));
  const auto bits = static_cast<uint32_t>(load_le(4));
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

Result<double> ByteReader::get_f64(const char* what) {
  SWW_RETURN_IF_ERROR(require(8, "f64", what));
  const uint64_t bits = load_le(8);
  double value = 0.0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

Result<uint64_t> ByteReader::get_varint(const char* what) {
  uint64_t value = 0;
  for (size_t i = 0; i < kMaxVarintBytes; ++i) {
    if (pos_ + i >= size_) {
      return Status(StatusCode::kTruncated, field_name("varint", what) + " at offset " +
                                                std::to_string(pos_) + " runs past the end (" +
                                                std::to_string(remaining()) + " bytes remain)");
    }
    const uint8_t byte = data_[pos_ + i];
    const uint64_t group = byte & 0x7Fu;
    // The tenth byte holds bit 63 only.
    if (i == kMaxVarintBytes - 1 && group > 1) {
      return Status(StatusCode::kCorruptData, field_name("varint", what) + " at offset " +
                                                  std::to_string(pos_) + " overflows 64 bits");
    }
    value |= group << (7 * i);
    if ((byte & 0x80u) == 0) {
      pos_ += i + 1;
      return value;
    }
  }
  return Status(StatusCode::kCorruptData, field_name("varint", what) + " at offset " +
                                              std::to_string(pos_) + " is longer than " +
                                              std::to_string(kMaxVarintBytes) + " bytes");
}

Status ByteReader::get_bytes(uint8_t* out, size_t size, const char* what) {
  SWW_RETURN_IF_ERROR(require(size, "bytes", what));
  if (size > 0) std::memcpy(out, data_ + pos_, size);
  pos_ += size;
  return Status::ok();
}

Result<const uint8_t*> ByteReader::get_span(size_t size, const char* what) {
  SWW_RETURN_IF_ERROR(require(size, "bytes", what));
  const uint8_t* span = data_ + pos_;
  pos_ += size;
  return span;
}

Status ByteReader::skip(size_t size, const char* what) {
  SWW_RETURN_IF_ERROR(require(size, "bytes", what));
  pos_ += size;
  return Status::ok();
}

}  // namespace sww
