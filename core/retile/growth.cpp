// The growth of M' (see growth.h): the step state machine and the numbered steps of a gate.
#include "retile/growth.h"

#include <algorithm>
#include <limits>

#include "retile/hole_patches.h"
#include "retile/triangloids.h"

namespace sww::retiling {
namespace {

// Samples this close to M's boundary (times L) move onto it (dummy-vertex holes).
constexpr double kBoundarySnap = 0.35;
// A triangle behind a gate whose tip is nearer the gate's line than this many heights is flat:
// "farther from its tip" then says little about which side is ahead.
constexpr double kFlatBehind = 0.3;
// The paper's snap tries at most this many border vertices, nearest first.
constexpr size_t kMaxSnaps = 6;

// M's edges longer than this many L are split before the growth starts (Surface::
// refine_long_edges): far finer than M's faces, the retiler would otherwise work on fans of
// ever longer slivers.
constexpr double kMaxEdgeLengths = 6;

// With a triangle ceiling, M's refinement stops after this many splits per triangle of it: a
// surface whose faces need more (slivers) would cost more time and memory to set up than a
// retiling within the ceiling may take.
constexpr size_t kRefineSplitsPerTriangle = 4;

Surface refined(const IndexedMesh& mesh, double max_edge_length, size_t max_triangles,
                bool* complete) {
  Surface surface(mesh);
  const size_t limit = max_triangles > 0 && max_triangles < SIZE_MAX / kRefineSplitsPerTriangle
                           ? kRefineSplitsPerTriangle * max_triangles
                           : SIZE_MAX;
  *complete = surface.refine_long_edges(max_edge_length, limit);
  return surface;
}

// The field's parameters. Retiler::create checked the options; a field it could not build
// stays uniform.
SizingParams checked_sizing(const RetileOptions& options) {
  const Result<SizingParams> params = sizing_params(options.adapt, options.edge_length);
  return params.is_ok() ? *params : SizingParams{};
}

}  // namespace

Growth::Growth(const IndexedMesh& surface_mesh, size_t real_faces, size_t real_vertices,
               const RetileOptions& options, bool fans, const CornerTable& table,
               std::vector<uint32_t> patch_of_face)
    : options_(options),
      real_faces_(real_faces),
      real_vertices_(real_vertices),
      surface_(refined(surface_mesh, kMaxEdgeLengths * options.edge_length, options.max_triangles,
                       &refined_)),
      scale_{options.edge_length, 0, 0, 0},
      sizing_params_(checked_sizing(options)),
      quantizers_(options.angle_bits, sizing_params_.matched_angles()),
      boundary_(true),
      tracer_(surface_, scratch_, scale_, options.path_iterations, fans),
      sampler_(surface_, scratch_, scale_, boundary_, fans),
      corners_(surface_, boundary_, scale_),
      fans_(fans),
      patch_of_face_(std::move(patch_of_face)),
      components_(find_components(surface_, options.seed_vertex, real_faces, real_vertices, fans,
                                  options.edge_length)) {
  if (fans) fans_.init_loops(table, real_vertices);
  move_seeds_off_creases(surface_, &components_, real_faces, fans, options.edge_length);
  if (sizing_params_.signalled()) {
    curvature_ = std::make_unique<SurfaceCurvature>(surface_mesh, real_vertices,
                                                    options.edge_length, options.edge_length);
  }
}

Status Growth::step(RetileStep* info) {
  if (progress_.failure) return Status(StatusCode::kRetileFailure, progress_.failure->message());
  if (progress_.finished) return Status::ok();
  if (!refined_) return fail_at_ceiling();
  const auto t0 = std::chrono::steady_clock::now();
  const size_t index = progress_.steps;
  StepWork work;
  Status status;
  if (!boundary_.has_gate()) {
    if (components_.next >= components_.faces.size()) {
      progress_.finished = true;
    } else {
      // A component starts at the uniform L, as the decoder derives it.
      if (uniform_.edge_length > 0) scale_ = uniform_;
      status = start_component(&work);
      if (work.done && uniform_.edge_length == 0) {
        uniform_ = scale_;
        sizing_.reset(sizing_params_, uniform_.edge_length);
      }
    }
  } else if (fans_.is_hole_gate(surface_, paths_, boundary_, boundary_.gate().a,
                                boundary_.gate().b)) {
    status = hole_face(&work);
  } else {
    status = grow(&work);
  }
  if (work.done) {
    grown_.labels.push_back(work.label);
    grown_.starts.push_back(work.starts_component ? 1 : 0);
    if (fans_.enabled()) {
      if (Status skipped = boundary_.skip_dummy_gates(); !skipped.is_ok()) {
        RetileFailure f;
        f.stage = "hole";
        f.reason = skipped.message();
        status = fail(f);
      }
    }
  }
  if (work.done && status.is_ok()) {
    step_tips_.push_back(work.starts_component || !work.marks_triangloid
                             ? RetileOptions::Avoid::kNoChoice
                         : work.snapped_to >= 0 ? work.snapped_to
                                                : RetileOptions::Avoid::kNewTip);
    sync_sizing();
    ++progress_.steps;
    ++progress_.stats.labels[static_cast<size_t>(grown_.labels.back())];
    if (!boundary_.has_gate() && components_.next >= components_.faces.size())
      progress_.finished = true;
    if (options_.max_triangles > 0 && progress_.steps > options_.max_triangles) {
      status = fail_at_ceiling();
    }
  }
  if (info != nullptr) {
    describe(work, info);
    info->index = index;
  }
  progress_.busy += std::chrono::steady_clock::now() - t0;
  return status;
}

void Growth::describe(const StepWork& work, RetileStep* info) const {
  *info = RetileStep{};
  info->starts_component = work.starts_component;
  info->gate_a = work.gate.a;
  info->gate_b = work.gate.b;
  info->behind = work.gate.behind;
  info->circle_center = work.circle_center;
  info->circle_axis = work.circle_axis;
  info->circle_radius = work.circle_radius;
  for (const Candidate& c : work.candidates) info->candidates.push_back(c.point);
  info->has_sample = work.sample.has_value();
  if (work.sample) info->sample = *work.sample;
  info->snap_radius = work.snap_radius;
  if (!work.done) return;
  info->label = work.label;
  info->face = static_cast<uint32_t>(grown_.labels.size() - 1);
  info->tip = work.tip;
  info->snapped_to = work.snapped_to;
  info->closed_corner = work.closed_corner;
  info->triangloid = work.marks_triangloid ? static_cast<int32_t>(info->face) : -1;
}

Status Growth::fail_at_ceiling() {
  RetileFailure f;
  f.stage = "ceiling";
  f.triangle_ceiling = options_.max_triangles;
  f.ceiling_bytes = options_.ceiling_bytes;
  f.reason = refined_ ? "M' passed " + std::to_string(options_.max_triangles) + " triangles, "
                      : "splitting M's edges longer than 6 L (slivers) passed " +
                            std::to_string(kRefineSplitsPerTriangle * options_.max_triangles) +
                            " splits, " + std::to_string(kRefineSplitsPerTriangle) +
                            " per triangle of a ceiling of " +
                            std::to_string(options_.max_triangles) + ", ";
  f.reason += options_.ceiling_bytes > 0
                  ? "more than the budget of " + std::to_string(options_.ceiling_bytes) +
                        " bytes can hold at the format's smallest bits per triangle"
                  : "the ceiling of a retiling at a given L (--max-triangles)";
  f.reason += "; L is too small for this surface";
  if (boundary_.has_gate()) {
    f.gate_a = boundary_.gate().a;
    f.gate_b = boundary_.gate().b;
  }
  if (!grown_.positions.empty()) f.point = grown_.positions.back();
  progress_.finished = false;
  return fail(f);
}

Status Growth::fail(RetileFailure f) {
  f.step = progress_.steps;
  f.edge_length = options_.edge_length;
  progress_.failure = f;
  return Status(StatusCode::kRetileFailure, f.message());
}

std::vector<uint8_t> Growth::hole_faces() const {
  if (fans_.enabled()) return HoleFans::hole_faces(boundary_);
  return patch_hole_faces(surface_, real_faces_, real_vertices_, patch_of_face_,
                          boundary_.triangles(), grown_.positions.size());
}

RetileStats Growth::stats() const {
  RetileStats stats = progress_.stats;
  stats.steps = progress_.steps;
  stats.plane_paths = tracer_.plane_paths();
  stats.fallback_paths = tracer_.fallback_paths();
  stats.seconds = std::chrono::duration<double>(progress_.busy).count();
  return stats;
}

void Growth::sync_sizing() {
  const std::vector<Triangle>& tris = boundary_.triangles();
  const std::vector<glm::dvec3>& p = grown_.positions;
  for (; sized_faces_ < tris.size(); ++sized_faces_) {
    const Triangle& t = tris[sized_faces_];
    if (boundary_.is_dummy(t[0]) || boundary_.is_dummy(t[1]) || boundary_.is_dummy(t[2])) continue;
    sizing_.add_face(t[0], t[1], t[2], p[t[0]], p[t[1]], p[t[2]]);
  }
}

void Growth::size_gate(const ActiveBoundary::Gate& gate) {
  const double x = sizing_.estimate(gate.a, gate.b, gate.behind);
  if (x >= 0) grown_.estimates.push_back(x);
  scale_ = uniform_;
  gate_quantizer_ = 0;
  if (!sizing_.params().enabled()) return;
  double l = sizing_.gate_length(gate.a, gate.b, gate.behind);
  // From the length before a code moves it, as the decoder can.
  gate_quantizer_ = quantizers_.index_for(l, sizing_.edge_length());
  if (curvature_) {
    // The signalled field: the code towards M's own curvature at the gate's midpoint.
    const double at = curvature_->at((grown_.positions[gate.a] + grown_.positions[gate.b]) / 2.0);
    pending_code_ = at >= 0 ? sizing_.code_for(l, sizing_.target_length(at)) : 0;
    l = sizing_.coded_length(l, pending_code_);
  }
  scale_.edge_length = l;
  scale_.height = SizingField::height_of(l);
  scale_.snap_radius = options_.snap_threshold_rel * l;
}

bool Growth::trace_path(VH a, VH b, std::vector<VH>* out, Rejection* why) {
  if (!tracer_.trace(a, b, out, why)) return false;
  flag_path(surface_, *out, +1);
  return true;
}

// ---------------------------------------------------------------------------------------------
// A gate's numbered steps.

Status Growth::grow(StepWork* work) {
  const ActiveBoundary::Gate gate = boundary_.gate();
  const uint32_t a = gate.a, b = gate.b;
  size_gate(gate);
  const std::vector<glm::dvec3>& p = grown_.positions;
  const GateFrame frame = gate_frame(p[a], p[b], p[gate.behind]);
  const glm::dvec3 gate_point =
      surface_.point(grown_.samples[a]) * 0.5 + surface_.point(grown_.samples[b]) * 0.5;
  work->gate = gate;
  work->circle_center = frame.mid;
  work->circle_axis = frame.e;
  work->circle_radius = scale_.height;
  work->snap_radius = scale_.snap_radius;
  work->candidates = sampler_.circle_candidates(frame.mid, frame.e, paths_.between(a, b));
  Candidate moved, along;
  const Candidate* chosen = choose_sample(frame, work, &moved, &along);
  int32_t inside = -1;
  const bool in_triangloid = chosen != nullptr && sampler_.in_triangloid(*chosen, &inside);
  RetileFailure f;
  f.gate_a = a;
  f.gate_b = b;
  f.point = gate_point;
  if (chosen != nullptr) {
    f.point = chosen->point;
    f.original_face = surface_.original_face(chosen->face);
    work->sample = chosen->point;
  }
  const std::vector<std::pair<double, uint32_t>> near = snap_candidates(chosen, in_triangloid);
  Rejection why{"circle", "the circle misses M on both sides of the gate"};
  if (chosen != nullptr && in_triangloid) {
    // The snaps below overwrite this when one of them gets as far as a check.
    why = {"sample",
           "the sample falls inside another triangle's region and no border vertex "
           "near it closes the gate",
           inside};
  }
  std::vector<uint32_t> tried;
  // 1. Corner closing: a border neighbour whose corner is ready to close, so that its vertex
  //    gets valence 6 (the paper's rule alone leaves about a quarter of the vertices irregular).
  if (options_.close_corners) try_corner_closing(chosen, work, &why, &tried);
  // 2. The paper's snap: the nearest border vertices within the snap radius (any distance when
  //    the sample fell inside a triangloid), nearest first.
  for (size_t k = 0; k < near.size() && k < kMaxSnaps && !work->done; ++k)
    try_snap(near[k].second, work, &why, &tried);
  // 3. A new vertex: the sample's angle, quantized; every later step uses the decoded position.
  if (!work->done && chosen != nullptr && !in_triangloid)
    try_new_vertex(frame, *chosen, work, &why);
  // 4. Last resort where the front closes in a narrow channel: the neighbours on the border
  //    (L, R or E triangles) and other border vertices a little farther away.
  if (!work->done) try_wider_snaps(chosen, gate_point, work, &why, &tried);
  if (!work->done) {
    f.stage = why.stage;
    f.reason = why.reason;
    f.triangloid = why.triangloid >= 0 ? why.triangloid : inside;
    return fail(f);
  }
  return Status::ok();
}

// Of the circle's intersections, the one farther from the tip behind the gate; when that
// triangle is nearly flat (its tip close to the gate's line), the one farther ahead of the gate
// instead. With dummy-vertex holes the sample may then move onto M's boundary (into `moved` or
// `along`). Null when there is none.
const Candidate* Growth::choose_sample(const GateFrame& frame, StepWork* work, Candidate* moved,
                                       Candidate* along) {
  const std::vector<Candidate>& candidates = work->candidates;
  const uint32_t a = work->gate.a, b = work->gate.b;
  const Candidate* chosen = nullptr;
  double best = -std::numeric_limits<double>::infinity();
  const glm::dvec3 to_behind = grown_.positions[work->gate.behind] - frame.mid;
  const bool flat_behind =
      length(to_behind - glm::dot(to_behind, frame.e) * frame.e) < kFlatBehind * scale_.height;
  for (const Candidate& c : candidates) {
    const double d = flat_behind ? glm::dot(c.point - frame.mid, frame.u)
                                 : length(c.point - grown_.positions[work->gate.behind]);
    if (d > best) {
      best = d;
      chosen = &c;
    }
  }
  if (!fans_.enabled()) return chosen;
  // A gate touching M's boundary whose sample fell into a triangloid, while another
  // intersection lies ahead of the gate on free surface: the gate runs along a strip between
  // the front and the boundary (the triangle behind is a sliver), so "farther from the tip
  // behind" picked the wrong side. The free intersection ahead is taken instead.
  int32_t ignored = -1;
  const SurfaceMesh& sm = surface_.mesh();
  if (chosen != nullptr &&
      (sm.is_boundary(grown_.samples[a]) || sm.is_boundary(grown_.samples[b])) &&
      sampler_.in_triangloid(*chosen, &ignored)) {
    double ahead = 0;
    for (const Candidate& c : candidates) {
      const double d = glm::dot(c.point - frame.mid, frame.u);
      if (d > ahead && !sampler_.in_triangloid(c, &ignored)) {
        ahead = d;
        chosen = &c;
      }
    }
  }
  // A sample close to M's boundary moves onto it, so that no strip too thin for a triangle is
  // left between the two.
  if (chosen != nullptr && !chosen->on_boundary &&
      sampler_.nearest_boundary_point(*chosen, kBoundarySnap * scale_.edge_length, moved)) {
    chosen = moved;
  }
  // A gate ending on M's boundary whose sample would stand too near it (the boundary turns
  // across the gate, or there is no sample): the tip goes about L along the boundary.
  if (chosen == nullptr ||
      (chosen->on_boundary && length(chosen->point - frame.mid) < 0.5 * scale_.height)) {
    const double l = scale_.edge_length;
    if (sampler_.along_boundary(grown_.samples[a], true, l, frame.mid, frame.e, along) ||
        sampler_.along_boundary(grown_.samples[b], false, l, frame.mid, frame.e, along)) {
      chosen = along;
    }
  }
  return chosen;
}

// Snap targets: border vertices near the sample, or, with no sample, near the gate.
std::vector<std::pair<double, uint32_t>> Growth::snap_candidates(const Candidate* chosen,
                                                                 bool in_triangloid) {
  const uint32_t a = boundary_.gate().a, b = boundary_.gate().b;
  if (chosen == nullptr) {
    // The circle misses M (the gate bridges a gap or L is too large here): only a snap onto
    // the border can still close this gate.
    Candidate at_gate;
    at_gate.point = surface_.point(grown_.samples[a]);
    at_gate.face = *surface_.mesh().vf_range(grown_.samples[a]).begin();
    return sampler_.border_vertices_near(at_gate, scale_.snap_radius, a, b, kMaxSnaps,
                                         reachable_near(at_gate.point, scale_.snap_radius, a, b));
  }
  // Graph distances along mesh edges overestimate geodesics: search a little farther and
  // judge by the straight distance, so that the effective snap radius is the one asked for.
  // Inside a triangloid the list goes by graph distance and grow() tries its first kMaxSnaps
  // only: the search stops there (settling the whole 3 L disc took most of the retiler's time).
  if (in_triangloid) {
    const double radius = 3 * scale_.edge_length;
    return sampler_.border_vertices_near(*chosen, radius, a, b, kMaxSnaps,
                                         reachable_near(chosen->point, radius, a, b));
  }
  const double radius = 1.5 * scale_.snap_radius;
  std::vector<std::pair<double, uint32_t>> near = sampler_.border_vertices_near(
      *chosen, radius, a, b, SIZE_MAX, reachable_near(chosen->point, radius, a, b));
  std::vector<std::pair<double, uint32_t>> within;
  for (const auto& [d, w] : near) {
    const double straight = length(surface_.point(grown_.samples[w]) - chosen->point);
    if (straight <= scale_.snap_radius) within.emplace_back(straight, w);
  }
  std::sort(within.begin(), within.end());
  return within;
}

const std::vector<glm::dvec3>* Growth::reachable_near(const glm::dvec3& point, double radius,
                                                      uint32_t a, uint32_t b) {
  // Cells of 2 L (the first gate's): a query of up to 3 L looks at 4^3 of them at most.
  if (!grid_.border_points_near(point, radius, a, b, grown_.samples, surface_, boundary_,
                                2 * scale_.edge_length, &reachable_))
    return nullptr;
  return &reachable_;
}

bool Growth::avoided(int64_t tip) const {
  for (const RetileOptions::Avoid& a : options_.avoid) {
    if (a.step == progress_.steps && a.tip == tip) return true;
  }
  return false;
}

// Tries the triangle across the gate with border vertex w as its tip (once per step).
bool Growth::try_snap(uint32_t w, StepWork* work, Rejection* why, std::vector<uint32_t>* tried) {
  if (std::find(tried->begin(), tried->end(), w) != tried->end()) return false;
  tried->push_back(w);
  if (avoided(w)) return false;
  // Through the node next to the gate when w has one there (the last such), else its first.
  const std::vector<uint32_t> nodes = boundary_.nodes_of_vertex(w);
  uint32_t node = nodes.front();
  for (uint32_t n : nodes) {
    if (n == boundary_.left_tip_node() || n == boundary_.right_tip_node()) node = n;
  }
  const ActiveBoundary::Gate& gate = work->gate;
  if (!try_triangle(gate.a, gate.b, Tip::snap(w, node), why, &work->label).is_ok()) return false;
  work->done = true;
  work->tip = w;
  work->snapped_to = w;
  return true;
}

void Growth::try_corner_closing(const Candidate* chosen, StepWork* work, Rejection* why,
                                std::vector<uint32_t>* tried) {
  const ActiveBoundary::Gate& gate = work->gate;
  const uint32_t left = boundary_.node_vertex(boundary_.left_tip_node());
  const uint32_t right = boundary_.node_vertex(boundary_.right_tip_node());
  const glm::dvec3* sample = chosen != nullptr ? &chosen->point : nullptr;
  const std::vector<glm::dvec3>& p = grown_.positions;
  const std::vector<VH>& s = grown_.samples;
  if (corners_.closes_corner(gate.b, gate.a, right, gate.behind, p, s, sample))
    try_snap(right, work, why, tried);
  if (!work->done && corners_.closes_corner(gate.a, gate.b, left, gate.behind, p, s, sample))
    try_snap(left, work, why, tried);
  if (work->done) {
    ++progress_.stats.corner_closings;
    work->closed_corner = true;
  }
}

bool Growth::try_new_vertex(const GateFrame& frame, const Candidate& chosen, StepWork* work,
                            Rejection* why) {
  if (avoided(RetileOptions::Avoid::kNewTip)) return false;
  const AngleQuantizer& quantizer = quantizers_[gate_quantizer_];
  const uint32_t code = quantizer.quantize(tip_angle(frame, chosen.point));
  // A tip on M's boundary stands where the boundary is: quantized height in the bisecting
  // plane and offset along the gate.
  uint32_t height_code = 0;
  int32_t lateral_code = 0;
  const double h = scale_.height;
  if (chosen.on_boundary) {
    const glm::dvec3 x = chosen.point - frame.mid;
    height_code = tip_height_code(h, std::sqrt(glm::dot(x, frame.u) * glm::dot(x, frame.u) +
                                               glm::dot(x, frame.w) * glm::dot(x, frame.w)));
    lateral_code = tip_lateral_code(h, glm::dot(x, frame.e));
  }
  const glm::dvec3 decoded = quantizer.place_tip(frame, tip_height(h, height_code), code) +
                             tip_lateral(h, lateral_code) * frame.e;
  const VH vh = surface_.insert_point(chosen.point, chosen.edge, chosen.face);
  if (surface_.sample_of(vh) >= 0) return false;
  const auto t = static_cast<uint32_t>(grown_.positions.size());
  surface_.set_sample(vh, static_cast<int32_t>(t));
  grown_.samples.push_back(vh);
  grown_.positions.push_back(decoded);
  const ActiveBoundary::Gate& gate = work->gate;
  if (!try_triangle(gate.a, gate.b, Tip::new_vertex(t), why, &work->label).is_ok()) {
    surface_.set_sample(vh, -1);
    grown_.samples.pop_back();
    grown_.positions.pop_back();
    return false;
  }
  work->done = true;
  work->tip = t;
  sizing_.set_vertex_length(t, scale_.edge_length);
  grown_.c_lengths.push_back(scale_.edge_length);
  if (curvature_) grown_.sizing_codes.push_back(static_cast<int8_t>(pending_code_));
  grown_.angle_codes.push_back(code);
  grown_.height_codes.push_back(static_cast<uint8_t>(height_code));
  grown_.lateral_codes.push_back(static_cast<int8_t>(lateral_code));
  return true;
}

void Growth::try_wider_snaps(const Candidate* chosen, const glm::dvec3& gate_point, StepWork* work,
                             Rejection* why, std::vector<uint32_t>* tried) {
  const uint32_t a = work->gate.a, b = work->gate.b;
  Candidate around;
  if (chosen != nullptr) {
    around = *chosen;
  } else {
    around.point = gate_point;
    around.face = *surface_.mesh().vf_range(grown_.samples[a]).begin();
  }
  const double radius = 2 * scale_.edge_length;
  const std::vector<std::pair<double, uint32_t>> wider = sampler_.border_vertices_near(
      around, radius, a, b, SIZE_MAX, reachable_near(around.point, radius, a, b));
  const uint32_t left = boundary_.node_vertex(boundary_.left_tip_node());
  const uint32_t right = boundary_.node_vertex(boundary_.right_tip_node());
  for (const auto& [d, w] : wider) {
    if (!work->done && (w == left || w == right)) try_snap(w, work, why, tried);
  }
  for (size_t k = 0; k < wider.size() && k < 8 && !work->done; ++k)
    try_snap(wider[k].second, work, why, tried);
}

// ---------------------------------------------------------------------------------------------
// One attempted triangle.

Status Growth::try_triangle(uint32_t a, uint32_t b, const Tip& tip, Rejection* why, Clers* label) {
  const bool left_glued = !tip.is_new && tip.node == boundary_.left_tip_node();
  const bool right_glued = !tip.is_new && tip.node == boundary_.right_tip_node();
  const uint32_t t = tip.vertex;
  if (!tip.is_new && t == boundary_.gate().behind) {
    // The triangle behind the gate, turned over: a component of two faces.
    why->stage = "snap";
    why->reason = "the snap would repeat the triangle behind the gate (L is too large)";
    return Status(StatusCode::kRetileFailure, why->reason);
  }
  if ((!left_glued && paths_.has(a, t)) || (!right_glued && paths_.has(t, b))) {
    why->stage = "snap";
    why->reason = "the snap would repeat an edge of M' (non-manifold)";
    return Status(StatusCode::kRetileFailure, why->reason);
  }
  // The two sides' paths: the border's own where the tip's edge is already there (glued).
  std::vector<VH> left, right;
  std::vector<std::vector<VH>*> added;
  if (left_glued) {
    left = paths_.between(a, t);
  } else {
    if (!trace_path(grown_.samples[a], grown_.samples[t], &left, why))
      return Status(StatusCode::kRetileFailure, why->reason);
    added.push_back(&left);
  }
  if (right_glued) {
    right = paths_.between(t, b);
  } else {
    if (!trace_path(grown_.samples[t], grown_.samples[b], &right, why)) {
      for (auto* path : added) flag_path(surface_, *path, -1);
      return Status(StatusCode::kRetileFailure, why->reason);
    }
    added.push_back(&right);
  }
  // The loop b -> a -> tip -> b, counter-clockwise around the triangloid.
  std::vector<VH> loop = paths_.between(b, a);
  loop.pop_back();
  loop.insert(loop.end(), left.begin(), left.end() - 1);
  loop.insert(loop.end(), right.begin(), right.end() - 1);
  const auto id = static_cast<int32_t>(boundary_.triangles().size());
  if (!mark_triangloid(surface_, scratch_, loop, id, triangloid_area_limit(), why)) {
    for (auto* path : added) flag_path(surface_, *path, -1);
    return Status(StatusCode::kRetileFailure, why->reason);
  }
  if (!left_glued) paths_.store(a, t, left);
  if (!right_glued) paths_.store(t, b, right);
  // Record the step in the clers stream and the active boundary.
  if (tip.is_new) {
    boundary_.apply_c(t);
    *label = Clers::kC;
    grown_.clers.symbols.push_back(*label);
    return Status::ok();
  }
  return record_tip(tip.node, left_glued, right_glued, label);
}

Status Growth::record_tip(uint32_t tip_node, bool left_glued, bool right_glued, Clers* label) {
  Result<ActiveBoundary::Location> where = boundary_.locate(tip_node);
  const bool merge = where.is_ok() && !where->on_current_loop && !left_glued && !right_glued;
  MergeInfo info;
  if (merge) {
    info.depth = where->depth;
    info.offset = where->offset;
    info.length = boundary_.loop_length_from(boundary_.stacked_gate_node(where->depth));
  }
  Result<uint32_t> applied = boundary_.apply_tip_node(tip_node, label);
  if (!applied.is_ok()) return Status(StatusCode::kInternal, applied.status().message());
  if (*label == Clers::kS) grown_.clers.s_offsets.push_back(where->offset);
  if (*label == Clers::kM) grown_.clers.merges.push_back(info);
  grown_.clers.symbols.push_back(*label);
  return Status::ok();
}

}  // namespace sww::retiling
