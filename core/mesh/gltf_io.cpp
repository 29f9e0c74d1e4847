// glTF 2.0 writer and reader through tinygltf (Khronos, "glTF 2.0 Specification", sections 3.6
// buffers and accessors, 3.7.2 meshes). Debian ships tinygltf as a shared library built from the
// same header, so no TINYGLTF_IMPLEMENTATION is compiled here; images are never decoded (the
// image loader is replaced by one that skips them).
#include "mesh/gltf_io.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "mesh/file_scan.h"

namespace sww {
namespace {

using scan::append_little_endian;
using scan::parse_error;
using scan::str;

// A .glb stores chunk lengths in 32 bits and tinygltf reads at most 2^32 - 1 bytes; leave room
// for the JSON chunk and the headers.
constexpr size_t kMaxBufferBytes = std::numeric_limits<uint32_t>::max() - (size_t{1} << 20);

// A little-endian unsigned integer of 1 to 4 bytes.
uint32_t get_little_endian(const unsigned char* p, size_t bytes) {
  return static_cast<uint32_t>(scan::read_uint(p, bytes, false));
}

float get_float(const unsigned char* p) {
  const uint32_t bits = get_little_endian(p, 4);
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

// ---------------------------------------------------------------------------------------------
// Writing

// The model's single buffer: float positions, then the indices (4-byte aligned, since the
// positions take 12 bytes per vertex), padded to a multiple of 4.
std::vector<unsigned char> pack_buffer(const IndexedMesh& mesh, bool short_indices,
                                       size_t& index_offset) {
  index_offset = 12 * mesh.num_vertices();
  const size_t index_bytes = 3 * mesh.num_triangles() * (short_indices ? 2 : 4);
  const size_t padded = (index_offset + index_bytes + 3) / 4 * 4;
  std::vector<unsigned char> data;
  data.reserve(padded);
  for (const glm::dvec3& p : mesh.positions) {
    for (int k = 0; k < 3; ++k) append_little_endian(data, static_cast<float>(p[k]));
  }
  for (const Triangle& t : mesh.triangles) {
    for (uint32_t v : t) {
      if (short_indices) {
        append_little_endian(data, static_cast<uint16_t>(v));
      } else {
        append_little_endian(data, v);
      }
    }
  }
  data.resize(padded, 0);
  return data;
}

tinygltf::Accessor position_accessor(const IndexedMesh& mesh) {
  tinygltf::Accessor a;
  a.bufferView = 0;
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = TINYGLTF_TYPE_VEC3;
  a.count = mesh.num_vertices();
  // Bounds of the values stored, that is of the positions rounded to float.
  a.minValues.assign(3, std::numeric_limits<double>::infinity());
  a.maxValues.assign(3, -std::numeric_limits<double>::infinity());
  for (const glm::dvec3& p : mesh.positions) {
    for (int k = 0; k < 3; ++k) {
      const double x = static_cast<double>(static_cast<float>(p[k]));
      const size_t i = static_cast<size_t>(k);
      a.minValues[i] = std::min(a.minValues[i], x);
      a.maxValues[i] = std::max(a.maxValues[i], x);
    }
  }
  return a;
}

tinygltf::BufferView buffer_view(size_t offset, size_t length, int target) {
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = length;
  view.target = target;
  return view;
}

tinygltf::Model build_model(const IndexedMesh& mesh) {
  // The largest index value of each type is primitive restart, which glTF forbids.
  const bool short_indices = mesh.num_vertices() <= std::numeric_limits<uint16_t>::max();
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "SwingWrapper";
  size_t index_offset = 0;
  tinygltf::Buffer buffer;
  buffer.data = pack_buffer(mesh, short_indices, index_offset);
  const size_t index_bytes = 3 * mesh.num_triangles() * (short_indices ? 2 : 4);
  model.bufferViews.push_back(buffer_view(0, index_offset, TINYGLTF_TARGET_ARRAY_BUFFER));
  model.bufferViews.push_back(
      buffer_view(index_offset, index_bytes, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER));
  model.buffers.push_back(std::move(buffer));
  model.accessors.push_back(position_accessor(mesh));
  tinygltf::Accessor indices;
  indices.bufferView = 1;
  indices.componentType =
      short_indices ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  indices.type = TINYGLTF_TYPE_SCALAR;
  indices.count = 3 * mesh.num_triangles();
  model.accessors.push_back(indices);
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = 0;
  primitive.indices = 1;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);
  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

// ---------------------------------------------------------------------------------------------
// Reading

bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

// tinygltf's messages end in newlines and may hold several lines: one line, "; "-separated.
std::string one_line(const std::string& text) {
  std::string out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    if (!out.empty()) out += "; ";
    out += line;
  }
  return out;
}

// Where the `count` elements of an accessor start, and the distance between them.
struct AccessorData {
  const unsigned char* data = nullptr;
  size_t stride = 0;
  size_t count = 0;
};

Result<AccessorData> accessor_data(const tinygltf::Model& model, int index, size_t element_size) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    return parse_error("accessor " + std::to_string(index) + " does not exist (the file has " +
                       str(model.accessors.size()) + ")");
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
  const std::string name = "accessor " + std::to_string(index);
  if (a.sparse.isSparse) return Status(StatusCode::kUnsupported, name + " is sparse");
  if (a.bufferView < 0 || static_cast<size_t>(a.bufferView) >= model.bufferViews.size()) {
    return Status(StatusCode::kUnsupported,
                  name + " has no valid bufferView (" + std::to_string(a.bufferView) + ")");
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(a.bufferView)];
  const std::string view_name = "bufferView " + std::to_string(a.bufferView);
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size()) {
    return parse_error(view_name + " refers to buffer " + std::to_string(view.buffer) + " of " +
                       str(model.buffers.size()));
  }
  const std::vector<unsigned char>& buffer = model.buffers[static_cast<size_t>(view.buffer)].data;
  if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset) {
    return parse_error(view_name + " (bytes " + str(view.byteOffset) + " + " +
                       str(view.byteLength) + ") runs past the " + str(buffer.size()) +
                       " bytes of buffer " + std::to_string(view.buffer));
  }
  const size_t stride = view.byteStride != 0 ? view.byteStride : element_size;
  if (stride < element_size) {
    return parse_error(view_name + " has a byteStride of " + str(stride) + ", less than the " +
                       str(element_size) + " bytes of an element of " + name);
  }
  if (a.count == 0) return parse_error(name + " has no elements");
  const size_t avail = a.byteOffset <= view.byteLength ? view.byteLength - a.byteOffset : 0;
  if (avail < element_size || (a.count - 1) > (avail - element_size) / stride) {
    return parse_error(name + " (" + str(a.count) + " elements of " + str(element_size) +
                       " bytes from byte " + str(a.byteOffset) + ") runs past the " +
                       str(view.byteLength) + " bytes of " + view_name);
  }
  return AccessorData{buffer.data() + view.byteOffset + a.byteOffset, stride, a.count};
}

// Appends the vertices of a POSITION accessor to `soup`.
Status read_positions(const tinygltf::Model& model, int index, PolygonSoup& soup) {
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.type != TINYGLTF_TYPE_VEC3) {
    return Status(StatusCode::kUnsupported,
                  "POSITION accessor " + std::to_string(index) + " is not FLOAT VEC3");
  }
  Result<AccessorData> data = accessor_data(model, index, 12);
  if (!data) return data.status();
  soup.positions.reserve(soup.positions.size() + data->count);
  for (size_t v = 0; v < data->count; ++v) {
    const unsigned char* p = data->data + v * data->stride;
    soup.positions.emplace_back(get_float(p), get_float(p + 4), get_float(p + 8));
  }
  return Status::ok();
}

// The primitive's vertex indices (0, 1, ... when it has none), checked against `num_vertices`.
Result<std::vector<uint32_t>> read_indices(const tinygltf::Model& model,
                                           const tinygltf::Primitive& primitive,
                                           size_t num_vertices) {
  std::vector<uint32_t> indices;
  if (primitive.indices < 0) {
    indices.resize(num_vertices);
    for (size_t i = 0; i < num_vertices; ++i) indices[i] = static_cast<uint32_t>(i);
    return indices;
  }
  if (static_cast<size_t>(primitive.indices) >= model.accessors.size()) {
    return parse_error("indices accessor " + std::to_string(primitive.indices) + " does not exist");
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(primitive.indices)];
  const size_t bytes = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                       : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                       : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                   : 0;
  if (bytes == 0 || a.type != TINYGLTF_TYPE_SCALAR) {
    return parse_error("indices accessor " + std::to_string(primitive.indices) +
                       " is not an unsigned byte, short or int SCALAR");
  }
  Result<AccessorData> data = accessor_data(model, primitive.indices, bytes);
  if (!data) return data.status();
  indices.resize(data->count);
  for (size_t i = 0; i < data->count; ++i) {
    indices[i] = get_little_endian(data->data + i * data->stride, bytes);
    if (indices[i] >= num_vertices) {
      return Status(StatusCode::kInvalidMesh, "index " + str(i) + " is " + str(indices[i]) +
                                                  ", beyond the " + str(num_vertices) +
                                                  " vertices of its POSITION accessor");
    }
  }
  return indices;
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

// Appends the triangles of one primitive, whose vertices start at `base` in the soup. Returns
// the number of triangles dropped for repeating a vertex (strips join their runs with such).
Result<size_t> read_triangles(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                              size_t base, size_t num_vertices, PolygonSoup& soup) {
  Result<std::vector<uint32_t>> indices = read_indices(model, primitive, num_vertices);
  if (!indices) return indices.status();
  const size_t n = indices->size();
  if (primitive.mode == TINYGLTF_MODE_TRIANGLES && n % 3 != 0) {
    return parse_error(str(n) + " indices for TRIANGLES, not a multiple of 3");
  }
  size_t dropped = 0;
  size_t corner[3];
  for (size_t i = 0; triangle_corners(primitive.mode, n, i, corner); ++i) {
    const uint32_t a = (*indices)[corner[0]], b = (*indices)[corner[1]], c = (*indices)[corner[2]];
    if (a == b || b == c || a == c) {
      ++dropped;
      continue;
    }
    for (uint32_t v : {a, b, c}) soup.corners.push_back(static_cast<int64_t>(base + v));
    soup.polygon_start.push_back(soup.corners.size());
  }
  return dropped;
}

bool is_triangle_mode(int mode) {
  return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
         mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

// Appends one triangle primitive; a POSITION accessor already read (by another primitive of
// the file) is not read again, so that such primitives share their vertices.
Result<size_t> read_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                              std::map<int, size_t>& first_vertex, PolygonSoup& soup) {
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) return parse_error("no POSITION attribute");
  const int accessor = position->second;
  if (accessor < 0 || static_cast<size_t>(accessor) >= model.accessors.size()) {
    return parse_error("POSITION accessor " + std::to_string(accessor) + " does not exist");
  }
  auto [it, added] = first_vertex.emplace(accessor, soup.positions.size());
  if (added) SWW_RETURN_IF_ERROR(read_positions(model, accessor, soup));
  const size_t count = model.accessors[static_cast<size_t>(accessor)].count;
  return read_triangles(model, primitive, it->second, count, soup);
}

// Every triangle primitive of every mesh, in file order.
Result<PolygonSoup> model_soup(const tinygltf::Model& model, std::vector<std::string>& warnings) {
  if (!model.extensionsRequired.empty()) {
    std::string names;
    for (const std::string& e : model.extensionsRequired) names += (names.empty() ? "" : ", ") + e;
    return Status(StatusCode::kUnsupported, "the file requires the extensions " + names);
  }
  if (model.asset.version.rfind("2.", 0) != 0) {
    return Status(StatusCode::kUnsupported,
                  "glTF version '" + model.asset.version + "' (expected 2.x)");
  }
  PolygonSoup soup;
  std::map<int, size_t> first_vertex;  // POSITION accessor -> its first vertex in the soup
  size_t skipped = 0, dropped = 0;
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    const std::vector<tinygltf::Primitive>& primitives = model.meshes[m].primitives;
    for (size_t p = 0; p < primitives.size(); ++p) {
      if (!is_triangle_mode(primitives[p].mode)) {
        ++skipped;
        continue;
      }
      Result<size_t> d = read_primitive(model, primitives[p], first_vertex, soup);
      if (!d) return d.status().with_context("mesh " + str(m) + " primitive " + str(p));
      dropped += *d;
    }
  }
  const std::string skipped_text =
      "skipped " + str(skipped) + " primitives of points, lines or an unknown mode";
  if (soup.num_polygons() == 0) {
    return Status(StatusCode::kInvalidMesh,
                  "the file has no triangles" + (skipped > 0 ? " (" + skipped_text + ")" : ""));
  }
  if (skipped > 0) warnings.push_back(skipped_text);
  if (dropped > 0) {
    warnings.push_back("dropped " + str(dropped) + " triangles that repeat a vertex");
  }
  return soup;
}

}  // namespace

Result<std::vector<uint8_t>> encode_gltf(const IndexedMesh& mesh, bool binary) {
  if (mesh.triangles.empty()) {
    return Status(StatusCode::kInvalidArgument, "a glTF mesh needs at least one triangle");
  }
  const size_t bytes = 12 * mesh.num_vertices() + 12 * mesh.num_triangles();
  if (bytes > kMaxBufferBytes) {
    return Status(StatusCode::kInvalidArgument,
                  "the mesh needs " + str(bytes) + " bytes, beyond glTF's 32-bit sizes");
  }
  try {
    const tinygltf::Model model = build_model(mesh);
    std::ostringstream stream;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/!binary, binary)) {
      return Status(StatusCode::kIoError, "tinygltf could not serialise the mesh");
    }
    const std::string text = std::move(stream).str();
    return std::vector<uint8_t>(text.begin(), text.end());
  } catch (const std::exception& e) {
    return Status(StatusCode::kIoError, std::string("serialising glTF: ") + e.what());
  }
}

Result<PolygonSoup> read_gltf(const std::string& path, const std::vector<uint8_t>& bytes,
                              bool binary, std::vector<std::string>& warnings) {
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
    return Status(StatusCode::kUnsupported, "glTF files beyond 4 GiB are not supported");
  }
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  const auto length = static_cast<unsigned int>(bytes.size());
  tinygltf::Model model;
  std::string err, warn;
  bool loaded = false;
  try {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skip_image, nullptr);
    loaded = binary
                 ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), length, base_dir)
                 : loader.LoadASCIIFromString(&model, &err, &warn,
                                              reinterpret_cast<const char*>(bytes.data()), length,
                                              base_dir);
  } catch (const std::exception& e) {
    return parse_error(std::string("tinygltf: ") + e.what());
  }
  if (!loaded) {
    const std::string why = one_line(err.empty() ? warn : err);
    return parse_error("not a valid glTF " + std::string(binary ? "binary" : "JSON") + " file" +
                       (why.empty() ? "" : ": " + why));
  }
  if (!warn.empty()) warnings.push_back("glTF: " + one_line(warn));
  return model_soup(model, warnings);
}

}  // namespace sww
