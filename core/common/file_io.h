// Whole-file reads and atomic writes: a failed run leaves the user's files as they were.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/status.h"

namespace sww {

// Reads a whole file. kIoError names the path and the reason.
Result<std::vector<uint8_t>> read_file(const std::string& path);

// Writes `bytes` to a temporary file beside `path`, then renames it over `path`. On any failure
// the temporary file is removed and `path` is untouched.
Status write_file_atomic(const std::string& path, const std::vector<uint8_t>& bytes);

// Same, for writers that need a file name (such as OpenMesh's): `write_to(tmp_path)` writes the
// temporary file; it is renamed over `path` only when it returns ok.
Status write_file_atomic(const std::string& path,
                         const std::function<Status(const std::string& tmp_path)>& write_to);

}  // namespace sww
