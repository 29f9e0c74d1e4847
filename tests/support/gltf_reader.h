// Reading back the glTF files the project writes, with tinygltf alone (not through load_mesh()),
// so that the tests check the files as any glTF consumer sees them. Only for the single
// TRIANGLES primitive our writer emits; other files fail the test with a message.
#pragma once

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "mesh/indexed_mesh.h"

namespace sww::test {

struct GltfFile {
  tinygltf::Model model;
  std::vector<std::array<float, 3>> positions;
  std::vector<Triangle> triangles;
};

// The elements of accessor `index`, tightly packed or strided, as T (little-endian host).
template <typename T>
std::vector<T> gltf_elements(const tinygltf::Model& model, int index, size_t components) {
  const tinygltf::Accessor& a = model.accessors.at(static_cast<size_t>(index));
  const tinygltf::BufferView& view = model.bufferViews.at(static_cast<size_t>(a.bufferView));
  const std::vector<unsigned char>& data = model.buffers.at(static_cast<size_t>(view.buffer)).data;
  const size_t element = sizeof(T) * components;
  const size_t stride = view.byteStride != 0 ? view.byteStride : element;
  std::vector<T> out(a.count * components);
  for (size_t i = 0; i < a.count; ++i) {
    const size_t at = view.byteOffset + a.byteOffset + i * stride;
    EXPECT_LE(at + element, data.size());
    if (at + element > data.size()) return {};
    std::memcpy(&out[i * components], &data[at], element);
  }
  return out;
}

// Loads `path` (.glb when `binary`) with tinygltf and decodes its first primitive.
inline bool read_gltf_file(const std::string& path, bool binary, GltfFile& file) {
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromFile(&file.model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&file.model, &err, &warn, path);
  EXPECT_TRUE(ok) << path << ": " << err;
  EXPECT_TRUE(warn.empty()) << warn;
  if (!ok || file.model.meshes.size() != 1 || file.model.meshes[0].primitives.size() != 1) {
    ADD_FAILURE() << path << ": expected one mesh with one primitive";
    return false;
  }
  const tinygltf::Primitive& primitive = file.model.meshes[0].primitives[0];
  const int position = primitive.attributes.at("POSITION");
  const std::vector<float> xyz = gltf_elements<float>(file.model, position, 3);
  for (size_t v = 0; v + 2 < xyz.size(); v += 3)
    file.positions.push_back({xyz[v], xyz[v + 1], xyz[v + 2]});
  std::vector<uint32_t> indices;
  const int type = file.model.accessors.at(static_cast<size_t>(primitive.indices)).componentType;
  if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    for (uint16_t i : gltf_elements<uint16_t>(file.model, primitive.indices, 1))
      indices.push_back(i);
  } else {
    EXPECT_EQ(type, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    indices = gltf_elements<uint32_t>(file.model, primitive.indices, 1);
  }
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    file.triangles.push_back({indices[i], indices[i + 1], indices[i + 2]});
  }
  return true;
}

// `positions` rounded to float, as glTF stores them.
inline std::vector<std::array<float, 3>> float_positions(const std::vector<glm::dvec3>& positions) {
  std::vector<std::array<float, 3>> out;
  out.reserve(positions.size());
  for (const glm::dvec3& p : positions) {
    out.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
  }
  return out;
}

}  // namespace sww::test
