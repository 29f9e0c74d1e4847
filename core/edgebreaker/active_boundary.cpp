// ActiveBoundary: node surgery for the Edgebreaker steps (see active_boundary.h).
#include "edgebreaker/active_boundary.h"

#include <string>

namespace sww {
namespace {

Status corrupt(const std::string& what) {
  return Status(StatusCode::kCorruptData, what);
}

}  // namespace

ActiveBoundary::ActiveBoundary(bool track_vertex_nodes) : track_vertex_nodes_(track_vertex_nodes) {}

void ActiveBoundary::reserve(size_t faces, size_t vertices) {
  triangles_.reserve(faces);
  nodes_.reserve(vertices + faces / 8 + 16);
  if (track_vertex_nodes_) vertex_head_.reserve(vertices);
}

uint32_t ActiveBoundary::new_node(uint32_t vertex) {
  const auto id = static_cast<uint32_t>(nodes_.size());
  Node node;
  node.vertex = vertex;
  node.active = true;
  if (track_vertex_nodes_) {
    if (vertex >= vertex_head_.size()) vertex_head_.resize(vertex + 1, kNoNode);
    node.vnext = vertex_head_[vertex];
    if (node.vnext != kNoNode) nodes_[node.vnext].vprev = id;
    vertex_head_[vertex] = id;
  }
  nodes_.push_back(node);
  return id;
}

void ActiveBoundary::deactivate(uint32_t id) {
  Node& node = nodes_[id];
  node.active = false;
  if (!track_vertex_nodes_) return;
  if (node.vprev != kNoNode) {
    nodes_[node.vprev].vnext = node.vnext;
  } else {
    vertex_head_[node.vertex] = node.vnext;
  }
  if (node.vnext != kNoNode) nodes_[node.vnext].vprev = node.vprev;
  node.vnext = node.vprev = kNoNode;
}

uint32_t ActiveBoundary::add_face(uint32_t a, uint32_t b, uint32_t c) {
  triangles_.push_back({a, b, c});
  if (track_opposites_) opposites_.insert(opposites_.end(), 3, kInvalidIndex);
  return static_cast<uint32_t>(triangles_.size() - 1);
}

uint32_t ActiveBoundary::edge_corner(uint32_t node) const {
  const Node& n = nodes_[node];
  const Triangle& t = triangles_[n.face];
  const uint32_t k = t[0] == n.behind ? 0u : (t[1] == n.behind ? 1u : 2u);
  return 3 * n.face + k;
}

void ActiveBoundary::glue(uint32_t corner_a, uint32_t corner_b) {
  opposites_[corner_a] = corner_b;
  opposites_[corner_b] = corner_a;
}

void ActiveBoundary::finish_loop() {
  if (stack_.empty()) {
    gate_ = kNoNode;
    return;
  }
  gate_ = stack_.back();
  stack_.pop_back();
}

void ActiveBoundary::start_component(uint32_t v0, uint32_t v1, uint32_t v2) {
  const uint32_t f = add_face(v0, v1, v2);
  const uint32_t n0 = new_node(v0), n1 = new_node(v1), n2 = new_node(v2);
  const uint32_t ring[3] = {n0, n1, n2};
  const uint32_t verts[3] = {v0, v1, v2};
  for (int k = 0; k < 3; ++k) {
    Node& node = nodes_[ring[k]];
    node.next = ring[(k + 1) % 3];
    node.prev = ring[(k + 2) % 3];
    node.behind = verts[(k + 2) % 3];
    node.face = f;
  }
  stack_.clear();
  gate_ = n0;
}

ActiveBoundary::Gate ActiveBoundary::gate() const {
  const Node& g = nodes_[gate_];
  return {gate_, g.vertex, nodes_[g.next].vertex, g.behind, g.face};
}

std::vector<uint32_t> ActiveBoundary::nodes_of_vertex(uint32_t v) const {
  std::vector<uint32_t> result;
  if (v >= vertex_head_.size()) return result;
  for (uint32_t n = vertex_head_[v]; n != kNoNode; n = nodes_[n].vnext) result.push_back(n);
  return result;
}

bool ActiveBoundary::vertex_on_boundary(uint32_t v) const {
  return v < vertex_head_.size() && vertex_head_[v] != kNoNode;
}

uint32_t ActiveBoundary::loop_length_from(uint32_t node) const {
  uint32_t length = 0;
  uint32_t n = node;
  do {
    ++length;
    n = nodes_[n].next;
  } while (n != node);
  return length;
}

uint32_t ActiveBoundary::current_loop_length() const {
  return loop_length_from(gate_);
}

Result<ActiveBoundary::Location> ActiveBoundary::locate(uint32_t node) const {
  if (node >= nodes_.size() || !nodes_[node].active || gate_ == kNoNode) {
    return Status(StatusCode::kInvalidArgument, "node " + std::to_string(node) + " is not active");
  }
  const uint32_t h = nodes_[gate_].next;
  uint32_t offset = 0;
  uint32_t n = h;
  do {
    if (n == node) return Location{true, 0, offset};
    ++offset;
    n = nodes_[n].next;
  } while (n != h);
  for (uint32_t depth = 0; depth < stack_.size(); ++depth) {
    const uint32_t start = stacked_gate_node(depth);
    offset = 0;
    n = start;
    do {
      if (n == node) return Location{false, depth, offset};
      ++offset;
      n = nodes_[n].next;
    } while (n != start);
  }
  return Status(StatusCode::kInvalidArgument,
                "node " + std::to_string(node) + " is on no loop of this component");
}

uint32_t ActiveBoundary::apply_c(uint32_t new_vertex) {
  const uint32_t g = gate_;
  const uint32_t h = nodes_[g].next;
  const uint32_t a = nodes_[g].vertex, b = nodes_[h].vertex;
  const uint32_t f = add_face(b, a, new_vertex);
  if (track_opposites_) glue(edge_corner(g), 3 * f + 2);
  const uint32_t t = new_node(new_vertex);
  nodes_[g].next = t;
  nodes_[t].prev = g;
  nodes_[t].next = h;
  nodes_[h].prev = t;
  nodes_[g].behind = b;
  nodes_[g].face = f;
  nodes_[t].behind = a;
  nodes_[t].face = f;
  gate_ = t;
  return f;
}

Result<uint32_t> ActiveBoundary::apply_l() {
  const uint32_t g = gate_;
  const uint32_t h = nodes_[g].next;
  const uint32_t p = nodes_[g].prev;
  if (p == nodes_[h].next) return corrupt("L on a loop of three edges (expected E)");
  const uint32_t a = nodes_[g].vertex, b = nodes_[h].vertex, t = nodes_[p].vertex;
  if (t == a || t == b) return corrupt("L would repeat a vertex in one triangle");
  const uint32_t f = add_face(b, a, t);
  if (track_opposites_) {
    glue(edge_corner(g), 3 * f + 2);
    glue(edge_corner(p), 3 * f);
  }
  deactivate(g);
  nodes_[p].next = h;
  nodes_[h].prev = p;
  nodes_[p].behind = a;
  nodes_[p].face = f;
  gate_ = p;
  return f;
}

Result<uint32_t> ActiveBoundary::apply_r() {
  const uint32_t g = gate_;
  const uint32_t h = nodes_[g].next;
  const uint32_t n = nodes_[h].next;
  if (n == nodes_[g].prev) return corrupt("R on a loop of three edges (expected E)");
  const uint32_t a = nodes_[g].vertex, b = nodes_[h].vertex, t = nodes_[n].vertex;
  if (t == a || t == b) return corrupt("R would repeat a vertex in one triangle");
  const uint32_t f = add_face(b, a, t);
  if (track_opposites_) {
    glue(edge_corner(g), 3 * f + 2);
    glue(edge_corner(h), 3 * f + 1);
  }
  deactivate(h);
  nodes_[g].next = n;
  nodes_[n].prev = g;
  nodes_[g].behind = b;
  nodes_[g].face = f;
  return f;
}

Result<uint32_t> ActiveBoundary::apply_e() {
  const uint32_t g = gate_;
  const uint32_t h = nodes_[g].next;
  const uint32_t p = nodes_[g].prev;
  if (nodes_[h].next != p) return corrupt("E on a loop longer than three edges");
  const uint32_t a = nodes_[g].vertex, b = nodes_[h].vertex, t = nodes_[p].vertex;
  if (t == a || t == b || a == b) return corrupt("E would repeat a vertex in one triangle");
  const uint32_t f = add_face(b, a, t);
  if (track_opposites_) {
    glue(edge_corner(g), 3 * f + 2);
    glue(edge_corner(p), 3 * f);
    glue(edge_corner(h), 3 * f + 1);
  }
  deactivate(g);
  deactivate(h);
  deactivate(p);
  finish_loop();
  return f;
}

uint32_t ActiveBoundary::split_or_merge(uint32_t w) {
  const uint32_t g = gate_;
  const uint32_t h = nodes_[g].next;
  const uint32_t a = nodes_[g].vertex, b = nodes_[h].vertex;
  const uint32_t tip = nodes_[w].vertex;
  const uint32_t f = add_face(b, a, tip);
  if (track_opposites_) glue(edge_corner(g), 3 * f + 2);
  const uint32_t x = nodes_[w].prev;
  const uint32_t w2 = new_node(tip);
  // w2 takes over the edge x -> w and starts the new edge tip -> b.
  nodes_[x].next = w2;
  nodes_[w2].prev = x;
  nodes_[w2].next = h;
  nodes_[h].prev = w2;
  nodes_[w2].behind = a;
  nodes_[w2].face = f;
  // The new edge a -> tip leads into w, which keeps its outgoing edge.
  nodes_[g].next = w;
  nodes_[w].prev = g;
  nodes_[g].behind = b;
  nodes_[g].face = f;
  gate_ = w2;
  return f;
}

Result<uint32_t> ActiveBoundary::apply_s(uint32_t offset) {
  const uint32_t g = gate_;
  const uint32_t h = nodes_[g].next;
  if (offset < 2) return corrupt("S offset " + std::to_string(offset) + " is below 2");
  uint32_t w = h;
  for (uint32_t i = 0; i < offset; ++i) {
    w = nodes_[w].next;
    if (w == g) return corrupt("S offset " + std::to_string(offset) + " runs past the loop");
  }
  if (w == nodes_[g].prev) {
    return corrupt("S offset " + std::to_string(offset) + " names the L tip");
  }
  const uint32_t tip = nodes_[w].vertex;
  if (tip == nodes_[g].vertex || tip == nodes_[h].vertex) {
    return corrupt("S would repeat a vertex in one triangle");
  }
  const uint32_t f = split_or_merge(w);
  stack_.push_back(g);
  return f;
}

Result<uint32_t> ActiveBoundary::apply_m(uint32_t depth, uint32_t offset) {
  if (depth >= stack_.size()) {
    return corrupt("M names stacked loop " + std::to_string(depth) + " of " +
                   std::to_string(stack_.size()));
  }
  const size_t index = stack_.size() - 1 - depth;
  const uint32_t start = stack_[index];
  uint32_t w = start;
  for (uint32_t i = 0; i < offset; ++i) {
    w = nodes_[w].next;
    if (w == start) return corrupt("M offset " + std::to_string(offset) + " runs past the loop");
  }
  const uint32_t tip = nodes_[w].vertex;
  if (tip == nodes_[gate_].vertex || tip == nodes_[nodes_[gate_].next].vertex) {
    return corrupt("M would repeat a vertex in one triangle");
  }
  stack_.erase(stack_.begin() + static_cast<std::ptrdiff_t>(index));
  return split_or_merge(w);
}

void ActiveBoundary::mark_dummy(uint32_t vertex) {
  if (vertex >= dummy_.size()) dummy_.resize(static_cast<size_t>(vertex) + 1, 0);
  if (dummy_[vertex] == 0) ++num_dummies_;
  dummy_[vertex] = 1;
}

Status ActiveBoundary::skip_dummy_gates() {
  if (num_dummies_ == 0 || gate_ == kNoNode) return Status::ok();
  const uint32_t start = gate_;
  while (is_dummy(nodes_[gate_].vertex) || is_dummy(nodes_[nodes_[gate_].next].vertex)) {
    gate_ = nodes_[gate_].next;
    if (gate_ == start) {
      return Status(StatusCode::kCorruptData,
                    "every edge of the current loop touches a hole's dummy vertex");
    }
  }
  return Status::ok();
}

Result<uint32_t> ActiveBoundary::apply_tip_node(uint32_t tip, Clers* label) {
  const uint32_t left = left_tip_node();
  const uint32_t right = right_tip_node();
  if (tip == left && tip == right) {
    *label = Clers::kE;
    return apply_e();
  }
  if (tip == left) {
    *label = Clers::kL;
    return apply_l();
  }
  if (tip == right) {
    *label = Clers::kR;
    return apply_r();
  }
  Result<Location> where = locate(tip);
  if (!where.is_ok()) return where.status();
  if (where->on_current_loop) {
    *label = Clers::kS;
    return apply_s(where->offset);
  }
  *label = Clers::kM;
  return apply_m(where->depth, where->offset);
}

}  // namespace sww
