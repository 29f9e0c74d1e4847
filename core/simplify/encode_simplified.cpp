// The rate-distortion search of the simplification path (encode_simplified.h): per quantization,
// a bracketing search on the recorded collapses for the largest mesh whose lossless file fits,
// then the measured error decides between the quantizations.
#include "simplify/encode_simplified.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "codec/lossless_codec.h"
#include "codec/stream_decoder.h"
#include "common/checks.h"
#include "common/invalid_index.h"
#include "mesh/mesh_measures.h"

namespace sww {
namespace {

// One mesh of the sequence, encoded.
struct Probe {
  size_t collapses = 0;
  size_t triangles = 0;
  std::vector<uint8_t> file;
};

class CountSearch {
 public:
  CountSearch(const SimplificationSequence& sequence, size_t budget_bytes, int bits,
              const SimplifiedSizeOptions& options)
      : sequence_(sequence),
        budget_(budget_bytes),
        bits_(bits),
        tolerance_(options.size_tolerance),
        on_grid_(options.place_on_grid) {}

  // The fitting probe with the most triangles found, or none when the smallest mesh does not
  // fit. `hint_triangles` (0: none) is a count expected to be close (the previous q's fit).
  Result<std::optional<Probe>> run(size_t hint_triangles);
  size_t encodes() const { return encodes_; }

 private:
  Result<Probe> probe(size_t collapses);
  bool fits(const Probe& p) const { return p.file.size() <= budget_; }
  // A probe's position and size, without its file.
  struct Point {
    size_t collapses = 0, triangles = 0, bytes = 0;
  };
  static Point point(const Probe& p) { return {p.collapses, p.triangles, p.file.size()}; }
  size_t secant(const Point& a, const Point& b) const;

  const SimplificationSequence& sequence_;
  size_t budget_;
  int bits_;
  double tolerance_;
  bool on_grid_;
  size_t encodes_ = 0;
};

Result<Probe> CountSearch::probe(size_t collapses) {
  Probe p;
  p.collapses = collapses;
  // The compact grid, for the placement and the coder alike: 16 bytes count in these files.
  const IndexedMesh mesh =
      on_grid_ ? sequence_.mesh_on_grid(collapses, bits_, true) : sequence_.mesh_after(collapses);
  p.triangles = mesh.num_triangles();
  LosslessEncodeOptions options;
  options.quantization_bits = bits_;
  options.compact_grid = true;
  Result<std::vector<uint8_t>> file = encode_lossless(mesh, options);
  ++encodes_;
  if (!file.is_ok()) return file.status();
  p.file = std::move(*file);
  return p;
}

// The collapses whose triangle count the line through (triangles, bytes) of `a` and `b` puts
// just under the budget, or kInvalidIndex when the line does not say (equal sizes).
size_t CountSearch::secant(const Point& a, const Point& b) const {
  const double ta = static_cast<double>(a.triangles), tb = static_cast<double>(b.triangles);
  const double ba = static_cast<double>(a.bytes), bb = static_cast<double>(b.bytes);
  if (ba == bb) return kInvalidIndex;
  const double aim = static_cast<double>(budget_) * (1 - tolerance_ / 2);
  const double t = tb + (aim - bb) / (ba - bb) * (ta - tb);
  return sequence_.collapses_for(static_cast<size_t>(std::max(t, 0.0)));
}

Result<std::optional<Probe>> CountSearch::run(size_t hint_triangles) {
  const size_t all = sequence_.num_collapses();
  Result<Probe> smallest = probe(all);
  if (!smallest.is_ok()) return smallest.status();
  if (!fits(*smallest)) return std::optional<Probe>();
  if (all == 0) return std::optional<Probe>(std::move(*smallest));
  // The input itself: sizes are far from monotone near it (a regular input codes in fewer
  // bits per triangle than its first simplifications).
  Result<Probe> whole = probe(0);
  if (!whole.is_ok()) return whole.status();
  if (fits(*whole)) return std::optional<Probe>(std::move(*whole));
  Probe hi = std::move(*smallest);  // the fitting probe with the fewest collapses
  Point lo = point(*whole);         // the probe with the most collapses known not to fit
  Point last = point(hi), before = lo;
  const double close_enough = static_cast<double>(budget_) * (1 - tolerance_);
  int stalls = 0;
  const size_t max_steps =
      2 * static_cast<size_t>(std::ceil(std::log2(static_cast<double>(all) + 1)));
  for (size_t step = 0; step < max_steps && hi.collapses - lo.collapses > 1; ++step) {
    if (static_cast<double>(hi.file.size()) >= close_enough) break;
    const size_t width = hi.collapses - lo.collapses;
    // The next count: first the previous q's fit (close, where the ends interpolate badly: the
    // input codes in fewer bits per triangle than its simplifications, the smallest mesh is
    // mostly header); then the secant through the last two probes; the middle of the bracket
    // when the secant leaves it or after two steps that did not halve it.
    size_t k = kInvalidIndex;
    if (step == 0 && hint_triangles > 0) {
      k = sequence_.collapses_for(hint_triangles);
    } else if (stalls < 2) {
      k = secant(last, before);
    }
    if (k <= lo.collapses || k >= hi.collapses) {
      k = lo.collapses + width / 2;
      stalls = 0;
    }
    Result<Probe> p = probe(k);
    if (!p.is_ok()) return p.status();
    before = last;
    last = point(*p);
    if (fits(*p)) {
      hi = std::move(*p);
    } else {
      lo = last;
    }
    stalls = 2 * (hi.collapses - lo.collapses) > width ? stalls + 1 : 0;
  }
  return std::optional<Probe>(std::move(hi));
}

Status check_size_options(const SimplifiedSizeOptions& o) {
  SWW_RETURN_IF_ERROR(check_in_range(o.min_quantization_bits, 1, kMaxQuantizationBits,
                                     "minimum quantization bits"));
  SWW_RETURN_IF_ERROR(check_in_range(o.max_quantization_bits, o.min_quantization_bits,
                                     kMaxQuantizationBits, "maximum quantization bits"));
  if (!(o.size_tolerance >= 0 && o.size_tolerance < 1)) {
    return Status(StatusCode::kInvalidArgument, "size tolerance must be in [0, 1)");
  }
  if (o.screening_samples > kMaxSamples) {
    return Status(StatusCode::kInvalidArgument,
                  "screening samples must be at most " + std::to_string(kMaxSamples));
  }
  if (o.finalists < 1) return Status(StatusCode::kInvalidArgument, "finalists must be at least 1");
  return Status::ok();
}

// decode_swg(file), with kInternal when it fails (the file is ours).
Result<IndexedMesh> decode_own(const std::vector<uint8_t>& file) {
  Result<IndexedMesh> decoded = decode_swg(file);
  if (!decoded.is_ok()) {
    return Status(StatusCode::kInternal,
                  "simplified file does not decode: " + decoded.status().message());
  }
  return decoded;
}

// One quantization's fit, its file kept until the finalists are measured.
struct Fit {
  SimplifiedCandidate candidate;
  std::vector<uint8_t> file;
};

// Lower error first; on equal errors the smaller file, then the lower q.
bool better(double l2_a, const Fit& a, double l2_b, const Fit& b) {
  if (l2_a != l2_b) return l2_a < l2_b;
  if (a.file.size() != b.file.size()) return a.file.size() < b.file.size();
  return a.candidate.quantization_bits < b.candidate.quantization_bits;
}

// The largest fitting mesh at each q, decoded and screened.
Result<std::vector<Fit>> fits_per_bits(const SimplificationSequence& sequence, size_t budget_bytes,
                                       const SimplifiedSizeOptions& options, size_t* encodes) {
  MeasureOptions screening = options.measure;
  screening.samples_per_direction = options.screening_samples;
  std::vector<Fit> fits;
  size_t hint = 0;
  double best_screened = std::numeric_limits<double>::infinity();
  int worse_in_a_row = 0;
  // Past max_quantization_bits only while nothing fits with faces of positive area: a part
  // thinner than the cubic grid's step (a needle) needs more bits, up to the coder's maximum.
  for (int q = options.min_quantization_bits;
       q <= options.max_quantization_bits || (fits.empty() && q <= kMaxQuantizationBits); ++q) {
    // Past the best q the error rises with q (fewer triangles fit, and the finer grid no longer
    // pays): stop after that many screened fits in a row above the best.
    if (options.stop_after_worse > 0 && worse_in_a_row >= options.stop_after_worse) break;
    CountSearch search(sequence, budget_bytes, q, options);
    Result<std::optional<Probe>> fit = search.run(hint);
    *encodes += search.encodes();
    if (!fit.is_ok()) return fit.status();
    if (!fit->has_value()) continue;
    Fit f;
    f.file = std::move((*fit)->file);
    f.candidate.quantization_bits = q;
    f.candidate.bytes = f.file.size();
    f.candidate.encodes = search.encodes();
    Result<IndexedMesh> decoded = decode_own(f.file);
    if (!decoded.is_ok()) return decoded.status();
    f.candidate.triangles = decoded->num_triangles();
    hint = f.candidate.triangles;
    if (options.screening_samples > 0) {
      Result<SurfaceDistance> d = measure_surface_distance(sequence.input(), *decoded, screening);
      if (!d.is_ok() && surface_area(*decoded) == 0) continue;  // the grid flattened it
      if (!d.is_ok()) return d.status();
      f.candidate.screening_l2_pct = d->symmetric.rms_pct;
      if (d->symmetric.rms_pct < best_screened) {
        best_screened = d->symmetric.rms_pct;
        worse_in_a_row = 0;
      } else {
        ++worse_in_a_row;
      }
    }
    fits.push_back(std::move(f));
  }
  return fits;
}

}  // namespace

Result<SimplifiedEncoding> encode_sequence_to_size(const SimplificationSequence& sequence,
                                                   size_t budget_bytes,
                                                   const SimplifiedSizeOptions& options) {
  SWW_RETURN_IF_ERROR(check_size_options(options));
  size_t encodes = 0;
  Result<std::vector<Fit>> fits = fits_per_bits(sequence, budget_bytes, options, &encodes);
  if (!fits.is_ok()) return fits.status();
  if (fits->empty()) {
    return Status(StatusCode::kInvalidArgument,
                  "simplified: nothing fits in " + std::to_string(budget_bytes) +
                      " bytes (the smallest mesh has " + std::to_string(sequence.min_triangles()) +
                      " triangles)");
  }
  // The finalists: the best screened fits (every fit without screening), measured in full.
  std::vector<size_t> order(fits->size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const Fit &fa = (*fits)[a], &fb = (*fits)[b];
    return better(fa.candidate.screening_l2_pct, fa, fb.candidate.screening_l2_pct, fb);
  });
  const size_t finalists =
      options.screening_samples > 0 ? std::min(options.finalists, order.size()) : order.size();
  std::optional<SimplifiedEncoding> best;
  size_t best_fit = 0;
  for (size_t i = 0; i < finalists; ++i) {
    Fit& f = (*fits)[order[i]];
    Result<IndexedMesh> decoded = decode_own(f.file);
    if (!decoded.is_ok()) return decoded.status();
    Result<SurfaceDistance> d =
        measure_surface_distance(sequence.input(), *decoded, options.measure);
    if (!d.is_ok()) return d.status();
    f.candidate.l2_pct = d->symmetric.rms_pct;
    f.candidate.hausdorff_pct = d->symmetric.max_pct;
    if (!best || better(f.candidate.l2_pct, f, best->l2_pct, (*fits)[best_fit])) {
      best = SimplifiedEncoding{};
      best->decoded = std::move(*decoded);
      best->triangles = f.candidate.triangles;
      best->quantization_bits = f.candidate.quantization_bits;
      best->l2_pct = f.candidate.l2_pct;
      best->hausdorff_pct = f.candidate.hausdorff_pct;
      best_fit = order[i];
    }
  }
  best->file = std::move((*fits)[best_fit].file);
  for (const Fit& f : *fits) best->candidates.push_back(f.candidate);
  best->encodes = encodes;
  return std::move(*best);
}

Result<SimplifiedEncoding> encode_simplified_to_size(const IndexedMesh& mesh, size_t budget_bytes,
                                                     const SimplifiedSizeOptions& options) {
  SWW_RETURN_IF_ERROR(check_size_options(options));
  SimplifyOptions simplify = options.simplify;
  simplify.target_triangles = 0;
  Result<SimplificationSequence> sequence = SimplificationSequence::build(mesh, simplify);
  if (!sequence.is_ok()) return sequence.status();
  return encode_sequence_to_size(*sequence, budget_bytes, options);
}

}  // namespace sww
