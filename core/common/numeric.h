// Small numeric constants and helpers that several coders share, kept in one place so that
// encoder, decoder and retiler compute with the very same values.
#pragma once

#include <cstdint>

namespace sww {

// √3, for the height L·√3/2 of the equilateral triangles the SwingWrapper paper assumes.
constexpr double kSqrt3 = 1.7320508075688772935274463415059;

// The number of bits needed to write `value`: 0 for 0, 1 for 1, 2 for 2 and 3, ... 32 for
// values from 2^31.
inline int bit_length(uint32_t value) {
  int n = 0;
  while (value != 0) {
    ++n;
    value >>= 1;
  }
  return n;
}

}  // namespace sww
