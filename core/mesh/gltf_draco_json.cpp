// The JSON edit that lets tinygltf (2.7, built without Draco) load KHR_draco_mesh_compression
// files: it refuses a primitive whose indices accessor has no bufferView, which is how Draco
// files are written (the faces are in the Draco bitstream). Such primitives lose their
// "indices" member before tinygltf sees them; gltf_draco.cpp takes the faces from Draco.
// Kept apart from the files that include tiny_gltf.h, which bundles its own JSON parser.
#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>

#include "mesh/gltf_io.h"

namespace sww::gltf {
namespace {

// Removes "indices" from each primitive with the Draco extension; false if there is none.
bool drop_draco_indices(nlohmann::json& j) {
  bool changed = false;
  if (!j.is_object() || !j.contains("meshes") || !j["meshes"].is_array()) return false;
  for (auto& mesh : j["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) {
      continue;
    }
    for (auto& p : mesh["primitives"]) {
      if (!p.is_object() || !p.contains("extensions") || !p["extensions"].is_object()) continue;
      if (!p["extensions"].contains("KHR_draco_mesh_compression")) continue;
      changed = p.erase("indices") > 0 || changed;
    }
  }
  return changed;
}

uint32_t get_u32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
         static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24;
}

void put_u32(uint8_t* p, uint32_t v) {
  for (int k = 0; k < 4; ++k) p[k] = static_cast<uint8_t>(v >> (8 * k));
}

}  // namespace

bool without_draco_indices(const std::vector<uint8_t>& bytes, bool binary,
                           std::vector<uint8_t>& out) {
  static const char kName[] = "KHR_draco_mesh_compression";
  if (std::search(bytes.begin(), bytes.end(), kName, kName + sizeof(kName) - 1) == bytes.end()) {
    return false;
  }
  // A .glb: 12-byte header, then the JSON chunk (length, type, text), then the rest.
  size_t begin = 0, end = bytes.size();
  if (binary) {
    if (bytes.size() < 20) return false;
    const uint32_t length = get_u32(bytes.data() + 12);
    if (length > bytes.size() - 20) return false;
    begin = 20;
    end = 20 + length;
  }
  nlohmann::json j =
      nlohmann::json::parse(bytes.begin() + static_cast<std::ptrdiff_t>(begin),
                            bytes.begin() + static_cast<std::ptrdiff_t>(end), nullptr, false);
  if (j.is_discarded() || !drop_draco_indices(j)) return false;
  std::string text = j.dump();
  if (!binary) {
    out.assign(text.begin(), text.end());
    return true;
  }
  text.resize((text.size() + 3) / 4 * 4, ' ');
  out.assign(bytes.begin(), bytes.begin() + 20);
  out.insert(out.end(), text.begin(), text.end());
  out.insert(out.end(), bytes.begin() + static_cast<std::ptrdiff_t>(end), bytes.end());
  put_u32(out.data() + 12, static_cast<uint32_t>(text.size()));
  put_u32(out.data() + 8, static_cast<uint32_t>(out.size()));
  return true;
}

}  // namespace sww::gltf
