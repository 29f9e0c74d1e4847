// Sine and cosine that give the same bits on every platform: the decoder's angle table.
//
// A .swg file must decode to the same mesh everywhere, but the C libraries' sin() and cos()
// differ in the last bit (glibc and the musl-derived libm of WebAssembly builds disagree on
// 4,004 of the 2^16 quantized angles, and neither is always correctly rounded). These use
// only +, -, * and / on IEEE-754 doubles, which every platform rounds the same way, and
// carry about 100 bits (double-double arithmetic) through the argument reduction and the
// Taylor series, so the final rounding to a double is correct: the result is the double
// nearest to the exact sine or cosine of the argument (correctly rounded), unless the exact
// value lies within about 2^-100 relative of half-way between two doubles. Slower than libm
// (about 0.5 µs a call): meant for tables, not inner loops.
#pragma once

namespace sww {

struct SinCos {
  double sin = 0, cos = 1;
};

// Valid for |x| <= 2^20 (the reduction keeps the quadrant count exact); larger arguments, NaN
// and infinities give NaN.
SinCos exact_sin_cos(double x);

}  // namespace sww
