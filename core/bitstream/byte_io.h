// ByteWriter and ByteReader: the byte-level layer under every .swg section.
//
// Fixed-width integers are little-endian; floats and doubles are their IEEE-754 bit pattern
// (exact round trip, NaN payloads included); varints are unsigned LEB128 (7 bits per byte, low
// group first, high bit = "more follows"), at most 10 bytes for a uint64_t.
//
// ByteReader never reads outside [data, data + size): every get_* checks the bytes left first and
// fails with a Status that names what was being read, its offset and how many bytes remain, e.g.
// "varint at offset 17 runs past the end (2 bytes remain)". A failed read consumes nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/status.h"

namespace sww {

// Longest LEB128 encoding of a uint64_t.
constexpr size_t kMaxVarintBytes = 10;

// Appends to a growing byte buffer that it owns. Writes cannot fail.
class ByteWriter {
 public:
  ByteWriter() = default;

  void reserve(size_t num_bytes) { bytes_.reserve(num_bytes); }

  void put_u8(uint8_t value) { bytes_.push_back(value); }
  void put_u16(uint16_t value);
  void put_u32(uint32_t value);
  void put_u64(uint64_t value);
  // The exact IEEE-754 binary32 bit pattern of `value`, as a u32.
  void put_f32(float value);
  // The exact IEEE-754 binary64 bit pattern of `value`, as a u64.
  void put_f64(double value);
  // Unsigned LEB128, 1 to kMaxVarintBytes bytes, always the shortest form.
  void put_varint(uint64_t value);
  void put_bytes(const uint8_t* data, size_t size);
  void put_bytes(const std::vector<uint8_t>& data) { put_bytes(data.data(), data.size()); }

  size_t size() const { return bytes_.size(); }
  const std::vector<uint8_t>& bytes() const { return bytes_; }
  // Moves the buffer out; the writer is empty afterwards.
  std::vector<uint8_t> take();

 private:
  std::vector<uint8_t> bytes_;
};

// Reads from a buffer it does not own; the buffer must outlive the reader. `what`, where a get_*
// takes one, names the field in error messages ("payload size (u32) at offset 8 ...");
// nullptr names only the type.
class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(data == nullptr ? 0 : size) {}

  // Fail with kTruncated when fewer bytes remain than the value needs.
  Result<uint8_t> get_u8(const char* what = nullptr);
  Result<uint16_t> get_u16(const char* what = nullptr);
  Result<uint32_t> get_u32(const char* what = nullptr);
  Result<uint64_t> get_u64(const char* what = nullptr);
  Result<float> get_f32(const char* what = nullptr);
  Result<double> get_f64(const char* what = nullptr);
  // kTruncated when the input ends inside the varint; kCorruptData when it is longer than
  // kMaxVarintBytes or its value does not fit in 64 bits. Non-shortest forms are accepted.
  Result<uint64_t> get_varint(const char* what = nullptr);
  // Copies `size` bytes to `out` (caller-owned, at least `size` bytes).
  Status get_bytes(uint8_t* out, size_t size, const char* what = nullptr);
  // Returns a pointer to the next `size` bytes inside the reader's buffer (no copy) and skips
  // them. The pointer lives as long as the buffer.
  Result<const uint8_t*> get_span(size_t size, const char* what = nullptr);
  Status skip(size_t size, const char* what = nullptr);

  size_t position() const { return pos_; }
  size_t remaining() const { return size_ - pos_; }
  bool at_end() const { return pos_ == size_; }
  size_t size() const { return size_; }

 private:
  // kTruncated "<what> (<type>) at offset P needs N bytes, R remain" when N > remaining().
  Status require(size_t num_bytes, const char* type, const char* what) const;
  uint64_t load_le(size_t num_bytes);

  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace sww
