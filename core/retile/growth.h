// The growth of M': the retiler's step state machine (see retiler.h for the method).
//
// One step adds one triangle at the active border's gate, in the Edgebreaker decoder's order:
//
//   start_component    no gate left: the first triangle of the next component (three new
//                      vertices: the seed, where the sphere of radius L meets M, and the circle)
//   hole_face          a gate along one of M's holes (dummy-vertex holes): the triangle to the
//                      hole's dummy vertex, which stands for no part of M
//   grow               any other gate, in numbered steps:
//                        choose_sample       the circle's candidates and the one taken
//                        snap_candidates     border vertices near it
//                        1. corner closing   (RetileOptions::close_corners)
//                        2. the paper's snap the nearest border vertices within the snap radius
//                        3. a new vertex     C, from the sample's quantized dihedral angle
//                        4. a wider search   where the front closes in a narrow channel
//
// Every attempt goes through try_triangle(): the triangle's missing paths (paths.h) and its
// triangloid (triangloids.h); a rejected attempt leaves M as it was but for edge splits. What a
// step decided is kept in a StepWork and told to observers by describe() alone.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "edgebreaker/active_boundary.h"
#include "edgebreaker/clers_traversal.h"
#include "geometry/dihedral.h"
#include "geometry/sizing.h"
#include "retile/components.h"
#include "retile/corner_closing.h"
#include "retile/hole_fans.h"
#include "retile/paths.h"
#include "retile/retiler.h"
#include "retile/sample_grid.h"
#include "retile/sampling.h"
#include "retile/search_scratch.h"
#include "retile/surface.h"
#include "retile/surface_curvature.h"

namespace sww::retiling {

// M' as grown so far: what the stream carries and the decoder rebuilds.
struct GrownMesh {
  std::vector<glm::dvec3> positions;  // decoded positions of M' vertices
  std::vector<VH> samples;            // their samples on M (invalid for a hole's dummy)
  std::vector<Clers> labels;          // per face
  std::vector<uint8_t> starts;        // per face: 1 for a component's first
  ClersString clers;
  std::vector<uint32_t> angle_codes;  // per C vertex
  std::vector<uint8_t> height_codes;  // per C vertex, aligned with angle_codes
  std::vector<int8_t> lateral_codes;
  std::vector<std::array<glm::dvec3, 3>> first_vertices;  // per component, as decoded
  std::vector<double> c_lengths;     // per C vertex (not dummies): the L_g it was placed with
  std::vector<int8_t> sizing_codes;  // per C vertex, with a signalled field: its code -1..1
  // Per gate grown (not a component's first face, not a hole's): the sizing field's curvature
  // estimate (κ L)², where it had one; retile() centres the field on their median.
  std::vector<double> estimates;
};

// The tip of an attempted triangle: a new vertex of M', or a snap onto a border vertex through
// one of its nodes on the active border.
struct Tip {
  uint32_t vertex = 0;
  uint32_t node = 0;  // snaps only
  bool is_new = false;

  static Tip new_vertex(uint32_t v) { return {v, 0, true}; }
  static Tip snap(uint32_t v, uint32_t node) { return {v, node, false}; }
};

// What one step worked with and decided, for describe().
struct StepWork {
  ActiveBoundary::Gate gate;
  bool starts_component = false;
  glm::dvec3 circle_center{0.0}, circle_axis{0.0};
  double circle_radius = 0;
  std::vector<Candidate> candidates;
  std::optional<glm::dvec3> sample;
  double snap_radius = 0;
  bool done = false;  // the triangle was added
  Clers label = Clers::kC;
  uint32_t tip = 0;
  int64_t snapped_to = -1;
  bool closed_corner = false;
  bool marks_triangloid = true;  // false for a hole's triangle
};

// Where the run stands.
struct Progress {
  size_t steps = 0;
  bool finished = false;
  std::optional<RetileFailure> failure;
  RetileStats stats;
  std::chrono::steady_clock::duration busy{};
};

class Growth {
 public:
  // `surface_mesh` is M, with its holes closed by patches unless `fans`; its first
  // `real_faces` faces and `real_vertices` vertices are M's own. `table`: M's corner table
  // (for the hole loops with `fans`).
  Growth(const IndexedMesh& surface_mesh, size_t real_faces, size_t real_vertices,
         const RetileOptions& options, bool fans, const CornerTable& table,
         std::vector<uint32_t> patch_of_face);

  // Adds one triangle (see Retiler::step).
  Status step(RetileStep* info);

  const Progress& progress() const { return progress_; }
  const GrownMesh& grown() const { return grown_; }
  const std::vector<int64_t>& step_tips() const { return step_tips_; }
  const ActiveBoundary& boundary() const { return boundary_; }
  const Surface& surface() const { return surface_; }
  const EdgePaths& paths() const { return paths_; }
  // The uniform L (the first component's); grow() works with the gate's L_g in scale_.
  const Scale& scale() const { return uniform_; }
  const SizingParams& sizing() const { return sizing_.params(); }
  const RetileOptions& options() const { return options_; }
  size_t real_faces() const { return real_faces_; }
  // Per face of M' so far: 1 where it closes a hole of M.
  std::vector<uint8_t> hole_faces() const;
  // The run's statistics (steps, labels, paths, time).
  RetileStats stats() const;

 private:
  Status start_component(StepWork* work);  // components.cpp
  Status hole_face(StepWork* work);        // hole_fans.cpp
  Status grow(StepWork* work);
  // The gate's L_g into scale_ (the uniform L when the field is off), as the decoder derives it.
  void size_gate(const ActiveBoundary::Gate& gate);
  // Feeds the faces committed since the last call to the sizing field, in order.
  void sync_sizing();

  // grow's steps.
  const Candidate* choose_sample(const GateFrame& frame, StepWork* work, Candidate* moved,
                                 Candidate* along);
  std::vector<std::pair<double, uint32_t>> snap_candidates(const Candidate* chosen,
                                                           bool in_triangloid);
  // The sample points of the border vertices within `radius` of `point` (but a and b), for the
  // snap searches; null when the grid cannot tell (the search then goes without).
  const std::vector<glm::dvec3>* reachable_near(const glm::dvec3& point, double radius, uint32_t a,
                                                uint32_t b);
  bool try_snap(uint32_t w, StepWork* work, Rejection* why, std::vector<uint32_t>* tried);
  void try_corner_closing(const Candidate* chosen, StepWork* work, Rejection* why,
                          std::vector<uint32_t>* tried);
  bool try_new_vertex(const GateFrame& frame, const Candidate& chosen, StepWork* work,
                      Rejection* why);
  void try_wider_snaps(const Candidate* chosen, const glm::dvec3& gate_point, StepWork* work,
                       Rejection* why, std::vector<uint32_t>* tried);

  // Builds the triangle (b, a, tip) across the gate: its missing paths and its triangloid, then
  // records its symbol.
  Status try_triangle(uint32_t a, uint32_t b, const Tip& tip, Rejection* why, Clers* label);
  // Applies a snap onto the border node `tip_node` and records its symbol's data.
  Status record_tip(uint32_t tip_node, bool left_glued, bool right_glued, Clers* label);
  // A committed, flagged path between two samples.
  bool trace_path(VH a, VH b, std::vector<VH>* out, Rejection* why);
  double triangloid_area_limit() const { return 8 * scale_.edge_length * scale_.edge_length; }

  // Tells observers what the step did: the one place that fills a RetileStep.
  void describe(const StepWork& work, RetileStep* info) const;
  Status fail(RetileFailure f);
  // Stops the run where M' passed options_.max_triangles.
  Status fail_at_ceiling();

  RetileOptions options_;
  bool refined_ = true;   // M's long edges all split (within the ceiling's splits)
  size_t real_faces_;     // faces of M; the others close its holes
  size_t real_vertices_;  // vertices of M; the others are the patches' own
  Surface surface_;
  // The signalled sizing field: M's curvature at scale L, and the code of the current gate.
  std::unique_ptr<SurfaceCurvature> curvature_;
  int pending_code_ = 0;
  SearchScratch scratch_;
  Scale scale_;    // the current gate's lengths, read by the pieces
  Scale uniform_;  // the uniform L, once the first component has fixed it
  SizingParams sizing_params_;
  SizingField sizing_;
  size_t sized_faces_ = 0;
  GateQuantizers quantizers_;
  int gate_quantizer_ = 0;  // the current gate's, in quantizers_ (size_gate())
  ActiveBoundary boundary_;
  EdgePaths paths_;
  PathTracer tracer_;
  Sampler sampler_;
  SampleGrid grid_;
  std::vector<glm::dvec3> reachable_;  // reachable_near()'s answer
  CornerCloser corners_;
  HoleFans fans_;
  std::vector<uint32_t> patch_of_face_;  // per virtual face (index - real_faces): its hole
  Components components_;
  GrownMesh grown_;
  Progress progress_;
  std::vector<int64_t> step_tips_;  // see Retiler::step_tips()
  // Whether options_.avoid forbids `tip` (a border vertex or Avoid::kNewTip) at this step.
  bool avoided(int64_t tip) const;
};

}  // namespace sww::retiling
