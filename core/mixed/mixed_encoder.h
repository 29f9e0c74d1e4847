// Encoding at a byte budget with the representation that suits each component: retiled
// (SwingWrapper, codec/rate_control.h) or simplified and coded losslessly
// (simplify/encode_simplified.h).
//
// Retiling wins on smooth, densely sampled surfaces; decimation wins where few anisotropic
// triangles describe the shape exactly (flat faces, creases: CAD parts), at high rates, and
// wherever near-equilateral triangles of edge L cannot wrap a part thinner than L. So the
// encoder does not bet a model on one of them:
//   - the mesh is split into parts: each component whose area is at least kOwnPartAreaShare of
//     the whole is a part of its own (the largest kMaxParts - 1 of them), the rest one part;
//   - a mesh of one part is encoded both ways at the budget, each candidate decoded and
//     measured (symmetric L2 against the input), and the file is the better one as it is (a
//     SwingWrapper or a lossless file, no parts table). A retiling that misses the budget (its
//     L cannot get large enough) is no candidate;
//   - a mesh of several parts splits the budget between them by equal rate-distortion slope:
//     each part's error E_p(b) = area_p * rms_p(b)^2 at b bytes is modelled per mode by a power
//     law through two probe encodes (at 0.6 and 1.6 times its share by area), the lower of the
//     two modes taken at every b, and the budgets are those that minimise the summed E at the
//     total (bisection on the slope). Each part is then encoded both ways at its budget and the
//     better kept; the file holds the parts in a table (codec/parts_codec.h). The whole mesh
//     simplified as one part is measured against that file (one error order across the
//     components, one header for all: it wins where the parts are many and small), and the
//     lower L2 is the file; it is the file too where the parts do not fit.
// Work: one part costs one retiling search and one simplification search; n parts cost 4 n
// probes, 2 n final encodes and one simplification search of the whole. Everything is
// deterministic: the same file for any thread count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "codec/rate_control.h"
#include "common/status.h"
#include "mesh/indexed_mesh.h"
#include "simplify/encode_simplified.h"

namespace sww {

enum class EncodeMode : uint8_t { kAuto = 0, kRetile = 1, kSimplify = 2 };

// "auto", "retile", "simplify".
const char* encode_mode_name(EncodeMode mode);
// The mode of a name above; nullopt for any other.
std::optional<EncodeMode> encode_mode_from_name(const std::string& name);

// A component whose area is at least this share of the mesh's is a part of its own.
constexpr double kOwnPartAreaShare = 0.01;

struct MixedEncodeSettings {
  EncodeMode mode = EncodeMode::kAuto;
  SwingWrapperEncodeSettings retile;  // as encode_to_size() takes them
  TargetSizeOptions size;             // target_bytes (the whole file), tolerance, threads
  SimplifiedSizeOptions simplify;
};

// One way of coding a part, as encoded, decoded and measured.
struct ModeCandidate {
  bool tried = false;
  bool ok = false;  // encoded within the budget
  std::string failure;
  size_t bytes = 0;  // the part's file (a single-mode .swg)
  size_t triangles = 0;
  double l2_pct = 0;  // symmetric, in % of the part's bounding-box diagonal
  double rms = 0;     // the same in mesh units
  double seconds = 0;
};

struct PartReport {
  size_t components = 0;
  size_t input_triangles = 0;
  double area = 0;
  size_t budget_bytes = 0;  // the part's file budget
  EncodeMode chosen = EncodeMode::kRetile;
  ModeCandidate retile, simplify;
  std::string reason;  // why `chosen` won
};

struct MixedEncoding {
  std::vector<uint8_t> file;
  IndexedMesh decoded;  // decode_swg(file)
  std::vector<PartReport> parts;
  // The retiling search of a one-part mesh (for its trials and statistics), and the
  // simplification of the whole mesh: a one-part mesh's candidate, or the whole simplified as
  // one part beside the parts of several (the file when it won).
  std::optional<TargetSizeResult> retiling;
  std::optional<SimplifiedEncoding> simplified;
};

// Encodes `mesh` (a manifold mesh as load_mesh gives) at settings.size.target_bytes with
// settings.mode: kRetile is encode_to_size() on the whole mesh (its closest file, even when it
// misses the target, not measured), kSimplify encode_simplified_to_size() on it, kAuto as the
// header says. Fails as those do when no candidate fits (a budget too small for the mesh);
// kInvalidArgument for a zero target; kCancelled when `cancelled` says so. `progress` sees the
// retiling trials of a one-part mesh as encode_to_size() reports them.
// With kRetile, when the whole mesh fits losslessly (whole_mesh_fits_losslessly()), the file
// is kSimplify's, which is then the whole mesh: no retiling is a better file than the input.
Result<MixedEncoding> encode_mixed(
    const IndexedMesh& mesh, const MixedEncodeSettings& settings,
    const std::function<void(const SwingWrapperTrial&)>& progress = {},
    const std::function<bool()>& cancelled = {});

// Whether the whole of `mesh` fits in `bytes` as a lossless file at 16 bits (more where 16
// would make faces of no area; codec/lossless_grid.h), with the compact grid: one encode.
bool whole_mesh_fits_losslessly(const IndexedMesh& mesh, size_t bytes);

// The parts of `mesh` (see the header), each as its own mesh with its vertices renumbered, in
// the order of their first face. Exposed for tests and the viewer.
std::vector<IndexedMesh> split_into_parts(const IndexedMesh& mesh,
                                          std::vector<size_t>* components_per_part = nullptr);

// The budgets of parts modelled by `probes` (per part, per mode, (bytes, error) points with
// error = area x rms^2) that minimise the summed error at `total_bytes`: each part's budget
// where the slope of its lower envelope equals a common lambda. Exposed for tests.
struct RateProbe {
  size_t bytes = 0;
  double error = 0;
};
struct ModeModel {
  std::vector<RateProbe> points;  // measured points, any order; none: the mode is unusable
  size_t min_bytes = 0;           // the mode is unusable below this (it failed there)
};
struct PartModel {
  ModeModel retile, simplify;
  size_t min_bytes = 0;  // no budget below this
};
std::vector<size_t> split_budget(const std::vector<PartModel>& parts, size_t total_bytes);
// The modelled error of `part` at `bytes` (the lower envelope), infinity where neither mode
// has a point.
double modelled_error(const PartModel& part, size_t bytes);

}  // namespace sww
