// glTF 2.0 writer and reader through tinygltf (Khronos, "glTF 2.0 Specification", sections 3.6
// buffers and accessors, 3.7.2 meshes). Debian ships tinygltf as a shared library built from the
// same header, so no TINYGLTF_IMPLEMENTATION is compiled here; images are never decoded (the
// image loader is replaced by one that skips them).
#include "mesh/gltf_io.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <sstream>

#include "common/file_io.h"
#include "mesh/file_scan.h"
#include "mesh/gltf_internal.h"

namespace sww {
namespace {

using scan::append_little_endian;
using scan::parse_error;
using scan::str;

// A .glb stores chunk lengths in 32 bits and tinygltf reads at most 2^32 - 1 bytes; leave room
// for the JSON chunk and the headers.
constexpr size_t kMaxBufferBytes = std::numeric_limits<uint32_t>::max() - (size_t{1} << 20);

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

// External URIs stay inside the file's folder (tinygltf resolves them against the folder, then
// against the working directory, and takes absolute paths as they are): every path tinygltf
// asks for goes through these callbacks, which refuse absolute URIs, ".." that climbs out and
// symbolic links leading out, and remember why for the message. Images are never needed: they
// are not read (an empty file is handed over), only checked.
struct FolderGuard {
  std::string base;            // as given to tinygltf: the folder, or "." for a bare file name
  std::filesystem::path root;  // its canonical form
  std::string refusal;

  // The URI of `path` relative to the folder, or false when tinygltf built it from its
  // fall-back working directory.
  bool uri_of(const std::string& path, std::string& uri) const {
    const std::string prefix = base.back() == '/' ? base : base + "/";
    if (path.rfind(prefix, 0) != 0) return false;
    uri = path.substr(prefix.size());
    return true;
  }

  bool allowed(const std::string& path) {
    std::string uri;
    if (!uri_of(path, uri)) return false;
    const auto refuse = [this, &uri](const std::string& why) {
      if (refusal.empty()) refusal = "the file refers to '" + uri + "', " + why;
      return false;
    };
    if (!uri.empty() && (uri[0] == '/' || uri[0] == '\\')) {
      return refuse("an absolute path: referenced files must stay in the glTF file's folder");
    }
    int depth = 0;
    for (const auto& part : std::filesystem::path(uri)) {
      depth += part == ".." ? -1 : (part == "." || part.empty() ? 0 : 1);
      if (depth < 0) return refuse("which climbs out of the glTF file's folder");
    }
    std::error_code ec;
    const std::filesystem::path real = std::filesystem::weakly_canonical(path, ec);
    if (ec) return false;
    const auto mismatch = std::mismatch(root.begin(), root.end(), real.begin(), real.end());
    if (mismatch.first != root.end()) {
      return refuse("a symbolic link to '" + real.string() + "', outside the glTF file's folder");
    }
    return true;
  }
};

bool is_image_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* e : {".png", ".jpg", ".jpeg", ".ktx2", ".ktx", ".webp", ".dds", ".basis", ".gif",
                        ".bmp", ".tga", ".hdr"}) {
    if (ext == e) return true;
  }
  return false;
}

bool guarded_exists(const std::string& path, void* user) {
  auto* guard = static_cast<FolderGuard*>(user);
  std::error_code ec;
  return guard->allowed(path) && std::filesystem::is_regular_file(path, ec);
}

std::string unexpanded(const std::string& path, void*) {
  return path;
}

bool guarded_read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                  void* user) {
  auto* guard = static_cast<FolderGuard*>(user);
  if (!guard->allowed(path)) {
    if (err != nullptr) *err = "refused";
    return false;
  }
  if (is_image_path(path)) {
    out->assign(1, 0);
    return true;
  }
  Result<std::vector<uint8_t>> bytes = read_file(path);
  if (!bytes) {
    if (err != nullptr) *err = bytes.status().message();
    return false;
  }
  out->assign(bytes->begin(), bytes->end());
  return true;
}

bool no_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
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
  FolderGuard guard;
  guard.base = std::filesystem::path(path).parent_path().string();
  if (guard.base.empty()) guard.base = ".";
  std::error_code ec;
  guard.root = std::filesystem::weakly_canonical(guard.base, ec);
  std::vector<uint8_t> edited;
  const std::vector<uint8_t>& input =
      gltf::without_draco_indices(bytes, binary, edited) ? edited : bytes;
  const auto length = static_cast<unsigned int>(input.size());
  tinygltf::Model model;
  std::string err, warn;
  bool loaded = false;
  try {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skip_image, nullptr);
    tinygltf::FsCallbacks callbacks;
    callbacks.FileExists = guarded_exists;
    callbacks.ExpandFilePath = unexpanded;
    callbacks.ReadWholeFile = guarded_read;
    callbacks.WriteWholeFile = no_write;
    callbacks.user_data = &guard;
    loader.SetFsCallbacks(callbacks);
    loaded =
        binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, input.data(), length, guard.base)
               : loader.LoadASCIIFromString(&model, &err, &warn,
                                            reinterpret_cast<const char*>(input.data()), length,
                                            guard.base);
  } catch (const std::exception& e) {
    return parse_error(std::string("tinygltf: ") + e.what());
  }
  if (!guard.refusal.empty()) return Status(StatusCode::kUnsupported, guard.refusal);
  if (!loaded) {
    const std::string why = one_line(err.empty() ? warn : err);
    return parse_error("not a valid glTF " + std::string(binary ? "binary" : "JSON") + " file" +
                       (why.empty() ? "" : ": " + why));
  }
  if (!warn.empty()) warnings.push_back("glTF: " + one_line(warn));
  return gltf::scene_soup(model, warnings);
}

}  // namespace sww
