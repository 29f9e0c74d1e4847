// Retiling to the end with retries, and the search for the largest workable L (see retiler.h).
#include <algorithm>
#include <cmath>
#include <optional>

#include "mesh/corner_table.h"
#include "mesh/mesh_measures.h"
#include "metrics/triangle_bvh.h"
#include "retile/retiler.h"
#include "retile/surface_curvature.h"

namespace sww {
namespace {

// M's BVH for the failures' thickness, built at the first failure that needs it and shared by
// the retilings of one retile() or find_largest_length() call.
class FailureBvh {
 public:
  explicit FailureBvh(const IndexedMesh& mesh) : mesh_(mesh) {}
  void measure(RetileFailure* failure) {
    if (!built_) {
      built_ = true;
      Result<TriangleBvh> bvh = TriangleBvh::build(mesh_);
      if (bvh.is_ok()) bvh_ = std::move(*bvh);
    }
    if (bvh_) measure_failure_thickness(mesh_, failure, &*bvh_);
  }

 private:
  const IndexedMesh& mesh_;
  bool built_ = false;
  std::optional<TriangleBvh> bvh_;
};

Result<RetileResult> retile_measured(const IndexedMesh& mesh, const RetileOptions& options,
                                     RetileFailure* failure, FailureBvh* bvh);

}  // namespace

double edge_length_for_triangles(const IndexedMesh& mesh, double triangles) {
  return std::sqrt(4 * surface_area(mesh) / (std::sqrt(3.0) * triangles));
}

Result<LargestLength> find_largest_length(const IndexedMesh& mesh, const RetileOptions& options,
                                          int runs, RetileFailure* failure) {
  if (!(options.edge_length > 0))
    return Status(StatusCode::kInvalidArgument, "the starting L must be positive");
  LargestLength best;
  FailureBvh bvh(mesh);
  double ok_length = 0, bad_length = 0;
  bool at_ceiling = false;  // the last failure passed options.max_triangles
  auto trial = [&](double length_to_try) -> Result<bool> {
    RetileOptions o = options;
    o.edge_length = length_to_try;
    RetileFailure why;
    Result<RetileResult> r = retile_measured(mesh, o, &why, &bvh);
    ++best.runs;
    if (r.is_ok()) {
      ok_length = length_to_try;
      best.edge_length = length_to_try;
      best.result = std::move(*r);
      return true;
    }
    if (r.status().code() != StatusCode::kRetileFailure) return r.status();
    bad_length = length_to_try;
    best.failed_length = length_to_try;
    best.failure = why;
    at_ceiling = why.triangle_ceiling > 0;
    if (failure != nullptr) *failure = why;
    return false;
  };
  // Bracket: grow from a success, or shrink from a failure.
  Result<bool> first = trial(options.edge_length);
  if (!first.is_ok()) return first.status();
  // The search goes no finer than L / 1024 nor than about kLargestSearchTriangles triangles
  // (16 times the input's when that is more): each halving quadruples the work.
  const double finest_triangles =
      std::max(kLargestSearchTriangles, 16.0 * static_cast<double>(mesh.num_triangles()));
  const double floor_length =
      std::max(options.edge_length / 1024, edge_length_for_triangles(mesh, finest_triangles));
  while (best.runs < runs) {
    if (ok_length > 0 && bad_length > 0) break;
    if (at_ceiling && ok_length == 0) break;  // a smaller L only makes more triangles
    const double next = ok_length > 0 ? ok_length * 2 : bad_length / 2;
    if (next < floor_length) break;
    Result<bool> t = trial(next);
    if (!t.is_ok()) return t.status();
  }
  if (ok_length == 0) {
    return Status(StatusCode::kRetileFailure,
                  "no edge length down to " + std::to_string(bad_length) + " (about " +
                      std::to_string(std::lround(4 * surface_area(mesh) /
                                                 (std::sqrt(3.0) * bad_length * bad_length))) +
                      " triangles) retiles the mesh: " + best.failure.message());
  }
  // Bisect (geometrically) between the largest success and the smallest failure.
  while (best.runs < runs && bad_length > 0 && bad_length / ok_length > 1.02) {
    const double mid = std::sqrt(ok_length * bad_length);
    Result<bool> t = trial(mid);
    if (!t.is_ok()) return t.status();
  }
  best.failed_length = bad_length;
  return best;
}

uint32_t attempt_seed(const IndexedMesh& mesh, const RetileOptions& options, int attempt) {
  const uint32_t first = options.seed_vertex != kInvalidIndex ? options.seed_vertex : 0;
  if (attempt == 0 || mesh.num_vertices() == 0) return first;
  // Golden-ratio steps through the vertex numbering.
  const auto n = static_cast<uint64_t>(mesh.num_vertices());
  const auto step = static_cast<uint64_t>(0.6180339887498949 * static_cast<double>(n)) | 1u;
  return static_cast<uint32_t>((first + static_cast<uint64_t>(attempt) * step) % n);
}

namespace {

// A failed run is replayed up to kRepairs times, each with one more choice forbidden among the
// kRepairDepth latest steps around its failing gate, while the replays' steps add up to at
// most kRepairWork times the failed run's plus kRepairSteps (late failures on large inputs get
// fewer replays).
constexpr int kRepairs = 12;
constexpr size_t kRepairDepth = 6;
constexpr size_t kRepairWork = 4;
constexpr size_t kRepairSteps = 50000;

Result<RetileResult> retile_with(const IndexedMesh& mesh, const RetileOptions& options,
                                 RetileFailure* failure);

// The reference curvature that centres the field: the median of the estimates (κ L)² a
// uniform retiling at the same L makes, as κ in model units. 0 when there were none.
double median_curvature(const RetileResult& uniform) {
  std::vector<double> x = uniform.sizing_estimates;
  if (x.empty() || !(uniform.edge_length > 0)) return 0;
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2), x.end());
  return std::sqrt(x[x.size() / 2]) / uniform.edge_length;
}

}  // namespace

Result<RetileResult> retile(const IndexedMesh& mesh, const RetileOptions& options,
                            RetileFailure* failure) {
  FailureBvh bvh(mesh);
  return retile_measured(mesh, options, failure, &bvh);
}

namespace {

// retile() without the thickness.
Result<RetileResult> retile_unmeasured(const IndexedMesh& mesh, const RetileOptions& options,
                                       RetileFailure* failure) {
  if (options.adapt.strength == 0) return retile_with(mesh, options, failure);
  if (options.adapt.reference_curvature > 0) return retile_with(mesh, options, failure);
  RetileOptions adaptive = options;
  if (options.adapt.signal == SizingSignal::kCodes) {
    // The signalled field is centred on M's own curvature; flat M: nothing to adapt to.
    adaptive.adapt.reference_curvature =
        retiling::median_surface_curvature(mesh, options.edge_length);
    if (!(adaptive.adapt.reference_curvature > 0)) adaptive.adapt = SizingOptions{};
    return retile_with(mesh, adaptive, failure);
  }
  // Centre the field first: a uniform run at the same L.
  RetileOptions uniform = options;
  uniform.adapt = SizingOptions{};
  Result<RetileResult> first = retile_with(mesh, uniform, failure);
  if (!first.is_ok()) return first;
  adaptive.adapt.reference_curvature = median_curvature(*first);
  if (!(adaptive.adapt.reference_curvature > 0)) return first;  // flat: nothing to adapt to
  return retile_with(mesh, adaptive, failure);
}

// retile(), its failure's thickness measured and in its message.
Result<RetileResult> retile_measured(const IndexedMesh& mesh, const RetileOptions& options,
                                     RetileFailure* failure, FailureBvh* bvh) {
  RetileFailure why;
  Result<RetileResult> result = retile_unmeasured(mesh, options, &why);
  if (result.is_ok() || result.status().code() != StatusCode::kRetileFailure || why.stage.empty()) {
    if (failure != nullptr && !why.stage.empty()) *failure = why;
    return result;
  }
  bvh->measure(&why);
  if (failure != nullptr) *failure = why;
  return Status(StatusCode::kRetileFailure, why.message());
}

// The choices of the latest steps (at most kRepairDepth) whose triangles touch the failing
// gate's ends, most recent first: the ones a repair forbids in turn.
std::vector<RetileOptions::Avoid> choices_around(const Retiler& retiler,
                                                 const RetileFailure& failure) {
  std::vector<RetileOptions::Avoid> choices;
  if (failure.gate_a == kInvalidIndex) return choices;
  const std::vector<Triangle>& triangles = retiler.triangles();
  const std::vector<int64_t>& tips = retiler.step_tips();
  for (size_t f = std::min(triangles.size(), tips.size()); f-- > 0;) {
    const Triangle& t = triangles[f];
    const bool touches = std::find(t.begin(), t.end(), failure.gate_a) != t.end() ||
                         std::find(t.begin(), t.end(), failure.gate_b) != t.end();
    if (!touches || tips[f] == RetileOptions::Avoid::kNoChoice) continue;
    choices.push_back({f, tips[f]});
    if (choices.size() >= kRepairDepth) break;
  }
  return choices;
}

bool at_ceiling(const Retiler& retiler) {
  return retiler.failure() != nullptr && retiler.failure()->triangle_ceiling > 0;
}

Result<RetileResult> retile_with(const IndexedMesh& mesh, const RetileOptions& options,
                                 RetileFailure* failure) {
  Status first_error;
  const int attempts = std::max(1, options.attempts);
  // One run; `done` is set when it ends the search (a result, a cancel or a bad input).
  std::unique_ptr<Retiler> last;
  auto run_once = [&](const RetileOptions& run, bool* done) -> Result<RetileResult> {
    Result<std::unique_ptr<Retiler>> retiler = Retiler::create(mesh, run);
    *done = true;
    if (!retiler.is_ok()) return retiler.status();
    last = std::move(*retiler);
    const Status status = last->run();
    if (status.is_ok()) {
      Result<RetileResult> result = last->result();
      if (result.is_ok()) {
        result->seed_vertex = run.seed_vertex;
        result->avoided = run.avoid;
      }
      return result;
    }
    if (status.code() == StatusCode::kCancelled) return status;
    if (first_error.is_ok()) {
      first_error = status;
      if (failure != nullptr && last->failure() != nullptr) *failure = *last->failure();
    }
    // Past the ceiling another seed, repair or patch makes as many triangles: stop here.
    *done = at_ceiling(*last);
    return *done ? first_error : status;
  };
  // kAuto runs as kDummyFans first (Retiler::create); the patches only when every seed failed
  // and the mesh has holes at all.
  auto with_seeds = [&](HoleMode holes) -> Result<RetileResult> {
    for (int attempt = 0; attempt < attempts; ++attempt) {
      RetileOptions run = options;
      run.seed_vertex = attempt_seed(mesh, options, attempt);
      run.holes = holes;
      bool done = false;
      Result<RetileResult> r = run_once(run, &done);
      if (done) return r;
      // Repairs: the run is replayed with one choice near the failing gate forbidden; a replay
      // that gets past the failure keeps its choice and goes on from its own failure.
      RetileFailure at = last->failure() != nullptr ? *last->failure() : RetileFailure{};
      std::vector<RetileOptions::Avoid> choices = choices_around(*last, at);
      const size_t budget = kRepairWork * at.step + kRepairSteps;
      size_t spent = 0;
      for (int repair = 0; repair < kRepairs && !choices.empty() && spent < budget; ++repair) {
        RetileOptions trial = run;
        trial.avoid.push_back(choices.front());
        choices.erase(choices.begin());
        r = run_once(trial, &done);
        if (done) return r;
        spent += last->steps_taken();
        const RetileFailure* now = last->failure();
        if (now != nullptr && now->step > at.step) {
          run = trial;
          at = *now;
          choices = choices_around(*last, at);
        }
      }
      // Failures of the start itself (L too large for a component) do not depend on the seed
      // much; still try the others, they are cheap when they fail early.
    }
    return first_error;
  };
  Result<RetileResult> result = with_seeds(options.holes);
  if (result.is_ok() || result.status().code() != StatusCode::kRetileFailure ||
      options.holes != HoleMode::kAuto) {
    return result;
  }
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  if (!table.is_ok() || !table->has_boundary()) return result;
  return with_seeds(HoleMode::kPatches);
}

}  // namespace

}  // namespace sww
