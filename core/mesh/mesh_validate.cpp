// Validation pipeline: welding when asked (weld.h), then each step either passes, repairs and
// records what it did in the report, or fails naming the first offending element. Steps work on
// the triangle list and keep, per face, its input number so that messages name faces as the
// user's file numbers them.
#include "mesh/mesh_validate.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <glm/geometric.hpp>
#include <numeric>
#include <string>

#include "mesh/corner_table.h"
#include "mesh/mesh_checks.h"
#include "mesh/weld.h"

namespace sww {
namespace {

std::string str(size_t n) {
  return std::to_string(n);
}

std::string edge_name(uint32_t a, uint32_t b) {
  return "edge (" + str(std::min(a, b)) + ", " + str(std::max(a, b)) + ")";
}

std::string plural(size_t n, const std::string& one, const std::string& many) {
  return str(n) + " " + (n == 1 ? one : many);
}

Status invalid(const std::string& message) {
  return Status(StatusCode::kInvalidMesh, message);
}

// The triangle list being cleaned, with each face's number in the input.
struct WorkMesh {
  IndexedMesh mesh;
  std::vector<uint32_t> face_origin;

  // Keeps the faces whose `keep` flag is set, in order.
  void keep_faces(const std::vector<bool>& keep) {
    size_t out = 0;
    for (size_t f = 0; f < keep.size(); ++f) {
      if (!keep[f]) continue;
      mesh.triangles[out] = mesh.triangles[f];
      face_origin[out] = face_origin[f];
      ++out;
    }
    mesh.triangles.resize(out);
    face_origin.resize(out);
  }
};

// One use of an undirected edge by a face; `forward` when the face runs lo -> hi.
struct EdgeUse {
  uint32_t lo, hi;
  uint32_t face;
  bool forward;
};

// All edge uses sorted by edge, then face: the uses of one edge are adjacent.
std::vector<EdgeUse> sorted_edge_uses(const std::vector<Triangle>& triangles) {
  std::vector<EdgeUse> uses;
  uses.reserve(3 * triangles.size());
  for (size_t f = 0; f < triangles.size(); ++f) {
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t a = triangles[f][k];
      const uint32_t b = triangles[f][(k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), static_cast<uint32_t>(f), a < b});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    if (x.lo != y.lo) return x.lo < y.lo;
    if (x.hi != y.hi) return x.hi < y.hi;
    return x.face < y.face;
  });
  return uses;
}

// Calls visit(begin, end) for each run of uses of the same edge.
template <typename Visit>
void for_each_edge(const std::vector<EdgeUse>& uses, Visit visit) {
  for (size_t i = 0; i < uses.size();) {
    size_t j = i + 1;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    visit(i, j);
    i = j;
  }
}

Status check_coordinates(const IndexedMesh& mesh) {
  static const char* const kAxis[] = {"x", "y", "z"};
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    for (int k = 0; k < 3; ++k) {
      const double x = mesh.positions[v][k];
      if (std::isnan(x))
        return invalid("vertex " + str(v) + " has a NaN " + kAxis[k] + " coordinate");
      if (std::isinf(x)) {
        return invalid("vertex " + str(v) + " has an infinite " + kAxis[k] + " coordinate");
      }
    }
  }
  return Status::ok();
}

Status check_indices(const IndexedMesh& mesh) {
  const size_t n = mesh.positions.size();
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (uint32_t v : t) {
      if (v >= n) return vertex_index_error(f, v, n);
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      const uint32_t repeated = t[0] == t[1] || t[0] == t[2] ? t[0] : t[1];
      return invalid("face " + str(f) + " repeats vertex " + str(repeated));
    }
  }
  return Status::ok();
}

// Vertices whose position equals that of another vertex, beyond the first of each position.
size_t count_duplicate_vertices(const std::vector<glm::dvec3>& positions) {
  std::vector<uint32_t> order(positions.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto less = [&positions](uint32_t a, uint32_t b) {
    const glm::dvec3& p = positions[a];
    const glm::dvec3& q = positions[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    return p.z < q.z;
  };
  std::sort(order.begin(), order.end(), less);
  size_t duplicates = 0;
  for (size_t i = 1; i < order.size(); ++i) {
    if (positions[order[i - 1]] == positions[order[i]]) ++duplicates;
  }
  return duplicates;
}

// Zero area to double precision: the cross product vanishes relative to the longest edge.
bool is_degenerate(const IndexedMesh& mesh, const Triangle& t) {
  const glm::dvec3& a = mesh.positions[t[0]];
  const glm::dvec3& b = mesh.positions[t[1]];
  const glm::dvec3& c = mesh.positions[t[2]];
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double longest_sq =
      std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
  return std::sqrt(glm::dot(n, n)) <= 1e-14 * longest_sq;
}

void remove_degenerate_faces(WorkMesh& work, MeshReport& report) {
  std::vector<bool> keep(work.mesh.triangles.size(), true);
  size_t example = 0;
  for (size_t f = keep.size(); f-- > 0;) {
    if (is_degenerate(work.mesh, work.mesh.triangles[f])) {
      keep[f] = false;
      ++report.degenerate_faces_removed;
      example = work.face_origin[f];
    }
  }
  if (report.degenerate_faces_removed == 0) return;
  work.keep_faces(keep);
  report.warnings.push_back("removed " +
                            plural(report.degenerate_faces_removed, "degenerate (zero-area) face",
                                   "degenerate (zero-area) faces") +
                            ", e.g. face " + str(example));
}

// The handlers below always repair the working mesh, so that later checks see the problems
// that remain; without the repair option they also record a refusal, and validation fails
// after the last of them with every kind of problem in one message.

// Faces with the vertex set of an earlier face, in either orientation: a duplicate makes every
// one of its edges non-manifold or wrongly oriented.
void handle_duplicate_faces(WorkMesh& work, bool repair, MeshReport& report,
                            std::vector<std::string>& refusals) {
  const std::vector<Triangle>& triangles = work.mesh.triangles;
  std::vector<std::pair<Triangle, uint32_t>> keys(triangles.size());
  for (size_t f = 0; f < triangles.size(); ++f) {
    Triangle key = triangles[f];
    std::sort(key.begin(), key.end());
    keys[f] = {key, static_cast<uint32_t>(f)};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<bool> keep(triangles.size(), true);
  std::string example;
  for (size_t i = 1; i < keys.size(); ++i) {
    if (keys[i].first != keys[i - 1].first) continue;
    keep[keys[i].second] = false;
    if (report.duplicate_faces++ == 0) {
      const Triangle& t = keys[i].first;
      example = "face " + str(work.face_origin[keys[i].second]) + " repeats face " +
                str(work.face_origin[keys[i - 1].second]) + " (vertices " + str(t[0]) + ", " +
                str(t[1]) + ", " + str(t[2]) + ")";
    }
    while (i + 1 < keys.size() && keys[i + 1].first == keys[i].first) {
      keep[keys[++i].second] = false;
      ++report.duplicate_faces;
    }
  }
  if (report.duplicate_faces == 0) return;
  const std::string what = plural(report.duplicate_faces, "duplicate face", "duplicate faces");
  work.keep_faces(keep);
  report.faces_dropped += report.duplicate_faces;
  if (!repair)
    refusals.push_back(what + ", e.g. " + example);
  else
    report.warnings.push_back("dropped " + what + ", e.g. " + example);
}

// Edges with more than two faces. Repair keeps, per edge, the first face and the first later one
// running the other way (or else the second face), and drops the rest.
void handle_non_manifold_edges(WorkMesh& work, bool repair, MeshReport& report,
                               std::vector<std::string>& refusals) {
  const std::vector<EdgeUse> uses = sorted_edge_uses(work.mesh.triangles);
  std::vector<bool> keep(work.mesh.triangles.size(), true);
  std::string example;
  size_t dropped = 0;
  for_each_edge(uses, [&](size_t begin, size_t end) {
    if (end - begin <= 2) return;
    if (report.non_manifold_edges++ == 0) {
      example =
          edge_name(uses[begin].lo, uses[begin].hi) + " shared by " + str(end - begin) + " faces";
    }
    std::vector<size_t> alive;
    for (size_t i = begin; i < end; ++i) {
      if (keep[uses[i].face]) alive.push_back(i);
    }
    if (alive.size() <= 2) return;
    size_t partner = alive[1];
    for (size_t i : alive) {
      if (uses[i].forward != uses[alive[0]].forward) {
        partner = i;
        break;
      }
    }
    for (size_t i : alive) {
      if (i == alive[0] || i == partner) continue;
      keep[uses[i].face] = false;
      ++dropped;
    }
  });
  if (report.non_manifold_edges == 0) return;
  const std::string what =
      plural(report.non_manifold_edges, "non-manifold edge", "non-manifold edges");
  work.keep_faces(keep);
  report.faces_dropped += dropped;
  if (!repair) {
    refusals.push_back(what + ", e.g. " + example);
  } else {
    report.warnings.push_back("dropped " + plural(dropped, "face", "faces") + " at " + what +
                              ", e.g. " + example);
  }
}

// Neighbour of a face across one of its edges, and whether both faces run the edge the same way
// (then exactly one of them must be flipped).
struct Neighbour {
  uint32_t face = kInvalidIndex;
  bool same_direction = false;
  uint32_t lo = 0, hi = 0;
};

std::vector<std::array<Neighbour, 3>> face_neighbours(const std::vector<Triangle>& triangles) {
  std::vector<std::array<Neighbour, 3>> neighbours(triangles.size());
  std::vector<uint8_t> filled(triangles.size(), 0);
  const std::vector<EdgeUse> uses = sorted_edge_uses(triangles);
  for_each_edge(uses, [&](size_t begin, size_t end) {
    if (end - begin != 2) return;
    const EdgeUse& a = uses[begin];
    const EdgeUse& b = uses[begin + 1];
    const bool same = a.forward == b.forward;
    neighbours[a.face][filled[a.face]++] = {b.face, same, a.lo, a.hi};
    neighbours[b.face][filled[b.face]++] = {a.face, same, a.lo, a.hi};
  });
  return neighbours;
}

// Breadth-first over one component from `seed`, deciding per face whether it must be flipped
// relative to the seed. Fails when some face would need both (a Möbius strip).
Status orient_component(const std::vector<std::array<Neighbour, 3>>& neighbours, uint32_t seed,
                        uint32_t component, const WorkMesh& work, std::vector<int8_t>& flip,
                        std::vector<uint32_t>& members) {
  std::deque<uint32_t> queue{seed};
  flip[seed] = 0;
  members.push_back(seed);
  while (!queue.empty()) {
    const uint32_t f = queue.front();
    queue.pop_front();
    for (const Neighbour& n : neighbours[f]) {
      if (n.face == kInvalidIndex) continue;
      const auto wanted = static_cast<int8_t>(flip[f] ^ (n.same_direction ? 1 : 0));
      if (flip[n.face] < 0) {
        flip[n.face] = wanted;
        members.push_back(n.face);
        queue.push_back(n.face);
      } else if (flip[n.face] != wanted) {
        return invalid("component " + str(component) + " (containing face " +
                       str(work.face_origin[seed]) +
                       ") is not orientable (a Möbius strip or similar): no orientation of faces " +
                       str(work.face_origin[f]) + " and " + str(work.face_origin[n.face]) +
                       " agrees along " + edge_name(n.lo, n.hi));
      }
    }
  }
  return Status::ok();
}

// Makes the orientation consistent within each edge-connected component, flipping the smaller
// of the two face sets that disagree.
Status orient_faces(WorkMesh& work, MeshReport& report) {
  std::vector<Triangle>& triangles = work.mesh.triangles;
  const auto neighbours = face_neighbours(triangles);
  std::vector<int8_t> flip(triangles.size(), -1);
  std::vector<uint32_t> members;
  uint32_t component = 0;
  for (uint32_t seed = 0; seed < triangles.size(); ++seed) {
    if (flip[seed] >= 0) continue;
    members.clear();
    SWW_RETURN_IF_ERROR(orient_component(neighbours, seed, component++, work, flip, members));
    size_t flipped = 0;
    for (uint32_t f : members) flipped += static_cast<size_t>(flip[f]);
    const int8_t reverse = 2 * flipped > members.size() ? 1 : 0;
    for (uint32_t f : members) {
      if (flip[f] == reverse) continue;
      std::swap(triangles[f][1], triangles[f][2]);
      ++report.faces_flipped;
    }
  }
  if (report.faces_flipped > 0) {
    report.warnings.push_back("flipped " + plural(report.faces_flipped, "face", "faces") +
                              " to make the orientation consistent");
  }
  return Status::ok();
}

// Splits the corners of one vertex into fans: corners reachable from each other by swinging.
std::vector<std::vector<uint32_t>> vertex_fans(const CornerTable& table,
                                               const std::vector<uint32_t>& corners,
                                               std::vector<bool>& visited) {
  std::vector<std::vector<uint32_t>> fans;
  for (uint32_t start : corners) {
    if (visited[start]) continue;
    std::vector<uint32_t> fan{start};
    visited[start] = true;
    uint32_t c = table.swing_right(start);
    for (; c != kInvalidIndex && c != start; c = table.swing_right(c)) {
      visited[c] = true;
      fan.push_back(c);
    }
    if (c == kInvalidIndex) {
      for (c = table.swing_left(start); c != kInvalidIndex; c = table.swing_left(c)) {
        visited[c] = true;
        fan.push_back(c);
      }
    }
    fans.push_back(std::move(fan));
  }
  return fans;
}

// Vertices whose faces form several fans (touching cones, bow ties). Repair gives every fan
// after the first its own copy of the vertex. A welded vertex (`joined`) is split so whatever
// the options: the file had its fans apart.
void handle_non_manifold_vertices(WorkMesh& work, const CornerTable& table,
                                  const std::vector<uint8_t>& joined, bool repair,
                                  MeshReport& report, std::vector<std::string>& refusals) {
  const std::vector<uint32_t> bad = table.non_manifold_vertices();
  if (bad.empty()) return;
  std::vector<uint32_t> slot(table.num_vertices(), kInvalidIndex);
  for (size_t i = 0; i < bad.size(); ++i) slot[bad[i]] = static_cast<uint32_t>(i);
  std::vector<std::vector<uint32_t>> corners(bad.size());
  for (uint32_t c = 0; c < table.num_corners(); ++c) {
    if (slot[table.vertex(c)] != kInvalidIndex) corners[slot[table.vertex(c)]].push_back(c);
  }
  std::vector<bool> visited(table.num_corners(), false);
  std::string example;
  size_t welded = 0;
  for (size_t i = 0; i < bad.size(); ++i) {
    const auto fans = vertex_fans(table, corners[i], visited);
    const bool was_welded = bad[i] < joined.size() && joined[bad[i]] != 0;
    welded += was_welded ? 1 : 0;
    if (example.empty() && !was_welded) {
      example = "vertex " + str(bad[i]) + " (" + str(fans.size()) + " fans)";
    }
    for (size_t k = 1; k < fans.size(); ++k) {
      const auto copy = static_cast<uint32_t>(work.mesh.positions.size());
      work.mesh.positions.push_back(work.mesh.positions[bad[i]]);
      for (uint32_t c : fans[k]) work.mesh.triangles[c / 3][c % 3] = copy;
      ++(was_welded ? report.welded_vertices_split : report.vertices_split);
    }
  }
  if (welded > 0) {
    report.warnings.push_back(
        "split " + plural(welded, "welded vertex", "welded vertices") +
        " whose faces meet in several fans (bow ties welding made) into one copy per fan (" +
        plural(report.welded_vertices_split, "vertex", "vertices") + " added)");
  }
  report.non_manifold_vertices = bad.size() - welded;
  if (report.non_manifold_vertices == 0) return;
  const std::string what =
      plural(report.non_manifold_vertices, "non-manifold vertex", "non-manifold vertices");
  if (!repair) {
    refusals.push_back(what + ", e.g. " + example);
    return;
  }
  report.warnings.push_back("split " + what + " into one copy per fan (" +
                            plural(report.vertices_split, "vertex", "vertices") + " added), e.g. " +
                            example);
}

std::string joined_text(const std::vector<std::string>& parts) {
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : "; ") + part;
  return text;
}

void remove_unreferenced_vertices(WorkMesh& work, MeshReport& report) {
  IndexedMesh& mesh = work.mesh;
  std::vector<uint32_t> remap(mesh.positions.size(), kInvalidIndex);
  for (const Triangle& t : mesh.triangles) {
    for (uint32_t v : t) remap[v] = 0;
  }
  uint32_t next = 0;
  for (size_t v = 0; v < remap.size(); ++v) {
    if (remap[v] == kInvalidIndex) continue;
    remap[v] = next;
    mesh.positions[next++] = mesh.positions[v];
  }
  // The vertices welding replaced are the weld's to report.
  const size_t removed = mesh.positions.size() - next;
  report.unreferenced_vertices_removed = removed - std::min(removed, report.vertices_welded);
  if (removed == 0) return;
  mesh.positions.resize(next);
  for (Triangle& t : mesh.triangles) {
    for (uint32_t& v : t) v = remap[v];
  }
  if (report.unreferenced_vertices_removed == 0) return;
  report.warnings.push_back("removed " + plural(report.unreferenced_vertices_removed,
                                                "unreferenced vertex", "unreferenced vertices"));
}

Result<CornerTable> build_table(const IndexedMesh& mesh) {
  return CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.positions.size()));
}

// A count with thousands separators: "1,438".
std::string grouped(size_t n) {
  std::string digits = str(n);
  for (size_t i = digits.size(); i > 3; i -= 3) digits.insert(i - 3, ",");
  return digits;
}

// Welds `mesh` (weld.h) and says what it did; returns which vertices stand for several.
std::vector<uint8_t> weld_and_report(IndexedMesh& mesh, MeshReport& report) {
  WeldResult weld = weld_by_position(mesh);
  report.vertices_welded = weld.vertices_welded;
  report.weld_kept_apart = weld.vertices_kept_apart;
  if (weld.vertices_welded > 0) {
    report.warnings.push_back("welded " + grouped(weld.vertices_welded) +
                              (weld.vertices_welded == 1 ? " seam vertex" : " seam vertices"));
  }
  if (weld.vertices_kept_apart > 0) {
    report.warnings.push_back(
        "kept " + plural(weld.vertices_kept_apart, "vertex", "vertices") +
        " at the position of another apart, where welding would give an edge more than two "
        "faces or make two faces alike");
  }
  return std::move(weld.joined);
}

Result<IndexedMesh> validate_once(IndexedMesh mesh, const ValidateOptions& options,
                                  MeshReport& report) {
  if (mesh.triangles.empty()) return invalid("the mesh has no faces");
  if (mesh.positions.size() >= kInvalidIndex || mesh.triangles.size() >= kInvalidIndex / 3) {
    return invalid("the mesh is too large for 32-bit corner ids");
  }
  // Checks that refuse the input whatever the options.
  SWW_RETURN_IF_ERROR(check_coordinates(mesh));
  SWW_RETURN_IF_ERROR(check_indices(mesh));
  report.duplicate_vertices = count_duplicate_vertices(mesh.positions);
  std::vector<uint8_t> joined;
  if (options.weld && report.duplicate_vertices > 0) {
    joined = weld_and_report(mesh, report);
  } else if (report.duplicate_vertices > 0) {
    report.warnings.push_back(plural(report.duplicate_vertices, "vertex shares", "vertices share") +
                              " the position of another vertex; kept as separate vertices");
  }
  const size_t num_faces = mesh.triangles.size();
  WorkMesh work{std::move(mesh), std::vector<uint32_t>(num_faces)};
  std::iota(work.face_origin.begin(), work.face_origin.end(), 0u);
  // Face-level cleaning, then edge-level, then vertex-level checks.
  remove_degenerate_faces(work, report);
  if (work.mesh.triangles.empty()) return invalid("all faces are degenerate (zero area)");
  std::vector<std::string> refusals;
  handle_duplicate_faces(work, options.repair, report, refusals);
  handle_non_manifold_edges(work, options.repair, report, refusals);
  SWW_RETURN_IF_ERROR(orient_faces(work, report));
  Result<CornerTable> table = build_table(work.mesh);
  if (!table) return Status(StatusCode::kInternal, table.status().message());
  handle_non_manifold_vertices(work, *table, joined, options.repair, report, refusals);
  if (!refusals.empty()) {
    // Nothing was repaired for the caller.
    report.faces_dropped = 0;
    report.vertices_split = 0;
    report.faces_flipped = 0;
    return invalid(joined_text(refusals) + "; rerun with --repair");
  }
  remove_unreferenced_vertices(work, report);
  // The final table, for the topology of what is returned (unchanged unless vertices moved).
  if (report.vertices_split + report.welded_vertices_split > 0 ||
      report.unreferenced_vertices_removed > 0) {
    table = build_table(work.mesh);
    if (!table) return Status(StatusCode::kInternal, table.status().message());
  }
  report.topology = compute_topology(*table);
  return std::move(work.mesh);
}

}  // namespace

Result<IndexedMesh> validate_mesh(IndexedMesh mesh, const ValidateOptions& options,
                                  MeshReport* report_out) {
  MeshReport scratch;
  MeshReport& report = report_out != nullptr ? *report_out : scratch;
  if (report.input_vertices == 0) report.input_vertices = mesh.positions.size();
  if (report.input_triangles == 0) report.input_triangles = mesh.triangles.size();
  if (!options.weld) return validate_once(std::move(mesh), options, report);
  const MeshReport before = report;
  IndexedMesh file_vertices = mesh;
  Result<IndexedMesh> welded = validate_once(std::move(mesh), options, report);
  if (welded || report.vertices_welded == 0 ||
      welded.status().message().find("not orientable") == std::string::npos) {
    return welded;
  }
  // A seam joined with a twist (a Moebius strip cut open): the file's vertices again.
  report = before;
  ValidateOptions unwelded = options;
  unwelded.weld = false;
  Result<IndexedMesh> kept = validate_once(std::move(file_vertices), unwelded, report);
  report.warnings.push_back(
      "kept the file's vertices: welding them would make a component non-orientable");
  return kept;
}

}  // namespace sww
