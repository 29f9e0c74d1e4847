// The predicted largest L: per component, the size limit and, with handles, the thickness
// limit (see length_prediction.h for the rule and its calibration).
#include "retile/length_prediction.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <string>
#include <utility>

#include "mesh/corner_table.h"
#include "mesh/topology.h"
#include "metrics/thickness.h"

namespace sww {
namespace {

// What one component contributes: its area and its vertices' (thickness, area) pairs.
struct ComponentSamples {
  double area = 0;
  double measured_area = 0;
  std::vector<std::pair<double, double>> measured;
};

std::vector<ComponentSamples> component_samples(const IndexedMesh& mesh,
                                                const std::vector<double>& thickness,
                                                const TopologyInfo& topology) {
  std::vector<ComponentSamples> components(topology.num_components);
  // Each vertex weighs a third of each of its triangles' area, in its triangles' component.
  std::vector<double> vertex_area(mesh.positions.size(), 0.0);
  std::vector<uint32_t> vertex_component(mesh.positions.size(), 0);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const double a = 0.5 * glm::length(glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                                  mesh.positions[t[2]] - mesh.positions[t[0]]));
    const uint32_t c = topology.face_component[f];
    components[c].area += a;
    for (uint32_t v : t) {
      vertex_area[v] += a / 3;
      vertex_component[v] = c;
    }
  }
  for (size_t v = 0; v < vertex_area.size(); ++v) {
    if (!(vertex_area[v] > 0) || !(thickness[v] < kNoThickness)) continue;
    ComponentSamples& c = components[vertex_component[v]];
    c.measured.emplace_back(thickness[v], vertex_area[v]);
    c.measured_area += vertex_area[v];
  }
  return components;
}

// The thickness below which `quantile` of the measured area lies; +infinity when none is.
double area_quantile(ComponentSamples* c, double quantile) {
  if (c->measured.empty()) return kNoThickness;
  std::sort(c->measured.begin(), c->measured.end());
  double below = 0;
  for (const auto& [t, a] : c->measured) {
    below += a;
    if (below >= quantile * c->measured_area) return t;
  }
  return c->measured.back().first;
}

}  // namespace

Result<LengthPrediction> predict_largest_length(const IndexedMesh& mesh,
                                                const std::vector<double>& thickness) {
  if (thickness.size() != mesh.positions.size()) {
    return Status(StatusCode::kInvalidArgument,
                  "length prediction: a thickness map of " + std::to_string(thickness.size()) +
                      " values for " + std::to_string(mesh.positions.size()) + " vertices");
  }
  Result<CornerTable> table =
      CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.positions.size()));
  if (!table.is_ok()) return table.status();
  const TopologyInfo topology = compute_topology(*table);
  std::vector<ComponentSamples> components = component_samples(mesh, thickness, topology);
  LengthPrediction best;
  best.edge_length = std::numeric_limits<double>::infinity();
  double total = 0, measured = 0;
  for (uint32_t c = 0; c < components.size(); ++c) {
    ComponentSamples& s = components[c];
    total += s.area;
    measured += s.measured_area;
    if (!(s.area > 0)) continue;
    LengthPrediction p;
    p.component = c;
    p.genus = topology.components[c].genus;
    p.size_limit = std::sqrt(4 * s.area / (std::sqrt(3.0) * kFewestTriangles));
    p.thickness = area_quantile(&s, kThicknessQuantile);
    p.thickness_limit = p.genus > 0 ? kThicknessToLength * p.thickness : kNoThickness;
    p.edge_length = std::min(p.size_limit, p.thickness_limit);
    if (p.edge_length < best.edge_length) best = p;
  }
  if (!(total > 0)) return Status(StatusCode::kInvalidMesh, "length prediction: no area");
  best.measured_fraction = measured / total;
  return best;
}

Result<LengthPrediction> predict_largest_length(const IndexedMesh& mesh) {
  Result<std::vector<double>> map = thickness_map(mesh);
  if (!map.is_ok()) return map.status();
  return predict_largest_length(mesh, *map);
}

}  // namespace sww
