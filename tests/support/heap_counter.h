// Exact heap accounting for the memory tests and benchmark: replaces the global operator new
// and delete to count the bytes live and the peak. Include it in exactly one file of a program
// (it defines the replacement operators).
#pragma once

#include <malloc.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace sww::heap {

inline std::atomic<size_t> live{0};  // bytes allocated and not yet freed
inline std::atomic<size_t> peak{0};  // the most `live` has been since the last reset

inline void note_alloc(void* p) {
  if (p == nullptr) return;
  const size_t now = live.fetch_add(malloc_usable_size(p)) + malloc_usable_size(p);
  size_t high = peak.load();
  while (now > high && !peak.compare_exchange_weak(high, now)) {
  }
}

// Out of line, so that the compiler does not pair the free() with a new-expression it inlined
// (GCC's -Wmismatched-new-delete).
__attribute__((noinline)) inline void release(void* p) {
  if (p != nullptr) live.fetch_sub(malloc_usable_size(p));
  std::free(p);
}

}  // namespace sww::heap

void* operator new(size_t size) {
  void* p = std::malloc(size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  sww::heap::note_alloc(p);
  return p;
}
void* operator new[](size_t size) {
  return operator new(size);
}
void* operator new(size_t size, const std::nothrow_t&) noexcept {
  void* p = std::malloc(size == 0 ? 1 : size);
  sww::heap::note_alloc(p);
  return p;
}
void* operator new[](size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void operator delete(void* p) noexcept {
  sww::heap::release(p);
}
void operator delete[](void* p) noexcept {
  operator delete(p);
}
void operator delete(void* p, size_t) noexcept {
  operator delete(p);
}
void operator delete[](void* p, size_t) noexcept {
  operator delete(p);
}
