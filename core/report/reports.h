// The JSON reports that `swingwrapper info --json` and `measure --json` print and the Python
// module returns as dicts, built in one place: what a .swg file holds (from its container and
// payload headers, without decoding), the sizing field's header parameters, and a surface
// distance. nlohmann::json values (only its forward declarations come in through this header).
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "common/status.h"
#include "geometry/sizing.h"
#include "metrics/surface_distance.h"

namespace sww {

// What `info --json` prints of a file's bytes, without "input" and "timings": bytes, mode,
// version, payload_bytes, the payload header's fields (per part for a file of parts) and
// bits_per_triangle. Fails as parse_container() and the payload's header reader do (the
// lossless header's messages start "lossless header: ").
Result<nlohmann::json> file_info_json(const std::vector<uint8_t>& file);

// The adaptive field's header parameters (strength, signal, angles, range, grading).
nlohmann::json sizing_json(const SizingParams& params);

// What `measure --json` prints of a distance: forward, backward and symmetric (mean, rms, max,
// their % of the diagonal, samples), the diagonal, and timings (build, forward, backward,
// measure seconds; the caller adds load_seconds).
nlohmann::json distance_json(const SurfaceDistance& distance);

}  // namespace sww
