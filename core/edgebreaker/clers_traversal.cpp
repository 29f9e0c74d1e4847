// Edgebreaker traversal of a closed manifold corner table (see clers_traversal.h).
#include "edgebreaker/clers_traversal.h"

#include <string>

#include "common/assert.h"

namespace sww {
namespace {

class Traverser {
 public:
  explicit Traverser(const CornerTable& table)
      : table_(table),
        boundary_(/*track_vertex_nodes=*/true),
        decode_id_(table.num_vertices(), kInvalidIndex),
        face_visited_(table.num_faces(), 0),
        traversal_index_(table.num_faces(), kInvalidIndex) {
    boundary_.enable_opposites();
    boundary_.reserve(table.num_faces(), table.num_vertices());
  }

  Result<ClersTraversal> run() {
    for (uint32_t c = 0; c < table_.num_corners(); ++c) {
      if (table_.is_boundary(c)) {
        return Status(StatusCode::kInvalidMesh,
                      "edge (" + std::to_string(table_.vertex(CornerTable::next(c))) + ", " +
                          std::to_string(table_.vertex(CornerTable::prev(c))) +
                          ") is on a boundary; the traversal needs a closed mesh");
      }
    }
    for (uint32_t f = 0; f < table_.num_faces(); ++f) {
      if (face_visited_[f]) continue;
      out_.clers.component_starts.push_back(static_cast<uint32_t>(out_.clers.symbols.size()));
      start_component(f);
      while (boundary_.has_gate()) SWW_RETURN_IF_ERROR(step());
    }
    out_.triangles = boundary_.triangles();
    out_.opposites = boundary_.opposites();
    return std::move(out_);
  }

 private:
  uint32_t visit_vertex(uint32_t v) {
    decode_id_[v] = static_cast<uint32_t>(out_.vertex_order.size());
    out_.vertex_order.push_back(v);
    return decode_id_[v];
  }

  void visit_face(uint32_t f) {
    face_visited_[f] = 1;
    traversal_index_[f] = static_cast<uint32_t>(out_.face_order.size());
    out_.face_order.push_back(f);
  }

  void start_component(uint32_t f) {
    const uint32_t v0 = visit_vertex(table_.vertex(3 * f));
    const uint32_t v1 = visit_vertex(table_.vertex(3 * f + 1));
    const uint32_t v2 = visit_vertex(table_.vertex(3 * f + 2));
    visit_face(f);
    boundary_.start_component(v0, v1, v2);
  }

  // The mesh corner opposite the edge of boundary node `node`, in the face that owns it.
  uint32_t mesh_corner(uint32_t node) const {
    const uint32_t face = out_.face_order[boundary_.node_face(node)];
    const uint32_t behind = boundary_.node_behind(node);
    for (uint32_t k = 0; k < 3; ++k) {
      if (decode_id_[table_.vertex(3 * face + k)] == behind) return 3 * face + k;
    }
    SWW_ASSERT(false);
    return kInvalidIndex;
  }

  bool visited_across(uint32_t corner) const {
    return face_visited_[CornerTable::face(table_.opposite(corner))] != 0;
  }

  // The node of the (already visited) tip of corner o whose wedge holds o's face: swing from o
  // across its right edge through unvisited faces to the visited face beyond; the edge between
  // them enters the wanted node.
  uint32_t tip_node(uint32_t o) const {
    uint32_t c = o;
    uint32_t guard = 0;
    for (;;) {
      const uint32_t across = table_.swing_left(c);
      if (face_visited_[CornerTable::face(across)]) {
        const uint32_t entering_face = boundary_face_of(CornerTable::face(across));
        for (uint32_t n : boundary_.nodes_of_vertex(decode_id_[table_.vertex(o)])) {
          if (boundary_.node_face(boundary_.node_prev(n)) == entering_face) return n;
        }
        return ActiveBoundary::kNoNode;
      }
      c = across;
      if (++guard > table_.num_corners()) return ActiveBoundary::kNoNode;
    }
  }

  uint32_t boundary_face_of(uint32_t mesh_face) const { return traversal_index_[mesh_face]; }

  Status step() {
    const ActiveBoundary::Gate gate = boundary_.gate();
    const uint32_t o = table_.opposite(mesh_corner(gate.node));
    const uint32_t face = CornerTable::face(o);
    const uint32_t tip = table_.vertex(o);
    Clers label;
    if (decode_id_[tip] == kInvalidIndex) {
      label = Clers::kC;
      boundary_.apply_c(visit_vertex(tip));
    } else {
      const bool left = visited_across(CornerTable::next(o));
      const bool right = visited_across(CornerTable::prev(o));
      Result<uint32_t> applied = Status::ok();
      if (left && right) {
        label = Clers::kE;
        applied = boundary_.apply_e();
      } else if (left) {
        label = Clers::kL;
        applied = boundary_.apply_l();
      } else if (right) {
        label = Clers::kR;
        applied = boundary_.apply_r();
      } else {
        const uint32_t node = tip_node(o);
        if (node == ActiveBoundary::kNoNode) {
          return Status(StatusCode::kInternal,
                        "no boundary node for the tip of face " + std::to_string(face));
        }
        Result<ActiveBoundary::Location> where = boundary_.locate(node);
        if (!where.is_ok()) return where.status().with_context("face " + std::to_string(face));
        if (where->on_current_loop) {
          label = Clers::kS;
          out_.clers.s_offsets.push_back(where->offset);
          applied = boundary_.apply_s(where->offset);
        } else {
          label = Clers::kM;
          const uint32_t start = boundary_.stacked_gate_node(where->depth);
          out_.clers.merges.push_back(
              {where->depth, where->offset, boundary_.loop_length_from(start)});
          applied = boundary_.apply_m(where->depth, where->offset);
        }
      }
      if (!applied.is_ok()) return applied.status().with_context("face " + std::to_string(face));
    }
    out_.clers.symbols.push_back(label);
    visit_face(face);
    return Status::ok();
  }

  const CornerTable& table_;
  ActiveBoundary boundary_;
  std::vector<uint32_t> decode_id_;
  std::vector<uint8_t> face_visited_;
  std::vector<uint32_t> traversal_index_;  // input face -> traversal index
  ClersTraversal out_;
};

}  // namespace

Result<ClersTraversal> traverse_clers(const CornerTable& table) {
  return Traverser(table).run();
}

}  // namespace sww
