// A glTF scene as one triangle soup (Khronos, "glTF 2.0 Specification", 3.5 scenes and node
// transforms, 3.7.2 meshes and primitive modes): the default scene's nodes (or every root node
// when there is none) are walked down the node tree, and each node's mesh is placed by the
// product of the transforms above it, each placement a component of its own. Extensions the
// file requires are taken (compression, quantization), ignored with a note (those that do not
// change positions) or refused by name.
#include <algorithm>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "mesh/file_scan.h"
#include "mesh/gltf_internal.h"

namespace sww::gltf {
namespace {

using scan::parse_error;
using scan::str;

// Required extensions the reader decodes.
bool is_decoded_extension(const std::string& name) {
  return name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression" ||
         name == "KHR_mesh_quantization";
}

// Required extensions that change materials, textures, lights or metadata, never positions.
bool is_ignorable_extension(const std::string& name) {
  static const char* const kPrefixes[] = {"KHR_materials_", "KHR_texture_",   "EXT_texture_",
                                          "KHR_lights_",    "EXT_lights_",    "MSFT_texture_",
                                          "KHR_xmp",        "EXT_materials_", "ADOBE_materials_"};
  return std::any_of(std::begin(kPrefixes), std::end(kPrefixes),
                     [&name](const char* p) { return name.rfind(p, 0) == 0; });
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

Status check_required_extensions(const tinygltf::Model& model, std::vector<std::string>& warnings) {
  std::vector<std::string> ignored, refused;
  for (const std::string& e : model.extensionsRequired) {
    if (is_decoded_extension(e)) continue;
    (is_ignorable_extension(e) ? ignored : refused).push_back(e);
  }
  if (!refused.empty()) {
    return Status(StatusCode::kUnsupported,
                  "the file requires the extension" + std::string(refused.size() > 1 ? "s " : " ") +
                      joined(refused) + ", which the reader does not support");
  }
  if (!ignored.empty()) {
    warnings.push_back("ignored the required extension" +
                       std::string(ignored.size() > 1 ? "s " : " ") + joined(ignored) +
                       " (materials, textures or lights: positions are unchanged)");
  }
  return Status::ok();
}

// A node's own transform: its matrix (column-major), else translation * rotation * scale.
glm::dmat4 local_transform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) {
    m[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
  }
  if (node.rotation.size() == 4) {
    // glTF stores x, y, z, w; glm's constructor takes w first.
    const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    m = m * glm::mat4_cast(glm::normalize(q));
  }
  if (node.scale.size() == 3) {
    for (int k = 0; k < 3; ++k) m[k] *= node.scale[static_cast<size_t>(k)];
  }
  return m;
}

struct Placement {
  int mesh = -1;
  glm::dmat4 transform{1.0};
  bool identity = true;
};

// The roots of the scene that is read: the default scene's nodes, or every node no other node
// lists as a child.
std::vector<int> scene_roots(const tinygltf::Model& model) {
  const int s = model.defaultScene;
  if (s >= 0 && static_cast<size_t>(s) < model.scenes.size()) {
    return model.scenes[static_cast<size_t>(s)].nodes;
  }
  std::vector<uint8_t> is_child(model.nodes.size(), 0);
  for (const tinygltf::Node& n : model.nodes) {
    for (int c : n.children) {
      if (c >= 0 && static_cast<size_t>(c) < is_child.size()) is_child[static_cast<size_t>(c)] = 1;
    }
  }
  std::vector<int> roots;
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    if (is_child[i] == 0) roots.push_back(static_cast<int>(i));
  }
  return roots;
}

// Every mesh placement of the scene, depth first. Each node is entered at most once (glTF's
// nodes form a forest), which bounds the walk by the node count.
Result<std::vector<Placement>> placements(const tinygltf::Model& model) {
  std::vector<Placement> out;
  if (model.nodes.empty()) {
    // No scene at all: every mesh once, as stored.
    for (size_t m = 0; m < model.meshes.size(); ++m) out.push_back({static_cast<int>(m)});
    return out;
  }
  std::vector<uint8_t> entered(model.nodes.size(), 0);
  std::vector<std::pair<int, Placement>> stack;
  for (int root : scene_roots(model)) stack.push_back({root, Placement{}});
  std::reverse(stack.begin(), stack.end());
  while (!stack.empty()) {
    auto [index, parent] = stack.back();
    stack.pop_back();
    if (index < 0 || static_cast<size_t>(index) >= model.nodes.size()) {
      return parse_error("node " + std::to_string(index) + " does not exist");
    }
    if (entered[static_cast<size_t>(index)]++ != 0) {
      return parse_error("node " + std::to_string(index) +
                         " is reached twice (a cycle, or a second parent)");
    }
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(index)];
    Placement here = parent;
    const bool moves = node.matrix.size() == 16 || !node.translation.empty() ||
                       !node.rotation.empty() || !node.scale.empty();
    if (moves) {
      here.transform = parent.transform * local_transform(node);
      here.identity = here.transform == glm::dmat4(1.0);
    }
    here.mesh = node.mesh;
    if (node.mesh >= 0) out.push_back(here);
    for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) {
      stack.push_back({*c, here});
    }
  }
  return out;
}

// Triangle i of a primitive of `mode` over `n` indices (spec 3.7.2.1), or false past the end.
bool triangle_corners(int mode, size_t n, size_t i, size_t corner[3]) {
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (3 * i + 2 >= n) return false;
    for (size_t k = 0; k < 3; ++k) corner[k] = 3 * i + k;
    return true;
  }
  if (i + 2 >= n) return false;
  if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    corner[0] = i;
    corner[1] = i + 1 + i % 2;
    corner[2] = i + 2 - i % 2;
  } else {
    corner[0] = i + 1;
    corner[1] = i + 2;
    corner[2] = 0;
  }
  return true;
}

bool is_triangle_mode(int mode) {
  return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
         mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

// The primitive's vertex indices (0, 1, ... when it has none), checked against `num_vertices`.
Result<std::vector<uint32_t>> read_indices(const tinygltf::Model& model, BufferViews& views,
                                           const tinygltf::Primitive& primitive,
                                           size_t num_vertices) {
  std::vector<uint32_t> indices;
  if (primitive.indices < 0) {
    indices.resize(num_vertices);
    for (size_t i = 0; i < num_vertices; ++i) indices[i] = static_cast<uint32_t>(i);
    return indices;
  }
  const auto& accessors = model.accessors;
  if (static_cast<size_t>(primitive.indices) < accessors.size()) {
    const tinygltf::Accessor& a = accessors[static_cast<size_t>(primitive.indices)];
    const int t = a.componentType;
    if (a.type != TINYGLTF_TYPE_SCALAR || (t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                           t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                           t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
      return parse_error("indices accessor " + std::to_string(primitive.indices) +
                         " is not an unsigned byte, short or int SCALAR");
    }
  }
  Result<std::vector<double>> values = read_accessor(model, views, primitive.indices, 1, "indices");
  if (!values) return values.status();
  indices.resize(values->size());
  for (size_t i = 0; i < values->size(); ++i) {
    if ((*values)[i] >= static_cast<double>(num_vertices)) {
      return Status(StatusCode::kInvalidMesh,
                    "index " + str(i) + " is " + str(static_cast<uint64_t>((*values)[i])) +
                        ", beyond the " + str(num_vertices) + " vertices of its POSITION accessor");
    }
    indices[i] = static_cast<uint32_t>((*values)[i]);
  }
  return indices;
}

// The positions and indices of one primitive: from its Draco extension or its accessors.
Result<DecodedPrimitive> primitive_data(const tinygltf::Model& model, BufferViews& views,
                                        const tinygltf::Primitive& primitive) {
  const auto draco = primitive.extensions.find("KHR_draco_mesh_compression");
  if (draco != primitive.extensions.end()) return decode_draco(views, draco->second);
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) return parse_error("no POSITION attribute");
  const int index = position->second;
  if (index >= 0 && static_cast<size_t>(index) < model.accessors.size() &&
      model.accessors[static_cast<size_t>(index)].type != TINYGLTF_TYPE_VEC3) {
    return Status(StatusCode::kUnsupported,
                  "POSITION accessor " + std::to_string(index) +
                      " is not FLOAT VEC3 (nor an integer VEC3 of KHR_mesh_quantization)");
  }
  Result<std::vector<double>> xyz = read_accessor(model, views, index, 3, "POSITION");
  if (!xyz) return xyz.status();
  DecodedPrimitive out;
  out.positions.resize(xyz->size() / 3);
  for (size_t v = 0; v < out.positions.size(); ++v) {
    out.positions[v] = glm::dvec3((*xyz)[3 * v], (*xyz)[3 * v + 1], (*xyz)[3 * v + 2]);
  }
  Result<std::vector<uint32_t>> indices =
      read_indices(model, views, primitive, out.positions.size());
  if (!indices) return indices.status();
  out.indices = std::move(indices).value();
  return out;
}

struct SoupCounts {
  size_t skipped = 0;  // primitives of points, lines or an unknown mode
  size_t dropped = 0;  // triangles that repeat a vertex (strips join their runs with such)
};

// Appends one primitive placed by `placement`; a mirroring transform reverses the triangles so
// that they keep facing outwards.
Status append_primitive(const tinygltf::Model& model, BufferViews& views,
                        const tinygltf::Primitive& primitive, const Placement& placement,
                        PolygonSoup& soup, SoupCounts& counts) {
  Result<DecodedPrimitive> data = primitive_data(model, views, primitive);
  if (!data) return data.status();
  const size_t base = soup.positions.size();
  for (const glm::dvec3& p : data->positions) {
    soup.positions.push_back(
        placement.identity ? p : glm::dvec3(placement.transform * glm::dvec4(p, 1)));
  }
  const bool mirrored = glm::determinant(placement.transform) < 0;
  const std::vector<uint32_t>& indices = data->indices;
  if (primitive.mode == TINYGLTF_MODE_TRIANGLES && indices.size() % 3 != 0) {
    return parse_error(str(indices.size()) + " indices for TRIANGLES, not a multiple of 3");
  }
  size_t corner[3];
  for (size_t i = 0; triangle_corners(primitive.mode, indices.size(), i, corner); ++i) {
    uint32_t a = indices[corner[0]], b = indices[corner[1]], c = indices[corner[2]];
    if (a == b || b == c || a == c) {
      ++counts.dropped;
      continue;
    }
    if (mirrored) std::swap(b, c);
    for (uint32_t v : {a, b, c}) soup.corners.push_back(static_cast<int64_t>(base + v));
    soup.polygon_start.push_back(soup.corners.size());
  }
  return Status::ok();
}

}  // namespace

Result<PolygonSoup> scene_soup(const tinygltf::Model& model, std::vector<std::string>& warnings) {
  SWW_RETURN_IF_ERROR(check_required_extensions(model, warnings));
  if (model.asset.version.rfind("2.", 0) != 0) {
    return Status(StatusCode::kUnsupported,
                  "glTF version '" + model.asset.version + "' (expected 2.x)");
  }
  Result<std::vector<Placement>> placed = placements(model);
  if (!placed) return placed.status();
  PolygonSoup soup;
  BufferViews views(model);
  SoupCounts counts;
  for (const Placement& placement : *placed) {
    if (placement.mesh < 0 || static_cast<size_t>(placement.mesh) >= model.meshes.size()) {
      return parse_error("mesh " + std::to_string(placement.mesh) + " does not exist");
    }
    const auto m = static_cast<size_t>(placement.mesh);
    const std::vector<tinygltf::Primitive>& primitives = model.meshes[m].primitives;
    for (size_t p = 0; p < primitives.size(); ++p) {
      if (!is_triangle_mode(primitives[p].mode)) {
        ++counts.skipped;
        continue;
      }
      const Status s = append_primitive(model, views, primitives[p], placement, soup, counts);
      if (!s.is_ok()) return s.with_context("mesh " + str(m) + " primitive " + str(p));
    }
  }
  const std::string skipped_text =
      "skipped " + str(counts.skipped) + " primitives of points, lines or an unknown mode";
  if (soup.num_polygons() == 0) {
    return Status(
        StatusCode::kInvalidMesh,
        "the file has no triangles" + (counts.skipped > 0 ? " (" + skipped_text + ")" : ""));
  }
  if (counts.skipped > 0) warnings.push_back(skipped_text);
  if (counts.dropped > 0) {
    warnings.push_back("dropped " + str(counts.dropped) + " triangles that repeat a vertex");
  }
  if (placed->size() > 1) warnings.push_back("placed " + str(placed->size()) + " mesh instances");
  return soup;
}

}  // namespace sww::gltf
