// Shared helpers for the test suites: where the shared models and the project's assets live.
//
// The shared models are found through SWW_MODELS_DIR (environment first, then the CMake option of
// the same name). Tests that need a model skip with a message naming the folder when it is absent.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace sww::test {

// True in the sanitizer tree (ASan), where the slowest tests that only exercise code paths (the
// viewer's captures, its frame benchmark) run on smaller inputs; goals are asserted in the
// release tree.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

inline std::filesystem::path models_dir() {
  if (const char* env = std::getenv("SWW_MODELS_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return SWW_DEFAULT_MODELS_DIR;
}

inline std::filesystem::path assets_dir() {
  return SWW_ASSETS_DIR;
}

inline std::filesystem::path bin_dir() {
  return SWW_BIN_DIR;
}

}  // namespace sww::test

// Declares `path` as the shared model `name`, or skips the test when it is missing.
#define SWW_REQUIRE_MODEL(path, name)                                                      \
  const std::filesystem::path path = ::sww::test::models_dir() / (name);                   \
  if (!std::filesystem::exists(path)) {                                                    \
    GTEST_SKIP() << "shared model " << path                                                \
                 << " not found; set SWW_MODELS_DIR to the folder with the shared models"; \
  }
