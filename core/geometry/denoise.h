// The denoiser: a last decoding step (after the lift and the sharpener) that removes the noise
// the angle quantization leaves in M' while keeping its creases, with one code in the header.
//
// Each C tip lies within half an angle step of M, h·π/2^k, on a random side, so that even where
// M is flat the decoded vertices scatter about its plane; on CAD parts that scatter is most of
// the error away from the sharp edges. The step filters the face normals and then moves the
// vertices to fit them, as feature-preserving mesh denoisers do:
//  - Y. Zheng, H. Fu, O. K.-C. Au and C.-L. Tai, "Bilateral normal filtering for mesh
//    denoising" (IEEE TVCG 2011): each face normal becomes the area-weighted mean of the normals
//    of the faces around it, weighted by how close each normal is to its own, so that normals
//    across a crease do not mix;
//  - X. Sun, P. L. Rosin, R. R. Martin and F. C. Langbein, "Fast and effective feature-preserving
//    mesh denoising" (IEEE TVCG 2007): each vertex then moves by the mean over its faces of
//    n_f (n_f · (c_f - x)), towards the planes through the face centroids c_f with the filtered
//    normals n_f, a few times.
// Here the neighbours of a face are the faces at its three corners (the faces sharing an edge
// come twice, itself is counted once), and the range weight is the biweight
// (1 - |n_f - n_g|² / σ²)² for |n_f - n_g| < σ, else 0, so that no exp() is needed.
//
// The code (1..255) packs σ = 0.1 · (code & 15) (1..15, 0 is invalid), the normal iterations
// 1 + ((code >> 4) & 3) and the vertex iterations kDenoiseVertexIterations[code >> 6].
//
// Plain IEEE double arithmetic in the order of the triangle list (sqrt the only function, FP
// contraction off), so that the result is the same on every platform. Faces of zero area have
// no normal and weigh nothing; a vertex with no face does not move.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww {

constexpr int kDenoiseVertexIterations[4] = {3, 5, 10, 20};

struct DenoiseParams {
  double sigma = 0;  // the range weight's cut-off on |n_f - n_g|
  int normal_iterations = 0;
  int vertex_iterations = 0;
};

// Whether a header code is one (1..255 with a non-zero σ nibble).
inline bool valid_denoise_code(uint8_t code) {
  return (code & 15) != 0;
}
// The parameters of a valid code.
DenoiseParams denoise_params(uint8_t code);
// The code of σ in tenths 1..15, normal iterations 1..4 and a vertex-iterations index 0..3.
constexpr uint8_t denoise_code(int sigma_tenths, int normal_iterations, int vertex_index) {
  return static_cast<uint8_t>(sigma_tenths | (normal_iterations - 1) << 4 | vertex_index << 6);
}

// Filters the face normals of `triangles` and moves `positions` to fit them; code 0 (or an
// invalid one) leaves them.
void denoise_mesh(std::vector<glm::dvec3>& positions, const std::vector<Triangle>& triangles,
                  uint8_t code);

}  // namespace sww
