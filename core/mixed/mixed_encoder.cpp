// Per-part choice between retiling and simplification at a byte budget (see mixed_encoder.h).
#include "mixed/mixed_encoder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <thread>
#include <utility>

#include "codec/lossless_codec.h"
#include "codec/parts_codec.h"
#include "codec/stream_decoder.h"
#include "mesh/mesh_measures.h"
#include "metrics/surface_distance.h"

namespace sww {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Probe budgets around a part's share by area, and the error's exponent assumed where a mode
// has one point only (rms about proportional to 1 / bytes).
constexpr double kProbeLow = 0.6, kProbeHigh = 1.6;
constexpr double kDefaultErrorExponent = 2.0;
// A mode's model is not trusted below this fraction of its smallest measured budget.
constexpr double kExtrapolateDown = 0.5;
// Errors are floored here (a candidate can be exact: a cube simplified to its 12 triangles).
constexpr double kErrorFloor = 1e-300;
// The smallest part payload worth a budget.
constexpr size_t kMinPartBytes = 48;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Decodes `file` and measures it against `reference` into `c`.
Status measure_candidate(const IndexedMesh& reference, const std::vector<uint8_t>& file,
                         const MeasureOptions& measure, ModeCandidate& c, IndexedMesh* decoded) {
  Result<IndexedMesh> mesh = decode_swg(file);
  if (!mesh.is_ok()) return mesh.status().with_context("decoding the candidate");
  Result<SurfaceDistance> d = measure_surface_distance(reference, *mesh, measure);
  if (!d.is_ok()) return d.status().with_context("measuring the candidate");
  c.l2_pct = d->symmetric.rms_pct;
  c.rms = d->symmetric.rms;
  c.triangles = mesh->triangles.size();
  if (decoded != nullptr) *decoded = std::move(*mesh);
  return Status::ok();
}

// Auto does not retile where the budget would hold more than kMaxRetiledPerInput times the
// input's triangles (at first_bits_per_triangle()): past the input's own resolution the
// simplification keeps M nearly whole, and a retiling that fine costs minutes.
constexpr double kMaxRetiledPerInput = 4.0;

// Empty when auto should try retiling `mesh` at `budget` bytes, else why not.
std::string retile_skipped(const IndexedMesh& mesh, size_t budget) {
  const double retiled = 8.0 * static_cast<double>(budget) / first_bits_per_triangle();
  const double limit = kMaxRetiledPerInput * static_cast<double>(mesh.triangles.size());
  if (retiled <= limit) return {};
  return "not tried: the budget holds about " + std::to_string(std::lround(retiled)) +
         " retiled triangles, more than " + std::to_string(std::lround(limit)) + " (" +
         std::to_string(std::lround(kMaxRetiledPerInput)) + " times the input's)";
}

struct RetileOutcome {
  ModeCandidate candidate;
  std::optional<TargetSizeResult> result;
  Status status;
};

RetileOutcome retile_at(const IndexedMesh& part, const MixedEncodeSettings& settings, size_t budget,
                        const std::function<void(const SwingWrapperTrial&)>& progress,
                        const std::function<bool()>& cancelled) {
  RetileOutcome out;
  if (settings.mode == EncodeMode::kAuto) {
    out.candidate.failure = retile_skipped(part, budget);
    if (!out.candidate.failure.empty()) {
      out.status = Status(StatusCode::kRetileFailure, out.candidate.failure);
      return out;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  out.candidate.tried = true;
  TargetSizeOptions size = settings.size;
  size.target_bytes = budget;
  Result<TargetSizeResult> r = encode_to_size(part, settings.retile, size, progress, cancelled);
  out.candidate.seconds = seconds_since(start);
  if (!r.is_ok()) {
    out.status = r.status();
    out.candidate.failure = r.status().message();
    return out;
  }
  out.candidate.bytes = r->best.file.size();
  out.candidate.triangles = r->best.stats.triangles;
  // Retiling alone (--mode retile) keeps today's meaning: the closest file, missed or not, and
  // nothing to measure it against.
  if (settings.mode == EncodeMode::kRetile) {
    out.candidate.ok = true;
    if (!r->within_tolerance) out.candidate.failure = r->note;
    out.result = std::move(*r);
    return out;
  }
  const double limit = static_cast<double>(budget) * (1.0 + settings.size.tolerance);
  if (static_cast<double>(out.candidate.bytes) > limit) {
    out.candidate.failure = "the retiling missed the budget (" +
                            std::to_string(out.candidate.bytes) + " bytes" +
                            (r->note.empty() ? std::string() : ": " + r->note) + ")";
    out.status = Status(StatusCode::kRetileFailure, out.candidate.failure);
    out.result = std::move(*r);
    return out;
  }
  out.status =
      measure_candidate(part, r->best.file, settings.simplify.measure, out.candidate, nullptr);
  out.candidate.ok = out.status.is_ok();
  if (!out.candidate.ok) out.candidate.failure = out.status.message();
  out.candidate.seconds = seconds_since(start);
  out.result = std::move(*r);
  return out;
}

struct SimplifyOutcome {
  ModeCandidate candidate;
  std::optional<SimplifiedEncoding> result;
  Status status;
};

SimplifyOutcome simplify_at(const SimplificationSequence& sequence, double diagonal,
                            const MixedEncodeSettings& settings, size_t budget) {
  SimplifyOutcome out;
  const auto start = std::chrono::steady_clock::now();
  out.candidate.tried = true;
  Result<SimplifiedEncoding> r = encode_sequence_to_size(sequence, budget, settings.simplify);
  out.candidate.seconds = seconds_since(start);
  if (!r.is_ok()) {
    out.status = r.status();
    out.candidate.failure = r.status().message();
    return out;
  }
  out.candidate.ok = true;
  out.candidate.bytes = r->file.size();
  out.candidate.triangles = r->triangles;
  out.candidate.l2_pct = r->l2_pct;
  out.candidate.rms = r->l2_pct / 100.0 * diagonal;
  out.result = std::move(*r);
  return out;
}

// The simplification of a whole mesh at `budget`: its sequence built, then simplify_at(); a
// mesh the simplifier refuses is a failed candidate.
SimplifyOutcome simplify_whole(const IndexedMesh& mesh, const MixedEncodeSettings& settings,
                               size_t budget) {
  Result<SimplificationSequence> sequence =
      SimplificationSequence::build(mesh, settings.simplify.simplify);
  if (!sequence.is_ok()) {
    SimplifyOutcome out;
    out.candidate.tried = true;
    out.candidate.failure = sequence.status().message();
    out.status = sequence.status();
    return out;
  }
  return simplify_at(*sequence, bounding_box_diagonal(mesh), settings, budget);
}

std::string percent(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g%%", value);
  return text;
}

// Neither candidate of `report` fits at `budget` bytes: both reasons.
Status neither_fits(StatusCode code, size_t budget, const PartReport& report) {
  return Status(code, "fits in neither mode at " + std::to_string(budget) + " bytes: retiling: " +
                          report.retile.failure + "; simplification: " + report.simplify.failure);
}

// Picks between the two candidates of `report`; false when neither is usable.
bool choose(PartReport& report) {
  const ModeCandidate& r = report.retile;
  const ModeCandidate& s = report.simplify;
  if (r.ok && s.ok) {
    const bool retiled = r.rms <= s.rms;
    report.chosen = retiled ? EncodeMode::kRetile : EncodeMode::kSimplify;
    report.reason = std::string(retiled ? "retiled" : "simplified") + ": L2 " +
                    percent(retiled ? r.l2_pct : s.l2_pct) + " against " +
                    percent(retiled ? s.l2_pct : r.l2_pct) + (retiled ? " simplified" : " retiled");
    return true;
  }
  if (r.ok || s.ok) {
    report.chosen = r.ok ? EncodeMode::kRetile : EncodeMode::kSimplify;
    const ModeCandidate& other = r.ok ? s : r;
    report.reason =
        std::string(r.ok ? "retiled" : "simplified") +
        (other.failure.empty()
             ? std::string()
             : std::string(r.ok ? "; simplification: " : "; retiling: ") + other.failure);
    return true;
  }
  return false;
}

// A single part: both candidates at once (the simplification on a second thread), the better
// file as it is.
Result<MixedEncoding> encode_single(const IndexedMesh& mesh, const MixedEncodeSettings& settings,
                                    const std::function<void(const SwingWrapperTrial&)>& progress,
                                    const std::function<bool()>& cancelled) {
  const size_t budget = settings.size.target_bytes;
  const bool want_retile = settings.mode != EncodeMode::kSimplify;
  const bool want_simplify = settings.mode != EncodeMode::kRetile;
  SimplifyOutcome simplified;
  auto run_simplify = [&] { simplified = simplify_whole(mesh, settings, budget); };
  std::thread worker;
  if (want_simplify && want_retile) {
    worker = std::thread(run_simplify);
  } else if (want_simplify) {
    run_simplify();
  }
  RetileOutcome retiled;
  if (want_retile) retiled = retile_at(mesh, settings, budget, progress, cancelled);
  if (worker.joinable()) worker.join();
  if (cancelled && cancelled()) return Status(StatusCode::kCancelled, "cancelled");

  MixedEncoding out;
  PartReport report;
  report.components = 1;
  report.input_triangles = mesh.triangles.size();
  report.area = surface_area(mesh);
  report.budget_bytes = budget;
  report.retile = retiled.candidate;
  report.simplify = simplified.candidate;
  if (!choose(report)) {
    if (!(want_retile && want_simplify)) return want_retile ? retiled.status : simplified.status;
    // Neither fits: both reasons, under the retiling's code (kRetileFailure when it failed).
    const Status& s = retiled.status.is_ok() ? simplified.status : retiled.status;
    return neither_fits(s.code(), budget, report);
  }
  if (report.chosen == EncodeMode::kRetile) {
    out.file = retiled.result->best.file;
  } else {
    out.file = simplified.result->file;
  }
  out.retiling = std::move(retiled.result);
  out.simplified = std::move(simplified.result);
  out.parts.push_back(std::move(report));
  Result<IndexedMesh> decoded = decode_swg(out.file);
  if (!decoded.is_ok()) return decoded.status().with_context("decoding the chosen file");
  out.decoded = std::move(*decoded);
  return out;
}

// One part of several, prepared for probes and its final encode.
struct Part {
  IndexedMesh mesh;
  size_t components = 0;
  double area = 0, diagonal = 0;
  std::optional<SimplificationSequence> sequence;
  Status sequence_status;
};

// Both candidates of `part` at `file_budget`; the payloads of the ones that worked.
PartReport encode_part(const Part& part, const MixedEncodeSettings& settings, size_t file_budget,
                       const std::function<bool()>& cancelled, std::vector<uint8_t>* retile_file,
                       std::vector<uint8_t>* simplify_file) {
  PartReport report;
  report.components = part.components;
  report.input_triangles = part.mesh.triangles.size();
  report.area = part.area;
  report.budget_bytes = file_budget;
  SimplifyOutcome s;
  auto run_simplify = [&] {
    if (part.sequence) {
      s = simplify_at(*part.sequence, part.diagonal, settings, file_budget);
    } else {
      s.candidate.tried = true;
      s.candidate.failure = part.sequence_status.message();
    }
  };
  std::thread worker(run_simplify);
  RetileOutcome r = retile_at(part.mesh, settings, file_budget, {}, cancelled);
  worker.join();
  report.retile = r.candidate;
  report.simplify = s.candidate;
  if (r.candidate.ok && retile_file != nullptr) *retile_file = r.result->best.file;
  if (s.candidate.ok && simplify_file != nullptr) *simplify_file = s.result->file;
  return report;
}

void add_probe(ModeModel& model, const ModeCandidate& c, size_t file_budget, double area) {
  if (c.ok) {
    model.points.push_back(
        {c.bytes - std::min(c.bytes, kContainerHeaderSize), area * c.rms * c.rms});
  } else if (c.tried) {
    // Unusable at this budget: not below it either.
    model.min_bytes = std::max(model.min_bytes, file_budget - kContainerHeaderSize + 1);
  }
}

// The error exponent and scale of a mode's power law e = scale * b^-exponent.
struct PowerLaw {
  double log_scale = 0, exponent = kDefaultErrorExponent;
  bool usable = false;
};

PowerLaw fit(const ModeModel& model) {
  PowerLaw law;
  std::vector<RateProbe> points;
  for (const RateProbe& p : model.points) {
    if (p.bytes > 0) points.push_back({p.bytes, std::max(p.error, kErrorFloor)});
  }
  if (points.empty()) return law;
  law.usable = true;
  double mx = 0, my = 0;
  for (const RateProbe& p : points) {
    mx += std::log(static_cast<double>(p.bytes));
    my += std::log(p.error);
  }
  const double n = static_cast<double>(points.size());
  mx /= n;
  my /= n;
  double sxx = 0, sxy = 0;
  for (const RateProbe& p : points) {
    const double dx = std::log(static_cast<double>(p.bytes)) - mx;
    sxx += dx * dx;
    sxy += dx * (std::log(p.error) - my);
  }
  if (sxx > 1e-6) law.exponent = std::clamp(-sxy / sxx, 0.3, 4.0);
  law.log_scale = my + law.exponent * mx;
  return law;
}

// The lowest budget a mode's model speaks for: above where it failed, and not far below where
// it was measured.
double lowest_trusted(const ModeModel& model) {
  size_t smallest = SIZE_MAX;
  for (const RateProbe& p : model.points) smallest = std::min(smallest, p.bytes);
  if (smallest == SIZE_MAX) return kInfinity;
  return std::max(static_cast<double>(model.min_bytes),
                  kExtrapolateDown * static_cast<double>(smallest));
}

double law_error(const PowerLaw& law, const ModeModel& model, double bytes) {
  if (!law.usable || bytes < lowest_trusted(model)) return kInfinity;
  return std::exp(law.log_scale - law.exponent * std::log(bytes));
}

// The final encode of a part at `budget` payload bytes, both ways, the better kept; where
// neither fits, again at the smallest budget a probe fitted at.
Result<PartPayload> encode_final_part(const Part& part, const PartModel& model,
                                      const MixedEncodeSettings& settings, size_t budget,
                                      const std::function<bool()>& cancelled, PartReport& report) {
  std::vector<uint8_t> retile_file, simplify_file;
  report = encode_part(part, settings, budget + kContainerHeaderSize, cancelled, &retile_file,
                       &simplify_file);
  if (!choose(report)) {
    const double fitted =
        std::min(lowest_trusted(model.retile), lowest_trusted(model.simplify)) / kExtrapolateDown;
    if (fitted == kInfinity || fitted <= static_cast<double>(budget)) {
      return neither_fits(StatusCode::kRetileFailure, budget, report);
    }
    return encode_final_part(part, model, settings, static_cast<size_t>(fitted), cancelled, report);
  }
  const bool retiled = report.chosen == EncodeMode::kRetile;
  Result<PartPayload> payload =
      part_from_file(retiled ? retile_file : simplify_file,
                     retiled ? report.retile.triangles : report.simplify.triangles, !retiled);
  return payload;
}

// Each part's rate models from probes at two budgets around its share by area; a part that fits
// at neither (a small component whose share is below its smallest file) is probed at twice the
// budget until one fits or the budget is spent, so that its model has a point to split by.
Result<std::vector<PartModel>> probe_parts(const std::vector<Part>& parts,
                                           const MixedEncodeSettings& settings, size_t available,
                                           double total_area,
                                           const std::function<bool()>& cancelled) {
  std::vector<PartModel> models(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) {
    const double share = static_cast<double>(available) * parts[i].area / total_area;
    auto probe_at = [&](size_t budget) {
      const PartReport probe = encode_part(parts[i], settings, budget, cancelled, nullptr, nullptr);
      add_probe(models[i].retile, probe.retile, budget, parts[i].area);
      add_probe(models[i].simplify, probe.simplify, budget, parts[i].area);
    };
    size_t budget = 0;
    for (double f : {kProbeLow, kProbeHigh}) {
      if (cancelled && cancelled()) return Status(StatusCode::kCancelled, "cancelled");
      budget = std::max(kMinPartBytes, static_cast<size_t>(std::lround(f * share))) +
               kContainerHeaderSize;
      probe_at(budget);
    }
    while (models[i].retile.points.empty() && models[i].simplify.points.empty() &&
           budget < available + kContainerHeaderSize) {
      if (cancelled && cancelled()) return Status(StatusCode::kCancelled, "cancelled");
      budget = std::min(2 * budget, available + kContainerHeaderSize);
      probe_at(budget);
    }
    models[i].min_bytes = kMinPartBytes;
  }
  return models;
}

Result<MixedEncoding> encode_parts(const MixedEncodeSettings& settings,
                                   std::vector<IndexedMesh> meshes,
                                   const std::vector<size_t>& components,
                                   const std::function<bool()>& cancelled) {
  // Prepare each part: its area, diagonal and simplification sequence.
  std::vector<Part> parts(meshes.size());
  double total_area = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    Part& p = parts[i];
    p.mesh = std::move(meshes[i]);
    p.components = components[i];
    p.area = surface_area(p.mesh);
    p.diagonal = bounding_box_diagonal(p.mesh);
    total_area += p.area;
    Result<SimplificationSequence> sequence =
        SimplificationSequence::build(p.mesh, settings.simplify.simplify);
    if (sequence.is_ok()) {
      p.sequence = std::move(*sequence);
    } else {
      p.sequence_status = sequence.status();
    }
  }
  // The payload bytes left for the parts: the container header and about 7 table bytes a part.
  const size_t overhead = kContainerHeaderSize + 1 + 7 * parts.size();
  const size_t target = settings.size.target_bytes;
  if (target <= overhead + kMinPartBytes * parts.size()) {
    return Status(StatusCode::kInvalidArgument, "a budget of " + std::to_string(target) +
                                                    " bytes is too small for " +
                                                    std::to_string(parts.size()) + " parts");
  }
  const size_t available = target - overhead;
  Result<std::vector<PartModel>> probed =
      probe_parts(parts, settings, available, total_area, cancelled);
  if (!probed.is_ok()) return probed.status();
  const std::vector<PartModel>& models = *probed;
  std::vector<size_t> budgets = split_budget(models, available);
  // The final encodes, both ways, the better kept: smallest budget first, so that the largest
  // part, last, takes what the others left or overran.
  std::vector<size_t> order(parts.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return budgets[a] < budgets[b]; });
  MixedEncoding out;
  out.parts.resize(parts.size());
  std::vector<PartPayload> payloads(parts.size());
  size_t spent = 0, planned = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    if (cancelled && cancelled()) return Status(StatusCode::kCancelled, "cancelled");
    const size_t i = order[k];
    size_t budget = budgets[i];
    if (k + 1 == order.size()) budget = planned + budget > spent ? planned + budget - spent : 1;
    planned += budgets[i];
    Result<PartPayload> payload =
        encode_final_part(parts[i], models[i], settings, budget, cancelled, out.parts[i]);
    if (!payload.is_ok()) {
      return payload.status().with_context("part " + std::to_string(i + 1) + " of " +
                                           std::to_string(parts.size()));
    }
    spent += payload->payload.size();
    payloads[i] = std::move(*payload);
  }
  out.file = wrap_parts(payloads);
  Result<IndexedMesh> decoded = decode_swg(out.file);
  if (!decoded.is_ok()) return decoded.status().with_context("decoding the parts file");
  out.decoded = std::move(*decoded);
  return out;
}

// The whole mesh simplified as one part against `as_parts`: one simplification spends the budget
// across the components by one error order, and one header serves them all, which wins where
// the parts are many and small (ten linked tori at 1 bit per triangle: a sixth of the parts
// file's L2). The lower measured L2 is the file; the parts' failure, or a parts file past the
// budget, is not final when the whole fits.
Result<MixedEncoding> or_simplified_whole(const IndexedMesh& mesh,
                                          const MixedEncodeSettings& settings, size_t components,
                                          Result<MixedEncoding> as_parts) {
  SimplifyOutcome whole = simplify_whole(mesh, settings, settings.size.target_bytes);
  if (!whole.candidate.ok) {
    if (as_parts.is_ok() || whole.status.code() == StatusCode::kCancelled) return as_parts;
    return Status(as_parts.status().code(), "as parts: " + as_parts.status().message() +
                                                "; simplified whole: " + whole.candidate.failure);
  }
  std::string against;
  // A parts file past the budget (a part encoded above its share because nothing fitted
  // there) is no candidate beside a whole that fits.
  const double limit =
      static_cast<double>(settings.size.target_bytes) * (1.0 + settings.size.tolerance);
  if (as_parts.is_ok() && static_cast<double>(as_parts->file.size()) > limit) {
    as_parts =
        Status(StatusCode::kRetileFailure, "the parts file misses the budget (" +
                                               std::to_string(as_parts->file.size()) + " bytes)");
  }
  if (as_parts.is_ok()) {
    Result<SurfaceDistance> d =
        measure_surface_distance(mesh, as_parts->decoded, settings.simplify.measure);
    if (!d.is_ok()) return d.status().with_context("measuring the parts file");
    if (d->symmetric.rms_pct <= whole.candidate.l2_pct) {
      // The parts win; the whole's simplification stays with them (the viewer shows it).
      as_parts->simplified = std::move(whole.result);
      return as_parts;
    }
    against = " against " + percent(d->symmetric.rms_pct) + " as " +
              std::to_string(as_parts->parts.size()) + " parts";
  } else {
    against = "; as parts: " + as_parts.status().message();
  }
  MixedEncoding out;
  PartReport report;
  report.components = components;
  report.input_triangles = mesh.triangles.size();
  report.area = surface_area(mesh);
  report.budget_bytes = settings.size.target_bytes;
  report.chosen = EncodeMode::kSimplify;
  report.retile.failure = "not tried on the whole mesh (its parts were)";
  report.simplify = whole.candidate;
  report.reason = "simplified as one part of " + std::to_string(components) + " components: L2 " +
                  percent(whole.candidate.l2_pct) + against;
  out.parts.push_back(std::move(report));
  out.file = whole.result->file;
  out.decoded = whole.result->decoded;
  out.simplified = std::move(whole.result);
  return out;
}

}  // namespace

const char* encode_mode_name(EncodeMode mode) {
  switch (mode) {
    case EncodeMode::kAuto:
      return "auto";
    case EncodeMode::kRetile:
      return "retile";
    case EncodeMode::kSimplify:
      return "simplify";
  }
  return "unknown";
}

std::optional<EncodeMode> encode_mode_from_name(const std::string& name) {
  for (EncodeMode m : {EncodeMode::kAuto, EncodeMode::kRetile, EncodeMode::kSimplify}) {
    if (name == encode_mode_name(m)) return m;
  }
  return std::nullopt;
}

double modelled_error(const PartModel& part, size_t bytes) {
  const double b = static_cast<double>(bytes);
  if (bytes < part.min_bytes) return kInfinity;
  return std::min(law_error(fit(part.retile), part.retile, b),
                  law_error(fit(part.simplify), part.simplify, b));
}

std::vector<size_t> split_budget(const std::vector<PartModel>& parts, size_t total_bytes) {
  const size_t n = parts.size();
  if (n == 0) return {};
  // Each part's error on a geometric grid of budgets from its minimum to the total.
  constexpr int kGrid = 400;
  std::vector<std::vector<std::pair<size_t, double>>> grid(n);
  for (size_t i = 0; i < n; ++i) {
    const double lo = static_cast<double>(std::max<size_t>(parts[i].min_bytes, 1));
    const double hi = std::max(lo, static_cast<double>(total_bytes));
    for (int k = 0; k <= kGrid; ++k) {
      const size_t b = static_cast<size_t>(std::llround(lo * std::pow(hi / lo, k / double(kGrid))));
      grid[i].push_back({b, modelled_error(parts[i], b)});
    }
  }
  // For a slope lambda, each part's budget minimises error + lambda * bytes.
  auto budgets_at = [&](double log_lambda) {
    const double lambda = std::exp(log_lambda);
    std::vector<size_t> out(n);
    for (size_t i = 0; i < n; ++i) {
      // A part that no mode models (nothing fitted it) is left its minimum.
      double best = kInfinity;
      out[i] = grid[i].front().first;
      for (const auto& [b, e] : grid[i]) {
        const double cost = e + lambda * static_cast<double>(b);
        if (cost < best) {
          best = cost;
          out[i] = b;
        }
      }
    }
    return out;
  };
  auto sum = [](const std::vector<size_t>& v) {
    return std::accumulate(v.begin(), v.end(), size_t{0});
  };
  // The smallest lambda whose budgets fit: bisection on log lambda.
  double lo = -120, hi = 120;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (sum(budgets_at(mid)) > total_bytes ? lo : hi) = mid;
  }
  std::vector<size_t> budgets = budgets_at(hi);
  // The grid's rounding leaves bytes over: shared in proportion to the budgets.
  const size_t used = sum(budgets);
  if (used < total_bytes && used > 0) {
    const size_t spare = total_bytes - used;
    size_t given = 0;
    for (size_t i = 0; i < n; ++i) {
      const size_t extra = i + 1 == n ? spare - given : spare * budgets[i] / used;
      budgets[i] += extra;
      given += extra;
    }
  }
  return budgets;
}

bool whole_mesh_fits_losslessly(const IndexedMesh& mesh, size_t bytes) {
  LosslessEncodeOptions options;
  options.quantization_bits = bits_keeping_faces(mesh.positions, mesh.triangles, 16, true);
  options.compact_grid = true;
  if (options.quantization_bits > kMaxQuantizationBits) return false;
  const Result<std::vector<uint8_t>> file = encode_lossless(mesh, options);
  return file.is_ok() && file->size() <= bytes;
}

Result<MixedEncoding> encode_mixed(const IndexedMesh& mesh, const MixedEncodeSettings& settings,
                                   const std::function<void(const SwingWrapperTrial&)>& progress,
                                   const std::function<bool()>& cancelled) {
  if (settings.size.target_bytes == 0) {
    return Status(StatusCode::kInvalidArgument, "the target size must be positive");
  }
  if (settings.mode == EncodeMode::kRetile &&
      whole_mesh_fits_losslessly(mesh, settings.size.target_bytes)) {
    // No retiling is a better file than the input itself: the simplification's whole mesh.
    MixedEncodeSettings whole = settings;
    whole.mode = EncodeMode::kSimplify;
    return encode_single(mesh, whole, progress, cancelled);
  }
  if (settings.mode != EncodeMode::kAuto) return encode_single(mesh, settings, progress, cancelled);
  std::vector<size_t> components;
  std::vector<IndexedMesh> parts = split_into_parts(mesh, &components);
  if (parts.size() <= 1) return encode_single(mesh, settings, progress, cancelled);
  const size_t components_in_all = std::accumulate(components.begin(), components.end(), size_t{0});
  Result<MixedEncoding> as_parts = encode_parts(settings, std::move(parts), components, cancelled);
  if (!as_parts.is_ok() && as_parts.status().code() == StatusCode::kCancelled) return as_parts;
  return or_simplified_whole(mesh, settings, components_in_all, std::move(as_parts));
}

}  // namespace sww
