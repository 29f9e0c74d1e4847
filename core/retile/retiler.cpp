// The SwingWrapper retiler's front (see retiler.h): checks and set-up, what a run has made so
// far, and the finished result. The growth itself is in growth.h and the pieces it uses.
#include "retile/retiler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "common/checks.h"
#include "mesh/corner_table.h"
#include "mesh/mesh_checks.h"
#include "metrics/thickness.h"
#include "metrics/triangle_bvh.h"
#include "retile/growth.h"
#include "retile/hole_patches.h"

namespace sww {

using namespace retiling;

std::string RetileFailure::message() const {
  std::string text =
      "retiling stopped at step " + std::to_string(step) + " (" + stage + "): " + reason;
  if (gate_a != kInvalidIndex) {
    text += "; gate (" + std::to_string(gate_a) + ", " + std::to_string(gate_b) + ")";
  }
  if (original_face != kInvalidIndex) text += "; near face " + std::to_string(original_face);
  char where[96];
  std::snprintf(where, sizeof(where), " at (%.6g, %.6g, %.6g)", point.x, point.y, point.z);
  text += where;
  if (triangloid >= 0) text += "; against triangloid " + std::to_string(triangloid);
  if (thickness < std::numeric_limits<double>::infinity() && edge_length > 0) {
    char cause[96];
    std::snprintf(cause, sizeof(cause), "; the part is %.3g thick here, L = %.3g", thickness,
                  edge_length);
    text += cause;
  }
  return text;
}

void measure_failure_thickness(const IndexedMesh& mesh, RetileFailure* failure,
                               const TriangleBvh* bvh) {
  std::optional<TriangleBvh> own;
  if (bvh == nullptr) {
    Result<TriangleBvh> built = TriangleBvh::build(mesh);
    if (!built.is_ok()) return;
    own = std::move(*built);
    bvh = &*own;
  }
  if (bvh->num_triangles() != mesh.num_triangles()) return;
  uint32_t face = failure->original_face;
  if (face >= mesh.num_triangles()) face = bvh->closest_point(failure->point).face;
  failure->thickness = thickness_at(*bvh, failure->point, face);
}

namespace {

Status check_options(const RetileOptions& options, const IndexedMesh& mesh) {
  SWW_RETURN_IF_ERROR(check_positive(options.edge_length, "the edge length L"));
  if (!(options.snap_threshold_rel >= 0) || options.snap_threshold_rel > 2) {
    return Status(StatusCode::kInvalidArgument,
                  "the snap threshold must be in [0, 2] (a fraction of L)");
  }
  SWW_RETURN_IF_ERROR(
      check_in_range(options.angle_bits, kMinAngleBits, kMaxAngleBits, "angle bits"));
  SWW_RETURN_IF_ERROR(check_in_range(options.path_iterations, 0, 1000, "path iterations"));
  if (options.adapt.strength != 0) {
    const Result<SizingParams> sizing = sizing_params(options.adapt, options.edge_length);
    if (!sizing.is_ok()) return sizing.status();
  }
  if (mesh.triangles.empty()) return Status(StatusCode::kInvalidMesh, "the mesh has no faces");
  if (options.seed_vertex != kInvalidIndex && options.seed_vertex >= mesh.num_vertices()) {
    return Status(StatusCode::kInvalidArgument,
                  "seed vertex " + std::to_string(options.seed_vertex) + " is out of range (" +
                      std::to_string(mesh.num_vertices()) + " vertices)");
  }
  return Status::ok();
}

// A manifold mesh with faces and finite coordinates: its corner table.
Result<CornerTable> check_mesh(const IndexedMesh& mesh) {
  SWW_RETURN_IF_ERROR(check_finite_positions(mesh.positions));
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  if (!table.is_ok()) return table.status();
  if (const std::vector<uint32_t> bad = table->non_manifold_vertices(); !bad.empty()) {
    return Status(StatusCode::kInvalidMesh, std::to_string(bad.size()) +
                                                " non-manifold vertices, e.g. vertex " +
                                                std::to_string(bad[0]) + "; repair the mesh first");
  }
  return table;
}

// Valence-6 fraction over the interior vertices of M' (those on no hole face).
double valence6_fraction(const IndexedMesh& mesh, const std::vector<uint8_t>& hole_faces) {
  std::vector<uint32_t> valence(mesh.num_vertices(), 0);
  std::vector<uint8_t> on_hole(mesh.num_vertices(), 0);
  for (size_t f = 0; f < mesh.num_triangles(); ++f) {
    const bool hole = f < hole_faces.size() && hole_faces[f] != 0;
    for (uint32_t v : mesh.triangles[f]) {
      ++valence[v];
      if (hole) on_hole[v] = 1;
    }
  }
  size_t six = 0, interior = 0;
  for (size_t v = 0; v < valence.size(); ++v) {
    if (on_hole[v]) continue;
    ++interior;
    six += valence[v] == 6 ? 1u : 0u;
  }
  return interior == 0 ? 0 : static_cast<double>(six) / static_cast<double>(interior);
}

}  // namespace

Retiler::Retiler() = default;
Retiler::~Retiler() = default;

Result<std::unique_ptr<Retiler>> Retiler::create(const IndexedMesh& mesh,
                                                 const RetileOptions& options) {
  SWW_RETURN_IF_ERROR(check_options(options, mesh));
  Result<CornerTable> table = check_mesh(mesh);
  if (!table.is_ok()) return table.status();
  std::unique_ptr<Retiler> retiler(new Retiler());
  // Holes: dummy-vertex fans walk M as it is; patches close it first.
  const bool fans = table->has_boundary() && options.holes != HoleMode::kPatches;
  std::vector<uint32_t> patch_of_face;
  const IndexedMesh closed =
      fans ? IndexedMesh{} : close_holes_with_patches(mesh, *table, &patch_of_face);
  retiler->growth_ =
      std::make_unique<Growth>(fans ? mesh : closed, mesh.num_triangles(), mesh.num_vertices(),
                               options, fans, *table, std::move(patch_of_face));
  return retiler;
}

Status Retiler::step(RetileStep* info) {
  return growth_->step(info);
}

Status Retiler::run() {
  const RetileOptions& options = growth_->options();
  const size_t every = std::max<size_t>(1, options.progress_steps);
  size_t told = growth_->progress().steps;
  while (!growth_->progress().finished) {
    SWW_RETURN_IF_ERROR(growth_->step(nullptr));
    const size_t steps = growth_->progress().steps;
    if (options.on_progress && steps >= told + every) {
      if (!options.on_progress(steps)) {
        return Status(StatusCode::kCancelled,
                      "retiling cancelled after " + std::to_string(steps) + " triangles");
      }
      told = steps;
    }
  }
  return Status::ok();
}

bool Retiler::finished() const {
  return growth_->progress().finished;
}
const RetileFailure* Retiler::failure() const {
  const std::optional<RetileFailure>& failure = growth_->progress().failure;
  return failure ? &*failure : nullptr;
}
size_t Retiler::steps_taken() const {
  return growth_->progress().steps;
}
const std::vector<glm::dvec3>& Retiler::positions() const {
  return growth_->grown().positions;
}
const std::vector<Triangle>& Retiler::triangles() const {
  return growth_->boundary().triangles();
}
const std::vector<Clers>& Retiler::face_labels() const {
  return growth_->grown().labels;
}
const std::vector<int64_t>& Retiler::step_tips() const {
  return growth_->step_tips();
}
std::vector<uint8_t> Retiler::hole_faces() const {
  return growth_->hole_faces();
}

IndexedMesh Retiler::partition_mesh() const {
  const Surface& surface = growth_->surface();
  const SurfaceMesh& m = surface.mesh();
  IndexedMesh out;
  std::vector<uint32_t> index(m.n_vertices(), kInvalidIndex);
  for (FH f : m.faces()) {
    if (surface.original_face(f) >= growth_->real_faces()) continue;  // closes a hole
    Triangle t{};
    size_t k = 0;
    for (VH v : m.fv_range(f)) {
      uint32_t& slot = index[static_cast<size_t>(v.idx())];
      if (slot == kInvalidIndex) {
        slot = static_cast<uint32_t>(out.positions.size());
        out.positions.push_back(surface.point(v));
      }
      t[k++] = slot;
    }
    out.triangles.push_back(t);
  }
  return out;
}

std::vector<int32_t> Retiler::partition_ids() const {
  const Surface& surface = growth_->surface();
  std::vector<int32_t> ids;
  ids.reserve(surface.mesh().n_faces());
  for (FH f : surface.mesh().faces()) {
    if (surface.original_face(f) < growth_->real_faces()) ids.push_back(surface.triangloid(f));
  }
  return ids;
}

std::vector<std::vector<glm::dvec3>> Retiler::paths() const {
  return growth_->paths().polylines(growth_->surface());
}

RetileSnapshot Retiler::snapshot() const {
  RetileSnapshot s;
  s.mesh.positions = positions();
  s.mesh.triangles = triangles();
  s.labels = face_labels();
  s.hole_faces = hole_faces();
  s.partition = partition_mesh();
  s.partition_ids = partition_ids();
  s.paths = paths();
  if (failure() != nullptr) s.failure = *failure();
  s.steps = steps_taken();
  s.finished = finished();
  return s;
}

Result<RetileResult> Retiler::result() const {
  if (!finished()) return Status(StatusCode::kInvalidArgument, "the retiling is not finished");
  const GrownMesh& grown = growth_->grown();
  const ActiveBoundary& boundary = growth_->boundary();
  RetileResult r;
  r.mesh.positions = grown.positions;
  r.mesh.triangles = boundary.triangles();
  r.face_labels = grown.labels;
  r.starts_component = grown.starts;
  r.clers = grown.clers;
  r.angle_codes = grown.angle_codes;
  if (std::any_of(grown.height_codes.begin(), grown.height_codes.end(),
                  [](uint8_t code) { return code != 0; })) {
    r.height_codes = grown.height_codes;
    r.lateral_codes = grown.lateral_codes;
  }
  r.first_vertices = grown.first_vertices;
  r.edge_length = growth_->scale().edge_length;
  r.sizing = growth_->sizing();
  if (r.sizing.enabled()) r.reference_curvature = growth_->options().adapt.reference_curvature;
  r.c_lengths = grown.c_lengths;
  r.sizing_codes = grown.sizing_codes;
  r.sizing_estimates = grown.estimates;
  r.partition = partition_mesh();
  r.partition_ids = partition_ids();
  r.hole_faces = hole_faces();
  if (boundary.has_dummies()) {
    r.dummy_vertices.assign(r.mesh.num_vertices(), 0);
    for (size_t v = 0; v < r.dummy_vertices.size(); ++v)
      r.dummy_vertices[v] = boundary.is_dummy(static_cast<uint32_t>(v)) ? 1 : 0;
  }
  r.stats = growth_->stats();
  r.stats.valence6_fraction = valence6_fraction(r.mesh, r.hole_faces);
  return r;
}

IndexedMesh without_holes(const RetileResult& result) {
  // Keep the vertices' order (the decoder's), dropping those only hole faces use.
  std::vector<uint32_t> index(result.mesh.num_vertices(), kInvalidIndex);
  std::vector<Triangle> kept;
  for (size_t f = 0; f < result.mesh.num_triangles(); ++f) {
    if (f < result.hole_faces.size() && result.hole_faces[f]) continue;
    kept.push_back(result.mesh.triangles[f]);
    for (uint32_t v : kept.back()) index[v] = 0;
  }
  IndexedMesh out;
  for (size_t v = 0; v < index.size(); ++v) {
    if (index[v] == kInvalidIndex) continue;
    index[v] = static_cast<uint32_t>(out.positions.size());
    out.positions.push_back(result.mesh.positions[v]);
  }
  for (Triangle& t : kept) {
    for (uint32_t& v : t) v = index[v];
  }
  out.triangles = std::move(kept);
  return out;
}

}  // namespace sww
