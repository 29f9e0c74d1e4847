// SWW_ASSERT: checks of our own invariants, on in debug and sanitizer builds.
// Never used for input validation: bad input gets a Status.
#pragma once

#include <cstdio>
#include <cstdlib>

#if defined(SWW_ENABLE_ASSERTS) && SWW_ENABLE_ASSERTS
#define SWW_ASSERT(cond)                                                                \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::fprintf(stderr, "%s:%d: assertion failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                     \
    }                                                                                   \
  } while (false)
#else
#define SWW_ASSERT(cond) ((void)0)
#endif
