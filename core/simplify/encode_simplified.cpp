// The rate-distortion search of the simplification path (encode_simplified.h): per quantization,
// a bracketing search on the recorded collapses for the largest mesh whose lossless file fits,
// then the measured error decides between the quantizations.
#include "simplify/encode_simplified.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "codec/lossless_codec.h"
#include "codec/stream_decoder.h"
#include "common/checks.h"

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
              double tolerance)
      : sequence_(sequence), budget_(budget_bytes), bits_(bits), tolerance_(tolerance) {}

  // The fitting probe with the most triangles found, or none when the smallest mesh does not
  // fit.
  Result<std::optional<Probe>> run();
  size_t encodes() const { return encodes_; }

 private:
  Result<Probe> probe(size_t collapses);
  bool fits(const Probe& p) const { return p.file.size() <= budget_; }
  size_t next_guess(const Probe& lo, const Probe& hi, bool bisect) const;

  const SimplificationSequence& sequence_;
  size_t budget_;
  int bits_;
  double tolerance_;
  size_t encodes_ = 0;
};

Result<Probe> CountSearch::probe(size_t collapses) {
  Probe p;
  p.collapses = collapses;
  const IndexedMesh mesh = sequence_.mesh_after(collapses);
  p.triangles = mesh.num_triangles();
  LosslessEncodeOptions options;
  options.quantization_bits = bits_;
  Result<std::vector<uint8_t>> file = encode_lossless(mesh, options);
  ++encodes_;
  if (!file.is_ok()) return file.status();
  p.file = std::move(*file);
  return p;
}

// Between `lo` (does not fit, fewer collapses) and `hi` (fits): the collapses whose triangle
// count the sizes at the two ends interpolate to just under the budget, or the middle.
size_t CountSearch::next_guess(const Probe& lo, const Probe& hi, bool bisect) const {
  size_t k = lo.collapses + (hi.collapses - lo.collapses) / 2;
  const double lo_bytes = static_cast<double>(lo.file.size());
  const double hi_bytes = static_cast<double>(hi.file.size());
  if (!bisect && lo_bytes > hi_bytes) {
    const double aim = static_cast<double>(budget_) * (1 - tolerance_ / 2);
    const double t = static_cast<double>(hi.triangles) +
                     (aim - hi_bytes) / (lo_bytes - hi_bytes) *
                         (static_cast<double>(lo.triangles) - static_cast<double>(hi.triangles));
    k = sequence_.collapses_for(static_cast<size_t>(std::max(t, 0.0)));
  }
  return std::clamp(k, lo.collapses + 1, hi.collapses - 1);
}

Result<std::optional<Probe>> CountSearch::run() {
  const size_t all = sequence_.num_collapses();
  Result<Probe> smallest = probe(all);
  if (!smallest.is_ok()) return smallest.status();
  if (!fits(*smallest)) return std::optional<Probe>();
  if (all == 0) return std::optional<Probe>(std::move(*smallest));
  Result<Probe> whole = probe(0);
  if (!whole.is_ok()) return whole.status();
  if (fits(*whole)) return std::optional<Probe>(std::move(*whole));
  Probe lo = std::move(*whole), hi = std::move(*smallest);
  // The best fit so far is hi: the fitting probe with the fewest collapses.
  const auto close_enough = static_cast<double>(budget_) * (1 - tolerance_);
  bool bisect = false;
  const size_t max_steps =
      2 * static_cast<size_t>(std::ceil(std::log2(static_cast<double>(all) + 1)));
  for (size_t step = 0; step < max_steps && hi.collapses - lo.collapses > 1; ++step) {
    if (static_cast<double>(hi.file.size()) >= close_enough) break;
    const size_t width = hi.collapses - lo.collapses;
    Result<Probe> p = probe(next_guess(lo, hi, bisect));
    if (!p.is_ok()) return p.status();
    if (fits(*p)) {
      hi = std::move(*p);
    } else {
      lo = std::move(*p);
    }
    // A guess that did not halve the bracket is followed by a bisection.
    bisect = !bisect && 2 * (hi.collapses - lo.collapses) > width;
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
  return Status::ok();
}

// Decodes `file` and measures it against `input`.
Result<SimplifiedEncoding> measure_file(const IndexedMesh& input, std::vector<uint8_t> file,
                                        int bits, const MeasureOptions& measure) {
  Result<IndexedMesh> decoded = decode_swg(file);
  if (!decoded.is_ok()) {
    return Status(StatusCode::kInternal,
                  "simplified file does not decode: " + decoded.status().message());
  }
  Result<SurfaceDistance> d = measure_surface_distance(input, *decoded, measure);
  if (!d.is_ok()) return d.status();
  SimplifiedEncoding e;
  e.file = std::move(file);
  e.decoded = std::move(*decoded);
  e.triangles = e.decoded.num_triangles();
  e.quantization_bits = bits;
  e.l2_pct = d->symmetric.rms_pct;
  e.hausdorff_pct = d->symmetric.max_pct;
  return e;
}

}  // namespace

Result<SimplifiedEncoding> encode_sequence_to_size(const SimplificationSequence& sequence,
                                                   size_t budget_bytes,
                                                   const SimplifiedSizeOptions& options) {
  SWW_RETURN_IF_ERROR(check_size_options(options));
  std::optional<SimplifiedEncoding> best;
  std::vector<SimplifiedCandidate> candidates;
  size_t encodes = 0;
  for (int q = options.min_quantization_bits; q <= options.max_quantization_bits; ++q) {
    // The largest mesh that fits at q.
    CountSearch search(sequence, budget_bytes, q, options.size_tolerance);
    Result<std::optional<Probe>> fit = search.run();
    encodes += search.encodes();
    if (!fit.is_ok()) return fit.status();
    if (!fit->has_value()) continue;
    // Decoded and measured.
    Result<SimplifiedEncoding> e =
        measure_file(sequence.input(), std::move((*fit)->file), q, options.measure);
    if (!e.is_ok()) return e.status();
    candidates.push_back(
        {q, e->triangles, e->file.size(), e->l2_pct, e->hausdorff_pct, search.encodes()});
    if (!best || e->l2_pct < best->l2_pct ||
        (e->l2_pct == best->l2_pct && e->file.size() < best->file.size())) {
      best = std::move(*e);
    }
  }
  if (!best) {
    return Status(StatusCode::kInvalidArgument,
                  "simplified: nothing fits in " + std::to_string(budget_bytes) +
                      " bytes (the smallest mesh has " + std::to_string(sequence.min_triangles()) +
                      " triangles)");
  }
  best->candidates = std::move(candidates);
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
