// Shared by the benchmark programs: large inputs made from the shared models by Loop
// subdivision (OpenMesh's subdivider), e.g. the one-million triangle bunny.
#pragma once

// OpenMesh's subdivider trips g++ 12's -Wmaybe-uninitialized at -O3 inside std::vector (a
// false positive the viewer notes describe); only the benchmarks instantiate it.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww::bench {

// `mesh` after `levels` Loop subdivisions (each multiplies the triangles by four).
inline IndexedMesh subdivided(const IndexedMesh& mesh, int levels) {
  using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;
  Mesh om;
  std::vector<Mesh::VertexHandle> handles;
  for (const glm::dvec3& p : mesh.positions) {
    handles.push_back(om.add_vertex(
        Mesh::Point(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z))));
  }
  for (const Triangle& t : mesh.triangles) om.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
  OpenMesh::Subdivider::Uniform::LoopT<Mesh> loop;
  loop.attach(om);
  loop(static_cast<size_t>(levels));
  loop.detach();
  IndexedMesh out;
  for (auto v : om.vertices()) {
    const auto p = om.point(v);
    out.positions.push_back({p[0], p[1], p[2]});
  }
  for (auto f : om.faces()) {
    Triangle t{};
    size_t k = 0;
    for (auto v : om.fv_range(f)) t[k++] = static_cast<uint32_t>(v.idx());
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace sww::bench

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
