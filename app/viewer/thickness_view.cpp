// The thickness view's data (see thickness_view.h).
#include "thickness_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

namespace sww::viewer {

Result<ThicknessView> measure_thickness_view(const IndexedMesh& mesh, JobProgress& progress) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  ThicknessView view;
  // thickness_map: the shape diameter per vertex, on all cores.
  progress.set(0.1f, "measuring M's thickness");
  Result<std::vector<double>> map = thickness_map(mesh);
  if (!map) return map.status();
  if (progress.is_cancelled()) return Status(StatusCode::kCancelled, "thickness map cancelled");
  view.thickness = std::move(*map);
  view.vertices_without = static_cast<size_t>(std::count_if(
      view.thickness.begin(), view.thickness.end(), [](double t) { return !std::isfinite(t); }));
  // predict_largest_length: from the map and M's size, no retiling.
  progress.set(0.9f, "predicting the largest L");
  Result<LengthPrediction> prediction = predict_largest_length(mesh, view.thickness);
  if (prediction) {
    view.predicted = true;
    view.prediction = *prediction;
  } else {
    view.prediction_error = prediction.status().message();
  }
  view.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  progress.set(1.0f, "done");
  return view;
}

ThicknessShares thickness_shares(const IndexedMesh& mesh, const std::vector<double>& thickness,
                                 double edge_length) {
  double thinner = 0, without = 0, thicker = 0;
  for (const Triangle& t : mesh.triangles) {
    const glm::dvec3& a = mesh.positions[t[0]];
    const double third =
        glm::length(glm::cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a)) / 6.0;
    for (uint32_t v : t) {
      const double value = v < thickness.size() ? thickness[v] : kNoThickness;
      if (!std::isfinite(value)) {
        without += third;
      } else if (value < edge_length) {
        thinner += third;
      } else {
        thicker += third;
      }
    }
  }
  const double total = thinner + without + thicker;
  if (!(total > 0)) return {};
  return {thinner / total, without / total, thicker / total};
}

LengthBracket search_length_bracket(const std::vector<SwingWrapperTrial>& trials) {
  LengthBracket bracket;
  for (const SwingWrapperTrial& t : trials) {
    if (t.ok) {
      bracket.largest_retiled = std::max(bracket.largest_retiled, t.requested_length);
    } else if (bracket.smallest_failed == 0 || t.requested_length < bracket.smallest_failed) {
      bracket.smallest_failed = t.requested_length;
    }
  }
  return bracket;
}

std::string panel_length_text(double length) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", length);
  return text;
}

}  // namespace sww::viewer
