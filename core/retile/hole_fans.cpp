// Holes as Edgebreaker dummy vertices (see hole_fans.h).
#include "retile/hole_fans.h"

#include "mesh/topology.h"
#include "retile/growth.h"

namespace sww::retiling {

void HoleFans::init_loops(const CornerTable& table, size_t real_vertices) {
  const TopologyInfo topology = compute_topology(table);
  real_vertices_ = real_vertices;
  loop_of_vertex_.assign(real_vertices, -1);
  for (size_t loop = 0; loop < topology.boundary_loops.size(); ++loop) {
    for (uint32_t v : topology.boundary_loops[loop])
      loop_of_vertex_[v] = static_cast<int32_t>(loop);
  }
  dummy_of_loop_.assign(topology.boundary_loops.size(), kInvalidIndex);
}

int32_t HoleFans::loop_of(const SurfaceMesh& m, VH v) const {
  HH h;
  for (HH out : m.voh_range(v)) {
    if (m.is_boundary(out)) h = out;
  }
  if (!h.is_valid()) return -1;
  for (size_t guard = 0; guard < m.n_halfedges(); ++guard) {
    const auto x = static_cast<size_t>(m.from_vertex_handle(h).idx());
    if (x < real_vertices_) return loop_of_vertex_[x];
    h = m.next_halfedge_handle(h);
  }
  return -1;
}

bool HoleFans::is_hole_gate(const Surface& surface, const EdgePaths& paths,
                            const ActiveBoundary& border, uint32_t a, uint32_t b) const {
  if (!enabled_ || border.is_dummy(a) || border.is_dummy(b)) return false;
  const SurfaceMesh& m = surface.mesh();
  const std::vector<VH> path = paths.between(a, b);
  if (path.size() < 2) return false;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const HH h = m.find_halfedge(path[i], path[i + 1]);
    if (!h.is_valid() || m.is_boundary(h) || !m.is_boundary(m.opposite_halfedge_handle(h)))
      return false;
  }
  return true;
}

std::vector<uint8_t> HoleFans::hole_faces(const ActiveBoundary& border) {
  const std::vector<Triangle>& tris = border.triangles();
  std::vector<uint8_t> holes(tris.size(), 0);
  for (size_t f = 0; f < tris.size(); ++f) {
    for (uint32_t v : tris[f]) holes[f] = holes[f] || border.is_dummy(v);
  }
  return holes;
}

namespace {

// The dummy's node on the active border: a neighbour of the gate (the last such), else the
// first on the current loop, else its first.
uint32_t dummy_node(const ActiveBoundary& border, uint32_t dummy) {
  const std::vector<uint32_t> nodes = border.nodes_of_vertex(dummy);
  for (auto n = nodes.rbegin(); n != nodes.rend(); ++n) {
    if (*n == border.left_tip_node() || *n == border.right_tip_node()) return *n;
  }
  for (uint32_t n : nodes) {
    Result<ActiveBoundary::Location> where = border.locate(n);
    if (where.is_ok() && where->on_current_loop) return n;
  }
  return nodes.front();
}

}  // namespace

// The triangle across a gate along a hole: its tip is the hole's dummy vertex, new (C) the
// first time, else a snap onto it. It stands for no part of M.
Status Growth::hole_face(StepWork* work) {
  const ActiveBoundary::Gate gate = boundary_.gate();
  const uint32_t a = gate.a, b = gate.b;
  const int32_t loop = fans_.loop_of(surface_.mesh(), grown_.samples[a]);
  RetileFailure f;
  f.stage = "hole";
  f.gate_a = a;
  f.gate_b = b;
  f.point = surface_.point(grown_.samples[a]);
  if (loop < 0 || static_cast<size_t>(loop) >= fans_.num_loops()) {
    f.reason = "a gate along M's boundary belongs to no boundary loop";
    return fail(f);
  }
  uint32_t& dummy = fans_.dummy_of_loop(static_cast<size_t>(loop));
  Clers label = Clers::kC;
  if (dummy == kInvalidIndex || !boundary_.vertex_on_boundary(dummy)) {
    if (dummy != kInvalidIndex) {
      f.reason = "the hole's fan closed before all of the hole's gates were reached";
      return fail(f);
    }
    dummy = static_cast<uint32_t>(grown_.positions.size());
    const std::vector<glm::dvec3>& p = grown_.positions;
    grown_.positions.push_back(gate_frame(p[a], p[b], p[gate.behind]).mid);
    grown_.samples.emplace_back();
    boundary_.mark_dummy(dummy);
    grown_.clers.dummy_symbols.push_back(static_cast<uint32_t>(grown_.clers.symbols.size()));
    boundary_.apply_c(dummy);
    grown_.clers.symbols.push_back(Clers::kC);
  } else {
    const uint32_t node = dummy_node(boundary_, dummy);
    const bool left_glued = node == boundary_.left_tip_node();
    const bool right_glued = node == boundary_.right_tip_node();
    if ((!left_glued && paths_.has(a, dummy)) || (!right_glued && paths_.has(dummy, b))) {
      f.reason = "the hole's triangle would repeat an edge of M' (non-manifold)";
      return fail(f);
    }
    SWW_RETURN_IF_ERROR(record_tip(node, left_glued, right_glued, &label));
  }
  paths_.store_virtual(a, dummy);
  paths_.store_virtual(dummy, b);
  work->gate = gate;
  work->done = true;
  work->label = label;
  work->tip = dummy;
  work->snapped_to = label == Clers::kC ? -1 : static_cast<int64_t>(dummy);
  work->marks_triangloid = false;
  return Status::ok();
}

}  // namespace sww::retiling
