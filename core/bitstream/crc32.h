// CRC-32 as in IEEE 802.3, zlib and PNG: polynomial 0x04C11DB7 reflected (0xEDB88320), initial
// value and final xor 0xFFFFFFFF. crc32("123456789") == 0xCBF43926.
//
// Table-driven, eight bytes per step ("slicing-by-8", Kounavis and Berry 2005), tables built at
// compile time.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sww {

// Extends `crc` (the value returned for the bytes so far, 0 for none) with `size` more bytes,
// so that crc32_update(crc32(a), b) == crc32(a followed by b). `data` may be null when size is 0.
uint32_t crc32_update(uint32_t crc, const uint8_t* data, size_t size);

// The CRC-32 of `size` bytes.
inline uint32_t crc32(const uint8_t* data, size_t size) {
  return crc32_update(0, data, size);
}

}  // namespace sww
