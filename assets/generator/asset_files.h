// The project's test asset files: which meshes, and their exact bytes (OBJ text, one binary PLY).
//
// Based on the Wavefront OBJ format (v, f with 1-based indices) and the Stanford PLY format.
// Coordinates are rounded to kCoordinateDecimals decimals (the double nearest to n / 10^k) and
// printed with the shortest decimal that reads back to the same double (std::to_chars), so the
// files are identical on every run, short, and round-trip exactly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww::assets {

constexpr int kCoordinateDecimals = 5;

struct AssetFile {
  std::string path;      // relative to assets/, e.g. "torus_g1.obj" or "broken/moebius.obj"
  std::string contents;  // the exact bytes
};

// A generated mesh with the file it is written to; `mesh` holds the rounded coordinates.
struct AssetMesh {
  std::string path;
  IndexedMesh mesh;
};

// The valid meshes (tori of genus 1 to 3, the sphere with 3 holes, two spheres) and the broken
// ones that are still triangle meshes (non-manifold edge, bowtie vertex, Moebius strip).
std::vector<AssetMesh> asset_meshes();

// Every file under assets/, good and broken, in a fixed order.
std::vector<AssetFile> asset_files();

// x rounded to kCoordinateDecimals decimals (no negative zero).
double round_coordinate(double x);

// OBJ text: `comment` lines prefixed with "# ", then v lines, then f lines (1-based).
std::string format_obj(const std::vector<glm::dvec3>& positions,
                       const std::vector<std::vector<uint32_t>>& faces,
                       const std::vector<std::string>& comment);
std::string format_obj(const IndexedMesh& mesh, const std::vector<std::string>& comment);

}  // namespace sww::assets
