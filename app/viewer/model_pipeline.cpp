// Loading, lossless coding and retiling for the viewer (see model_pipeline.h).
#include "model_pipeline.h"

#include <chrono>
#include <cmath>

#include "codec/stream_decoder.h"
#include "mesh/mesh_io.h"
#include "palette.h"

namespace sww::viewer {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

Status cancelled() {
  return Status(StatusCode::kCancelled, "cancelled");
}

// The measuring part shared by both pipelines: per-vertex distances of `test` to M and the
// two-sided surface distance.
Status measure_against(const LoadedModel& model, const IndexedMesh& test,
                       std::vector<double>* vertex_distance, SurfaceDistance* distance) {
  *vertex_distance = vertex_distances(test, *model.bvh);
  Result<SurfaceDistance> measured = measure_surface_distance(model.mesh, test);
  if (!measured) return measured.status();
  *distance = *measured;
  return Status::ok();
}

}  // namespace

double edge_length_for_size(double area, uint64_t target_bytes) {
  const double bits = 8.0 * static_cast<double>(target_bytes);
  if (!(area > 0.0) || !(bits > 0.0)) return 0.0;
  return 4.0 * std::sqrt(area / (bits * std::sqrt(3.0)));
}

double expected_retile_triangles(double area, double edge_length) {
  if (!(edge_length > 0.0)) return 1.0;
  const double equilateral = std::sqrt(3.0) / 4.0 * edge_length * edge_length;
  return std::max(1.0, area / equilateral);
}

double entropy_bytes(const std::array<size_t, kNumClersSymbols>& counts) {
  double total = 0.0;
  for (size_t c : counts) total += static_cast<double>(c);
  if (total <= 0.0) return 0.0;
  double bits = 0.0;
  for (size_t c : counts) {
    if (c == 0) continue;
    const double p = static_cast<double>(c) / total;
    bits -= static_cast<double>(c) * std::log2(p);
  }
  return bits / 8.0;
}

Result<LoadedModel> load_model(const std::string& path, JobProgress& progress) {
  LoadedModel model;
  model.path = path;
  // load_mesh: read and validate M.
  progress.set(0.02f, "loading");
  Result<IndexedMesh> mesh = load_mesh(path, LoadOptions{}, &model.report);
  if (!mesh) return mesh.status();
  model.mesh = std::move(*mesh);
  model.bounds = mesh_bounds(model.mesh);
  model.area = mesh_area(model.mesh);
  if (progress.is_cancelled()) return cancelled();

  // encode_lossless: the .swg the stream demo plays.
  progress.set(0.15f, "encoding (lossless)");
  const Clock::time_point encode_start = Clock::now();
  Result<std::vector<uint8_t>> swg = encode_lossless(model.mesh, {}, &model.lossless);
  if (!swg) return swg.status().with_context(path);
  model.encode_ms = ms_since(encode_start);
  model.swg = std::make_shared<const std::vector<uint8_t>>(std::move(*swg));
  if (progress.is_cancelled()) return cancelled();

  // decode_swg: timing and the decoded mesh for the quantization error map.
  progress.set(0.35f, "decoding");
  const Clock::time_point decode_start = Clock::now();
  Result<IndexedMesh> decoded = decode_swg(*model.swg);
  if (!decoded) return decoded.status().with_context(path + ": decoding its own .swg");
  model.decode_ms = ms_since(decode_start);
  model.decoded = std::move(*decoded);
  if (progress.is_cancelled()) return cancelled();

  // TriangleBvh::build and measure: distance of the decoded mesh to M.
  progress.set(0.5f, "measuring (decoded vs M)");
  Result<TriangleBvh> bvh = TriangleBvh::build(model.mesh);
  if (!bvh) return bvh.status().with_context(path);
  model.bvh = std::make_shared<const TriangleBvh>(std::move(*bvh));
  SWW_RETURN_IF_ERROR(
      measure_against(model, model.decoded, &model.decoded_distances, &model.decoded_distance));
  progress.set(1.0f, "done");
  return model;
}

#ifdef SWW_HAVE_RETILER

bool have_retiler() {
  return true;
}

namespace {

// Copies the retiler's state (M', labels, partition, paths) into `out`.
void snapshot_retiler(const Retiler& retiler, RetiledModel* out) {
  out->mesh.positions = retiler.positions();
  out->mesh.triangles = retiler.triangles();
  out->labels = retiler.face_labels();
  out->partition = retiler.partition_mesh();
  out->partition_ids = retiler.partition_ids();
  out->paths = retiler.paths();
  out->histogram = clers_histogram(out->labels);
}

}  // namespace

Result<RetiledModel> retile_model(const LoadedModel& model, const RetileSettings& settings,
                                  JobProgress& progress) {
  RetiledModel out;
  out.settings = settings;
  out.edge_length = edge_length_for_size(model.area, settings.target_bytes);
  RetileOptions options;
  options.edge_length = out.edge_length;
  options.snap_threshold_rel = settings.snap_threshold_rel;
  options.angle_bits = settings.angle_bits;

  // Retiler::create, then step() until finished, failed or cancelled.
  progress.set(0.0f, "retiling");
  const Clock::time_point start = Clock::now();
  Result<std::unique_ptr<Retiler>> retiler = Retiler::create(model.mesh, options);
  if (!retiler) return retiler.status();
  const double expected = expected_retile_triangles(model.area, out.edge_length);
  Status status;
  while (!(*retiler)->finished()) {
    if (progress.is_cancelled()) return cancelled();
    status = (*retiler)->step();
    if (!status) break;
    const double steps = static_cast<double>((*retiler)->steps_taken());
    progress.set_fraction(static_cast<float>(0.8 * std::min(steps / expected, 1.0)));
  }
  out.retile_ms = ms_since(start);
  out.finished = (*retiler)->finished() && status.is_ok();
  if (!status && status.code() != StatusCode::kRetileFailure) return status;
  if (const RetileFailure* failure = (*retiler)->failure()) {
    out.failure = *failure;
    out.failure_message = failure->message();
  }
  snapshot_retiler(**retiler, &out);
  if (out.finished) {
    Result<RetileResult> result = (*retiler)->result();
    if (!result) return result.status();
    out.stats = result->stats;
    out.mesh = std::move(result->mesh);
    out.labels = std::move(result->face_labels);
    out.partition = std::move(result->partition);
    out.partition_ids = std::move(result->partition_ids);
    out.histogram = clers_histogram(out.labels);
  }
  out.clers_bytes_estimate = entropy_bytes(out.histogram);
  out.angle_bytes = static_cast<double>(out.histogram[static_cast<size_t>(Clers::kC)]) *
                    settings.angle_bits / 8.0;

  // measure: M' against M, only for a finished M'.
  if (out.finished && !out.mesh.triangles.empty()) {
    if (progress.is_cancelled()) return cancelled();
    progress.set(0.85f, "measuring (M' vs M)");
    const Clock::time_point measure_start = Clock::now();
    SWW_RETURN_IF_ERROR(measure_against(model, out.mesh, &out.vertex_distances, &out.distance));
    out.measure_ms = ms_since(measure_start);
    out.measured = true;
  }
  progress.set(1.0f, "done");
  return out;
}

#else

bool have_retiler() {
  return false;
}

Result<RetiledModel> retile_model(const LoadedModel&, const RetileSettings&, JobProgress&) {
  return Status(StatusCode::kUnsupported,
                "retiler not built (core/retile/retiler.cpp was missing at configure time)");
}

#endif

}  // namespace sww::viewer
