// ActiveBoundary: the Edgebreaker state machine shared by every coder and by the retiler.
//
// Based on J. Rossignac, "Edgebreaker: connectivity compression for triangle meshes" (IEEE TVCG
// 1999), with its extension to handles, and on the SwingWrapper paper's rule that the retiler
// grows M' in exactly the decoder's traversal order.
//
// The decoded region is bounded by loops of boundary edges, oriented like the triangles (the
// region lies to the left). A loop is a cycle of nodes; a node is one occurrence of a vertex on
// a loop (a vertex may occur several times once loops have been merged). The gate is the edge
// from the gate node G (vertex a) to its successor H (vertex b). Every step attaches the
// triangle (b, a, t) across the gate, where t is the tip:
//
//            t                 C  t is a new vertex: a -> t -> b, gate t -> b (right edge)
//           / \                L  t = prev(a): the left edge is glued, gate t -> b
//     left /   \ right         R  t = next(b): the right edge is glued, gate a -> t
//         /     \              E  t = prev(a) = next(b): the loop closes; pop the next loop
//        a ----> b             S  t further along this loop: it splits in two; the right part
//       (gate, region below)      (t -> b ...) is traversed first, the left (a -> t ...) pushed
//                              M  t on a stacked loop: the two merge (a handle closes), gate t -> b
//
// S and M are the same surgery on the nodes: t gets a second node that takes over the edge
// entering t, so a -> t -> (rest of t's loop) -> t' -> b -> ... Only whether t's loop is the
// current one differs. Faces are numbered in the order they are created (traversal order).
#pragma once

#include <cstdint>
#include <vector>

#include "common/invalid_index.h"
#include "common/status.h"
#include "edgebreaker/clers.h"
#include "mesh/indexed_mesh.h"

namespace sww {

class ActiveBoundary {
 public:
  // The gate edge a -> b, the third vertex `behind` of the triangle that owns it, and that
  // triangle's index.
  struct Gate {
    uint32_t node = kNoNode;
    uint32_t a = 0, b = 0, behind = 0;
    uint32_t face = 0;
  };

  // Where a node lies relative to the gate: on the current loop `offset` steps after H (the
  // gate's second node), or on the stacked loop `depth` (0 = the next to be resumed), `offset`
  // steps after that loop's gate node.
  struct Location {
    bool on_current_loop = false;
    uint32_t depth = 0;
    uint32_t offset = 0;
  };

  static constexpr uint32_t kNoNode = 0xffffffffu;

  // With `track_vertex_nodes`, the nodes of each vertex are listed (nodes_of_vertex()), which
  // the encoder and the retiler need to find a tip's node; decoders leave it off.
  explicit ActiveBoundary(bool track_vertex_nodes = false);

  // With opposites on, every glued edge records its two corners (corner k of face f is 3f + k),
  // so that the decoded mesh comes with the O array of its corner table at no extra cost.
  void enable_opposites() { track_opposites_ = true; }
  const std::vector<uint32_t>& opposites() const { return opposites_; }

  void reserve(size_t faces, size_t vertices);

  // Starts a component with the triangle (v0, v1, v2); the gate becomes v0 -> v1.
  void start_component(uint32_t v0, uint32_t v1, uint32_t v2);

  // True while the current component has an open gate.
  bool has_gate() const { return gate_ != kNoNode; }
  Gate gate() const;

  // The nodes just before the gate node and just after its successor: the L and R tips.
  uint32_t left_tip_node() const { return nodes_[gate_].prev; }
  uint32_t right_tip_node() const { return nodes_[nodes_[gate_].next].next; }
  uint32_t node_vertex(uint32_t node) const { return nodes_[node].vertex; }
  uint32_t node_next(uint32_t node) const { return nodes_[node].next; }
  uint32_t node_prev(uint32_t node) const { return nodes_[node].prev; }
  // The edge node -> next(node): the third vertex and index of the triangle that owns it.
  uint32_t node_behind(uint32_t node) const { return nodes_[node].behind; }
  uint32_t node_face(uint32_t node) const { return nodes_[node].face; }
  bool node_active(uint32_t node) const { return nodes_[node].active; }

  // The active nodes of vertex v (needs track_vertex_nodes).
  std::vector<uint32_t> nodes_of_vertex(uint32_t v) const;
  bool vertex_on_boundary(uint32_t v) const;

  // Number of nodes on the current loop (walks the loop).
  uint32_t current_loop_length() const;
  size_t stack_size() const { return stack_.size(); }
  uint32_t stacked_gate_node(uint32_t depth) const { return stack_[stack_.size() - 1 - depth]; }
  uint32_t loop_length_from(uint32_t node) const;

  // Finds `node` on the current loop or the stack. kInvalidArgument when it is on neither
  // (an inactive node, or a loop of another component).
  Result<Location> locate(uint32_t node) const;

  // The steps. Each adds one triangle and returns its index. The checked ones return
  // kCorruptData when the step is impossible in the current state (a decoder fed bad data).
  uint32_t apply_c(uint32_t new_vertex);
  Result<uint32_t> apply_l();
  Result<uint32_t> apply_r();
  Result<uint32_t> apply_e();
  Result<uint32_t> apply_s(uint32_t offset);
  Result<uint32_t> apply_m(uint32_t depth, uint32_t offset);
  // The label the tip node `tip` would give, and applies it (encoder and retiler).
  Result<uint32_t> apply_tip_node(uint32_t tip, Clers* label);

  const std::vector<Triangle>& triangles() const { return triangles_; }
  std::vector<Triangle>& mutable_triangles() { return triangles_; }

  // Holes of M' as fans around dummy vertices (one per hole, no geometry). The traversal never
  // stops at a gate that touches a dummy vertex: after every step the caller moves the gate on
  // along its loop, past such edges, with skip_dummy_gates(). The fan then grows only from the
  // gates along the hole, whose tips are the dummy vertex (L, R, E, S or M), so every real
  // vertex is created across a gate of two real vertices. Encoder and decoder must mark the
  // same vertices and skip at the same moments.
  void mark_dummy(uint32_t vertex);
  bool is_dummy(uint32_t vertex) const { return vertex < dummy_.size() && dummy_[vertex] != 0; }
  bool has_dummies() const { return num_dummies_ > 0; }
  // kCorruptData when every edge of the current loop touches a dummy vertex.
  Status skip_dummy_gates();

 private:
  struct Node {
    uint32_t vertex = 0;
    uint32_t next = kNoNode, prev = kNoNode;
    uint32_t behind = 0;  // third vertex of the face owning the edge this -> next
    uint32_t face = 0;    // that face
    uint32_t vnext = kNoNode, vprev = kNoNode;  // list of the nodes of one vertex
    bool active = false;
  };

  uint32_t new_node(uint32_t vertex);
  void deactivate(uint32_t node);
  uint32_t add_face(uint32_t a, uint32_t b, uint32_t c);
  void finish_loop();
  // The corner opposite the edge node -> next(node) in the face that owns it.
  uint32_t edge_corner(uint32_t node) const;
  void glue(uint32_t corner_a, uint32_t corner_b);
  // S and M surgery: tip node w, gate G -> H. Returns the new face.
  uint32_t split_or_merge(uint32_t w);

  std::vector<Node> nodes_;
  std::vector<uint32_t> stack_;  // gate nodes of the loops still to traverse
  std::vector<uint32_t> vertex_head_;
  std::vector<uint8_t> dummy_;  // per vertex: 1 for a hole's dummy vertex
  size_t num_dummies_ = 0;
  std::vector<Triangle> triangles_;
  std::vector<uint32_t> opposites_;
  uint32_t gate_ = kNoNode;
  bool track_vertex_nodes_;
  bool track_opposites_ = false;
};

}  // namespace sww
