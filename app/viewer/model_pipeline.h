// The viewer's work, off the UI thread: loading a model and coding it losslessly (stream demo,
// stats, error map of the decoded mesh), and retiling it at a target size (partition, clers
// and error views, rate-distortion points).
//
// Target size to edge length follows the SwingWrapper paper (section 3.5):
//   L = 4 * sqrt(A / (S * sqrt(3))),  A = area of M, S = target size in bits.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "background_job.h"
#include "codec/lossless_codec.h"
#include "draw_data.h"
#include "mesh/indexed_mesh.h"
#include "mesh/mesh_validate.h"
#include "metrics/surface_distance.h"
#include "metrics/triangle_bvh.h"
#include "retile/retiler.h"

namespace sww::viewer {

// L for a target size (see the file comment); 0 when the area or the size is not positive.
double edge_length_for_size(double area, uint64_t target_bytes);
// The number of equilateral triangles of side L that cover `area` (the retiler's step count,
// roughly), for progress bars; at least 1.
double expected_retile_triangles(double area, double edge_length);

struct LoadedModel {
  std::string path;
  IndexedMesh mesh;  // M
  MeshReport report;
  MeshBounds bounds;
  double area = 0;
  std::shared_ptr<const TriangleBvh> bvh;  // of M, shared with the retile jobs
  // The lossless .swg of M: the stream demo plays it.
  std::shared_ptr<const std::vector<uint8_t>> swg;
  LosslessEncodeStats lossless;
  double encode_ms = 0, decode_ms = 0;
  IndexedMesh decoded;                    // the .swg decoded (quantized positions)
  std::vector<double> decoded_distances;  // per vertex of `decoded`, to M
  SurfaceDistance decoded_distance;       // M versus `decoded`
};

// Loads, validates, encodes, decodes and measures `path`. Errors carry the load_mesh message;
// kCancelled when `progress` is cancelled.
Result<LoadedModel> load_model(const std::string& path, JobProgress& progress);

struct RetileSettings {
  uint64_t target_bytes = 4000;
  double snap_threshold_rel = 0.5;
  int angle_bits = 8;
};

struct RetiledModel {
  RetileSettings settings;
  double edge_length = 0;
  bool finished = false;                 // false: `failure` says where it stopped
  std::optional<RetileFailure> failure;  // set when sampling failed
  std::string failure_message;
  IndexedMesh mesh;  // M' (so far, when it failed)
  std::vector<Clers> labels;
  IndexedMesh partition;
  std::vector<int32_t> partition_ids;
  std::vector<std::vector<glm::dvec3>> paths;
  RetileStats stats;
  std::array<size_t, kNumClersSymbols> histogram{};
  double retile_ms = 0;
  // Estimated stream sizes until the SwingWrapper codec exists: the clers string at its order-0
  // entropy and k raw bits per new (C) vertex.
  double clers_bytes_estimate = 0;
  double angle_bytes = 0;
  bool measured = false;                 // false when M' is empty or the run failed
  std::vector<double> vertex_distances;  // per vertex of M', to M
  SurfaceDistance distance;              // M versus M'
  double measure_ms = 0;
};

// Whether this build has the retiler (core/retile/retiler.cpp existed at configure time).
bool have_retiler();

// Retiles `model` at `settings`. A sampling failure is not an error: the result then holds M'
// as far as it got and the failure. Errors: kInvalidArgument from the retiler's options,
// kCancelled, kUnsupported when the retiler is not built.
Result<RetiledModel> retile_model(const LoadedModel& model, const RetileSettings& settings,
                                  JobProgress& progress);

// The order-0 entropy, in bytes, of a symbol string with these counts.
double entropy_bytes(const std::array<size_t, kNumClersSymbols>& counts);

}  // namespace sww::viewer
