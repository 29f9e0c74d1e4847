// Retiling helpers for the codec tests that need a retiling of a synthetic mesh.
#pragma once

#include <gtest/gtest.h>

#include <cstring>

#include "retile/retiler.h"

namespace sww::test {

// M retiled at about `triangles` triangles with 8 angle bits; an empty result, with a test
// failure, when it does not retile.
inline RetileResult retile_or_die(const IndexedMesh& mesh, double triangles) {
  RetileOptions options;
  options.angle_bits = 8;
  options.edge_length = edge_length_for_triangles(mesh, triangles);
  Result<RetileResult> r = retile(mesh, options);
  EXPECT_TRUE(r.is_ok()) << r.status().message();
  return r.is_ok() ? std::move(*r) : RetileResult{};
}

// Whether two meshes have the same faces and every position bit for bit.
inline bool same_mesh(const IndexedMesh& a, const IndexedMesh& b) {
  return a.triangles == b.triangles && a.positions.size() == b.positions.size() &&
         std::memcmp(a.positions.data(), b.positions.data(),
                     a.positions.size() * sizeof(glm::dvec3)) == 0;
}

}  // namespace sww::test
