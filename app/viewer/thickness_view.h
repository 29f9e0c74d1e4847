// The thickness view's data, off the UI thread: M's thickness map (metrics/thickness.h), measured
// once per model, and the largest L predicted from it (retile/length_prediction.h); and what the
// view and the retile panel show of them at the current L: the share of M thinner than L, the
// L the size search retiled at and failed at, the prediction as the panel prints it.
//
// The map depends on M alone: the view's scale, thickness / L, follows L by recolouring, never
// by measuring again.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "background_job.h"
#include "sww.h"

namespace sww::viewer {

struct ThicknessView {
  std::vector<double> thickness;  // per vertex of M, kNoThickness where none
  // predict_largest_length() on M and `thickness`; when it fails, prediction_error says why
  // (predicted false).
  bool predicted = false;
  LengthPrediction prediction;
  std::string prediction_error;
  size_t vertices_without = 0;  // vertices with kNoThickness
  double seconds = 0;           // the map and the prediction, wall clock
};

// Measures the map of `mesh` (default ThicknessOptions, all cores) and predicts from it.
// Errors: thickness_map()'s (kInvalidMesh for a mesh without triangles), kCancelled when
// `progress` was cancelled meanwhile (the map itself is not interruptible).
Result<ThicknessView> measure_thickness_view(const IndexedMesh& mesh, JobProgress& progress);

// How much of M is thinner than `edge_length`, as shares of its area (each vertex carrying a
// third of its faces' area): thinner (thickness < L), without a thickness, and the rest.
struct ThicknessShares {
  double thinner = 0;
  double without = 0;
  double thicker = 0;
};
ThicknessShares thickness_shares(const IndexedMesh& mesh, const std::vector<double>& thickness,
                                 double edge_length);

// The size search's bracket of L: the largest trial L that retiled and the smallest that
// failed (0 when none did).
struct LengthBracket {
  double largest_retiled = 0;
  double smallest_failed = 0;
};
LengthBracket search_length_bracket(const std::vector<SwingWrapperTrial>& trials);

// A length as the retile panel prints it ("0.04297", four significant digits); the summary of
// a capture prints the same text beside the full value.
std::string panel_length_text(double length);

}  // namespace sww::viewer
