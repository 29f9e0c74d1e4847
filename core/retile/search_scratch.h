// Scratch memory for the retiler's searches over M (floods, breadth-first and Dijkstra
// searches): per-element stamps, so that starting a search costs nothing and no search allocates
// per call once the buffers have grown with M.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "retile/surface.h"

namespace sww::retiling {

struct SearchScratch {
  // An element is "seen" by the current search when its stamp equals the search's stamp.
  std::vector<uint32_t> vertex_stamp, face_stamp, edge_stamp;
  uint32_t stamp = 0;
  // Dijkstra: tentative distances, valid where tentative_stamp equals the search's stamp.
  std::vector<uint32_t> tentative_stamp;
  std::vector<double> tentative;
  std::vector<std::pair<double, int>> heap;

  // A fresh stamp, with the buffers grown to cover every element of `mesh`.
  uint32_t next(const SurfaceMesh& mesh) {
    if (vertex_stamp.size() < mesh.n_vertices()) vertex_stamp.resize(mesh.n_vertices() * 2, 0);
    if (face_stamp.size() < mesh.n_faces()) face_stamp.resize(mesh.n_faces() * 2, 0);
    if (edge_stamp.size() < mesh.n_edges()) edge_stamp.resize(mesh.n_edges() * 2, 0);
    return ++stamp;
  }
};

}  // namespace sww::retiling
