// Shared by the benchmark programs: where the shared test meshes are, and how a setup that
// cannot go on says so.
//
// SWW_MODELS_DIR in the environment first, then the CMake option of the same name (compiled in
// as SWW_DEFAULT_MODELS_DIR), as for the tests.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/status.h"

namespace sww::bench {

inline std::string models_dir() {
  const char* env = std::getenv("SWW_MODELS_DIR");
  return env != nullptr && *env != '\0' ? env : SWW_DEFAULT_MODELS_DIR;
}

// The path of shared model `name`, e.g. "glmark2-bunny.obj".
inline std::string model_path(const char* name) {
  return models_dir() + "/" + name;
}

// True when `result` holds a value; otherwise prints "skipping: <why>" for the benchmark's
// summary.
template <class T>
bool usable(const Result<T>& result) {
  if (result.is_ok()) return true;
  std::printf("skipping: %s\n", result.status().message().c_str());
  return false;
}

}  // namespace sww::bench
