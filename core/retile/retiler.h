// The SwingWrapper retiler: triangloid partition of M, clers labels and dihedral angles.
//
// Based on M. Attene, B. Falcidieno, M. Spagnuolo and J. Rossignac, "SwingWrapper: retiling
// triangle meshes for better Edgebreaker compression" (ACM TOG 2003), sections 3.1 to 3.4.
//
// The retiler grows the new mesh M' in exactly the order in which the Edgebreaker decoder
// rebuilds it (edgebreaker/active_boundary.h). At each gate AB it intersects the original
// surface M with the circle of radius L·√3/2 around AB's midpoint in AB's bisecting plane, takes
// the intersection farther from the tip behind the gate, and either snaps it to a nearby vertex
// of the active border (labels L, R, E, S, or M where a handle closes) or makes it a new vertex
// (C) whose position is fixed by one quantized dihedral angle. Before the paper's snap, a border
// vertex at an end of the gate may get the triangle that closes its corner when that leaves it
// with valence 6 (RetileOptions::close_corners); the clers string records the choice, so the
// decoder is the same either way. Every C vertex is placed from the decoded (quantized)
// positions, never the exact ones, so that the decoder rebuilds M' bit for bit. The region of
// M that a new triangle stands for (its triangloid) is bounded by approximate geodesics on M,
// committed to M by edge splits, and must be a disk that touches no other triangloid.
//
// The retiler is a state machine: step() adds one triangle and says what happened, for the
// viewer's step-through; retile() runs it to the end.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/invalid_index.h"
#include "common/status.h"
#include "edgebreaker/clers.h"
#include "geometry/sizing.h"
#include "mesh/indexed_mesh.h"

namespace sww {

namespace retiling {
class Growth;
}
class TriangleBvh;  // metrics/triangle_bvh.h

// How the boundary loops (holes) of M are retiled.
enum class HoleMode : uint8_t {
  // Edgebreaker's dummy vertices: the growth stops at M's boundary, whose arcs become edges of
  // M'; the gates along a hole get one virtual triangle each, all sharing the hole's dummy
  // vertex (no geometry). Falls back to kPatches when every attempt fails.
  kAuto,
  kDummyFans,  // the same, without the fallback
  // Each hole is first closed by a patch of virtual faces that is retiled like M; the new
  // triangles that stand mostly for the patch are flagged as holes.
  kPatches,
};

struct RetileOptions {
  double edge_length = 0;                // L, in model units (> 0)
  double snap_threshold_rel = 0.5;       // snap radius as a fraction of L (the paper's 0.5)
  int angle_bits = 8;                    // k: dihedral angles are quantized to 2^k steps
  uint32_t seed_vertex = kInvalidIndex;  // p1 of the first component; default: vertex 0
  int path_iterations = 10;              // shortening passes over each bounding path
  // retile() only: when a run fails, start again from other seed vertices, up to this many
  // runs in all (the same L; the decoder never needs to know the seed).
  int attempts = 4;
  HoleMode holes = HoleMode::kAuto;
  // Corner closing: before the paper's snap, close a border vertex's corner with one triangle
  // when that leaves it with 6 triangles (or stops it above 6) and the corner is flat and
  // narrow enough. Raises the share of valence-6 vertices from about 76 % to 86 % at the same
  // or lower error per triangle; false keeps the paper's rule alone. The decoder does not care.
  bool close_corners = true;
  // The adaptive edge length (geometry/sizing.h): strength 0 keeps L uniform (the paper's).
  // With a strength, each C triangle's L_g follows the decoded curvature, h ∝ κ^(-1/3), graded
  // and clamped to adapt.range around L; the decoder derives the same field from the header's
  // parameters. retile() picks adapt.reference_curvature when it is 0 (the median estimate of
  // a uniform run at the same L, which costs that run); Retiler::create needs it set.
  SizingOptions adapt;
  // Retiler::run() (and so retile()) calls this every `progress_steps` triangles with the
  // triangles grown so far in the run, on the thread running it; it must not touch the
  // retiler. Returning false stops the run with kCancelled (retile() then tries no other seed);
  // true has no effect on the result.
  std::function<bool(size_t triangles)> on_progress;
  size_t progress_steps = 1000;
  // Choices a run must not make: at step `step`, no snap onto border vertex `tip`, or no new
  // vertex when `tip` is kNewTip. retile() fills this when it repairs a failed run (see
  // retile()); a run without it follows the rules alone. The decoder does not care.
  struct Avoid {
    static constexpr int64_t kNewTip = -1;
    static constexpr int64_t kNoChoice = -2;  // Retiler::step_tips() of a step with no choice
    size_t step = 0;
    int64_t tip = kNewTip;
  };
  std::vector<Avoid> avoid;
  // The triangle ceiling: a run whose M' passes this many triangles stops with a failure at
  // stage "ceiling" (RetileFailure::triangle_ceiling), and retile() tries no other seed, nor
  // patches: a finer M' is what the L asks for, whatever the seed. 0: no ceiling. The size
  // search sets it from the byte budget (max_triangles_for_bytes() in
  // codec/swingwrapper_codec.h), the CLI's --length and --triangles to kDefaultMaxTriangles.
  size_t max_triangles = 0;
  // The byte budget the ceiling stands for, named in the report (0: a ceiling of its own).
  size_t ceiling_bytes = 0;
};

// The ceiling of a retiling made at a given L rather than for a byte budget (the CLI's
// --length and --triangles; --max-triangles overrides it): 2^23 triangles, about 3 GB of
// retiler state and minutes of work on this machine's cores.
constexpr size_t kDefaultMaxTriangles = size_t{1} << 23;

// Why and where retiling stopped.
struct RetileFailure {
  std::string stage;                       // "start", "circle", "snap", "path", "triangloid"
  std::string reason;                      // e.g. "the circle misses M on both sides of the gate"
  size_t step = 0;                         // the step (triangle) being built
  glm::dvec3 point{0.0};                   // a point on M near the problem
  uint32_t original_face = kInvalidIndex;  // the input face holding `point`
  uint32_t gate_a = kInvalidIndex, gate_b = kInvalidIndex;  // retiled vertices of the gate
  int32_t triangloid = -1;  // the triangloid it ran into, when there is one
  // Stage "ceiling": the RetileOptions::max_triangles M' passed, and the byte budget it was
  // derived from (0 when none); 0 and 0 for every other stage.
  size_t triangle_ceiling = 0;
  size_t ceiling_bytes = 0;
  double edge_length = 0;  // the run's L (RetileOptions::edge_length)
  // The local thickness of M at `point` (metrics/thickness.h: the median ray length across the
  // part), which the circle of radius L·√3/2 crosses where it is less; +infinity when unknown.
  // retile() and find_largest_length() measure it; a Retiler run alone leaves it unknown
  // (measure_failure_thickness() fills it).
  double thickness = std::numeric_limits<double>::infinity();
  // One line: stage, step and reason, gate, face and point, triangloid, and where the thickness
  // is known "; the part is 0.04 thick here, L = 0.24".
  std::string message() const;
};

// Fills failure->thickness: the thickness of `mesh` (the mesh that was retiled) at
// failure->point, on failure->original_face or else on the face of `mesh` nearest the point.
// `bvh` is TriangleBvh::build(mesh) when the caller has it; without it one is built for the
// call (O(n log n)). Leaves it unknown when the mesh has no triangles.
void measure_failure_thickness(const IndexedMesh& mesh, RetileFailure* failure,
                               const TriangleBvh* bvh = nullptr);

// What one step did, for the viewer and the tests.
struct RetileStep {
  size_t index = 0;
  Clers label = Clers::kC;
  bool starts_component = false;  // the first triangle of a component (three new vertices)
  uint32_t face = 0;              // the new triangle of M'
  uint32_t gate_a = 0, gate_b = 0, behind = 0;  // retiled vertices
  glm::dvec3 circle_center{0.0}, circle_axis{0.0};
  double circle_radius = 0;
  std::vector<glm::dvec3> candidates;  // where the circle meets M
  bool has_sample = false;
  glm::dvec3 sample{0.0};  // the chosen candidate (on M)
  double snap_radius = 0;
  int64_t snapped_to = -1;     // the border vertex the sample snapped to, or -1
  bool closed_corner = false;  // the snap came from corner closing, not the paper's rule
  uint32_t tip = 0;            // the tip's retiled vertex
  int32_t triangloid = -1;     // the triangloid marked (= face)
};

struct RetileStats {
  size_t steps = 0;
  std::array<size_t, kNumClersSymbols> labels{};
  size_t plane_paths = 0, fallback_paths = 0;
  size_t corner_closings = 0;    // snaps made by RetileOptions::close_corners
  double valence6_fraction = 0;  // interior vertices of M' with six neighbours
  double seconds = 0;
};

// Everything the SwingWrapper stream needs, and the partition for display.
struct RetileResult {
  IndexedMesh mesh;                       // M' with decoded positions, faces in traversal order
  std::vector<Clers> face_labels;         // per face of M' (a component's first face: kC)
  std::vector<uint8_t> starts_component;  // per face of M': 1 for a component's first face
  ClersString clers;                      // the stream's string, merges and S offsets
  std::vector<uint32_t> angle_codes;      // per C vertex in order, the k-bit dihedral angle
  // Per C vertex in order: its tip_height() and tip_lateral() codes (0 and 0: L·√3/2 in the
  // bisecting plane; others only for tips on M's boundary with dummy-vertex holes). Empty when
  // every code is 0.
  std::vector<uint8_t> height_codes;
  std::vector<int8_t> lateral_codes;
  std::vector<std::array<glm::dvec3, 3>> first_vertices;  // per component, as decoded
  double edge_length = 0;                                 // L as the decoder derives it
  // Per face of `mesh`: 1 where the triangle closes a hole of M (its triangloid lies mostly on
  // the virtual faces that close M's boundary loops). Empty or all 0 for a closed M. The
  // stream keeps these faces so that the traversal stays closed; without_holes() drops them.
  std::vector<uint8_t> hole_faces;
  // Per vertex of `mesh`: 1 for a hole's dummy vertex (HoleMode::kDummyFans; it has no
  // geometry and sits at the midpoint of the gate that created it). Empty when there is none.
  std::vector<uint8_t> dummy_vertices;
  IndexedMesh partition;               // M split along the triangloid boundaries
  std::vector<int32_t> partition_ids;  // per face of `partition`: its triangloid (face of M')
  RetileStats stats;
  // The sizing field's parameters as the stream carries them (strength 0: uniform), the
  // reference curvature they were made from, and per C vertex (not dummies) in order its L_g.
  SizingParams sizing;
  double reference_curvature = 0;
  std::vector<double> c_lengths;
  // With a signalled field (SizingSignal::kCodes): each C vertex's code -1..1, as c_lengths.
  std::vector<int8_t> sizing_codes;
  // Per gate grown: the field's curvature estimate (κ L)² where it had one (see sizing.h).
  std::vector<double> sizing_estimates;
  // The run that made it: its seed vertex and the choices it avoided (retile()'s repairs). A
  // Retiler created with these and the same options replays it step by step.
  uint32_t seed_vertex = kInvalidIndex;
  std::vector<RetileOptions::Avoid> avoided;
};

// The retiling so far, as an observer (the viewer's step-through) sees it: filled in one place,
// Retiler::snapshot(), and owned by the caller.
struct RetileSnapshot {
  IndexedMesh mesh;                    // M' so far, with decoded positions
  std::vector<Clers> labels;           // per face of `mesh`
  std::vector<uint8_t> hole_faces;     // per face of `mesh`: 1 where it closes a hole of M
  IndexedMesh partition;               // M split along the committed paths (hole patches left out)
  std::vector<int32_t> partition_ids;  // per face of `partition`; -1: none yet
  std::vector<std::vector<glm::dvec3>> paths;  // one polyline on M per edge of M'
  std::optional<RetileFailure> failure;        // why it stopped, when it did
  size_t steps = 0;
  bool finished = false;
};

class Retiler {
 public:
  // Prepares to retile a manifold, oriented mesh (see load_mesh); boundary loops become holes
  // of M' again (options.holes; kAuto is kDummyFans here, the fallback is retile()'s).
  // kInvalidArgument for bad options, kInvalidMesh for a non-manifold or non-finite mesh.
  static Result<std::unique_ptr<Retiler>> create(const IndexedMesh& mesh,
                                                 const RetileOptions& options);
  ~Retiler();

  // Adds one triangle. kRetileFailure when retiling cannot go on (failure() says why); kOk with
  // finished() once every component is retiled.
  Status step(RetileStep* info = nullptr);
  // Runs until finished or failed, or until options.on_progress returns false (kCancelled).
  Status run();
  bool finished() const;
  const RetileFailure* failure() const;
  size_t steps_taken() const;

  // M' so far, with decoded positions, and the label of each of its faces.
  const std::vector<glm::dvec3>& positions() const;
  const std::vector<Triangle>& triangles() const;
  const std::vector<Clers>& face_labels() const;
  // Per step so far: the border vertex it snapped onto, RetileOptions::Avoid::kNewTip for a new
  // vertex, or Avoid::kNoChoice for a step with none (a component's first triangle, a hole's).
  const std::vector<int64_t>& step_tips() const;
  // Per face so far: 1 where it closes a hole of M (see RetileResult::hole_faces).
  std::vector<uint8_t> hole_faces() const;
  // The partition so far: M split along the committed paths, triangloid per face (-1: none yet).
  IndexedMesh partition_mesh() const;
  std::vector<int32_t> partition_ids() const;
  // The bounding paths on M, one polyline per edge of M'.
  std::vector<std::vector<glm::dvec3>> paths() const;

  // Everything above in one struct (copies; costs about as much as the accessors together).
  RetileSnapshot snapshot() const;

  // The finished result (only after finished()).
  Result<RetileResult> result() const;

 private:
  Retiler();
  std::unique_ptr<retiling::Growth> growth_;
};

// M' as delivered: `result.mesh` without its hole faces and the vertices only they used
// (the others keep their order, as the decoder delivers them).
IndexedMesh without_holes(const RetileResult& result);

// The L at which about `triangles` equilateral triangles cover the area of `mesh` (they tile
// area A with A / (L^2 sqrt(3) / 4) of them); the retiler makes somewhat fewer or more.
double edge_length_for_triangles(const IndexedMesh& mesh, double triangles);

// Runs the retiler to the end, retrying from other seeds (options.attempts) when a run fails,
// then, with HoleMode::kAuto on a mesh with holes, with patches; the failure reported is the
// first run's, with M's thickness at its point measured (one BVH of M, built on failure).
// `failure`, when given, receives it.
Result<RetileResult> retile(const IndexedMesh& mesh, const RetileOptions& options,
                            RetileFailure* failure = nullptr);

// The automatic mode: the largest L (within a few percent) at which `mesh` retiles, by
// doubling options.edge_length while retiling succeeds and bisecting between the last success
// and the first failure, `runs` retilings in all. kRetileFailure when no L down to
// options.edge_length / 1024, nor down to the L of kLargestSearchTriangles triangles (or 16
// times the input's, when more), works: the message names the finest L tried.
constexpr double kLargestSearchTriangles = 1 << 20;
struct LargestLength {
  double edge_length = 0;    // the largest L that worked
  double failed_length = 0;  // the smallest L found to fail (0 when none did)
  RetileResult result;       // the retiling at edge_length
  RetileFailure failure;     // why failed_length failed
  int runs = 0;
};
// `failure`, when given, receives the last failure's report (also when no L works). The
// failures' thicknesses are measured on one BVH of M, built at the first failure.
Result<LargestLength> find_largest_length(const IndexedMesh& mesh, const RetileOptions& options,
                                          int runs = 12, RetileFailure* failure = nullptr);

// The seed vertex of attempt `attempt` (0 = options.seed_vertex or vertex 0), spread over the
// vertex numbering so that retries start far from each other.
uint32_t attempt_seed(const IndexedMesh& mesh, const RetileOptions& options, int attempt);

}  // namespace sww
