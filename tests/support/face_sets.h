// Faces compared as multisets, for meshes whose faces come in another order or with another
// vertex numbering: each face starts at its smallest vertex (a rotation keeps its orientation).
#pragma once

#include <set>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww::test {

using FaceSet = std::multiset<Triangle>;

// `f` rotated to start at its smallest vertex.
inline Triangle canonical(Triangle f) {
  while (f[0] > f[1] || f[0] > f[2]) f = {f[1], f[2], f[0]};
  return f;
}

inline FaceSet face_set(const std::vector<Triangle>& faces) {
  FaceSet out;
  for (const Triangle& f : faces) out.insert(canonical(f));
  return out;
}

// The faces with vertex v renamed to_input[v] (a decoder's vertex order back to the input's).
inline FaceSet face_set(const std::vector<Triangle>& faces, const std::vector<uint32_t>& to_input) {
  FaceSet out;
  for (const Triangle& f : faces)
    out.insert(canonical({to_input[f[0]], to_input[f[1]], to_input[f[2]]}));
  return out;
}

}  // namespace sww::test
