// What the glTF reader's files share (internal to mesh/; gltf_io.h is the interface): the
// bytes of buffer views, meshopt-decoded where they carry EXT_meshopt_compression
// (gltf_accessors.cpp), accessors read as numbers (float, or integer and normalized under
// KHR_mesh_quantization; sparse substitution applied), Draco-compressed primitives
// (gltf_draco.cpp) and the scene walk that turns them into one soup (gltf_scene.cpp).
// Only these files and gltf_io.cpp include tiny_gltf.h.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <glm/vec3.hpp>
#include <map>
#include <string>
#include <vector>

#include "common/status.h"
#include "mesh/polygon_soup.h"

namespace sww::gltf {

// The bytes of bufferViews: a view of its buffer, or, for a view with EXT_meshopt_compression,
// the bytes meshoptimizer decodes from the compressed range (decoded once, kept here).
class BufferViews {
 public:
  explicit BufferViews(const tinygltf::Model& model) : model_(model) {}
  struct Bytes {
    const unsigned char* data = nullptr;
    size_t size = 0;
    size_t stride = 0;  // the view's byteStride (0: tightly packed)
  };
  Result<Bytes> get(int index);

 private:
  Result<Bytes> decode_meshopt(int index, const tinygltf::Value& extension);

  const tinygltf::Model& model_;
  std::map<int, std::vector<unsigned char>> decoded_;
};

// The `components` numbers of each element of accessor `index`, element after element, as
// doubles: floats widened, integers as they are or, when normalized, scaled to [-1, 1] or
// [0, 1] (glTF 3.11). Sparse substitutions are applied; an accessor without a bufferView is
// zeros. Fails with kParseError for ranges outside their views and kUnsupported for types the
// reader does not take; `what` names the accessor's use ("POSITION", "indices").
Result<std::vector<double>> read_accessor(const tinygltf::Model& model, BufferViews& views,
                                          int index, int components, const std::string& what);

// A decoded KHR_draco_mesh_compression primitive: positions and triangle corners.
struct DecodedPrimitive {
  std::vector<glm::dvec3> positions;
  std::vector<uint32_t> indices;
};

// Decodes the Draco bitstream the extension object `extension` of a primitive names (its
// bufferView and the POSITION attribute's id). kParseError when Draco refuses the data.
Result<DecodedPrimitive> decode_draco(BufferViews& views, const tinygltf::Value& extension);

// The triangles of every triangle primitive of every mesh the scene places (gltf_scene.cpp).
Result<PolygonSoup> scene_soup(const tinygltf::Model& model, std::vector<std::string>& warnings);

}  // namespace sww::gltf
