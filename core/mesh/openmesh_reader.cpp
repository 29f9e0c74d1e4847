// An OpenMesh BaseImporter that records vertices and polygons into a PolygonSoup and ignores
// everything else (normals, colours, texture coordinates, half-edge construction).
#include "mesh/openmesh_reader.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <exception>
#include <filesystem>
#include <mutex>
#include <sstream>

namespace sww {
namespace {

namespace om = OpenMesh;

class SoupImporter final : public om::IO::BaseImporter {
 public:
  explicit SoupImporter(PolygonSoup& soup) : soup_(soup) {}

  om::VertexHandle add_vertex(const om::Vec3f& p) override {
    return add_vertex(om::Vec3d(p[0], p[1], p[2]));
  }
  om::VertexHandle add_vertex(const om::Vec3d& p) override {
    soup_.positions.emplace_back(p[0], p[1], p[2]);
    return om::VertexHandle(static_cast<int>(soup_.positions.size() - 1));
  }
  om::VertexHandle add_vertex() override { return add_vertex(om::Vec3d(0.0, 0.0, 0.0)); }
  void set_point(om::VertexHandle v, const om::Vec3f& p) override {
    if (v.is_valid() && static_cast<size_t>(v.idx()) < soup_.positions.size()) {
      soup_.positions[static_cast<size_t>(v.idx())] = glm::dvec3(p[0], p[1], p[2]);
    }
  }
  om::FaceHandle add_face(const VHandles& corners) override {
    for (const om::VertexHandle& v : corners) soup_.corners.push_back(v.idx());
    soup_.polygon_start.push_back(soup_.corners.size());
    return om::FaceHandle(static_cast<int>(soup_.num_polygons() - 1));
  }
  size_t n_vertices() const override { return soup_.positions.size(); }
  size_t n_faces() const override { return soup_.num_polygons(); }
  size_t n_edges() const override { return 0; }
  // Deliberately ignores reserve(): readers pass header counts unchecked (and overflowed).
  void reserve(unsigned int, unsigned int, unsigned int) override {}

  // Half-edge construction (used by the OM format only) is not supported.
  om::HalfedgeHandle add_edge(om::VertexHandle, om::VertexHandle) override {
    return om::HalfedgeHandle();
  }
  om::FaceHandle add_face(om::HalfedgeHandle) override { return om::FaceHandle(); }

  // Attributes we do not keep.
  void add_face_texcoords(om::FaceHandle, om::VertexHandle,
                          const std::vector<om::Vec2f>&) override {}
  void add_face_texcoords(om::FaceHandle, om::VertexHandle,
                          const std::vector<om::Vec3f>&) override {}
  void set_face_texindex(om::FaceHandle, int) override {}
  void set_halfedge(om::VertexHandle, om::HalfedgeHandle) override {}
  void set_normal(om::VertexHandle, const om::Vec3f&) override {}
  void set_normal(om::VertexHandle, const om::Vec3d&) override {}
  void set_color(om::VertexHandle, const om::Vec3uc&) override {}
  void set_color(om::VertexHandle, const om::Vec4uc&) override {}
  void set_color(om::VertexHandle, const om::Vec3f&) override {}
  void set_color(om::VertexHandle, const om::Vec4f&) override {}
  void set_texcoord(om::VertexHandle, const om::Vec2f&) override {}
  void set_texcoord(om::VertexHandle, const om::Vec3f&) override {}
  void set_status(om::VertexHandle, const om::Attributes::StatusInfo&) override {}
  void set_next(om::HalfedgeHandle, om::HalfedgeHandle) override {}
  void set_face(om::HalfedgeHandle, om::FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(om::HalfedgeHandle, const om::Vec2f&) override {}
  void set_texcoord(om::HalfedgeHandle, const om::Vec3f&) override {}
  void set_status(om::HalfedgeHandle, const om::Attributes::StatusInfo&) override {}
  void set_color(om::EdgeHandle, const om::Vec3uc&) override {}
  void set_color(om::EdgeHandle, const om::Vec4uc&) override {}
  void set_color(om::EdgeHandle, const om::Vec3f&) override {}
  void set_color(om::EdgeHandle, const om::Vec4f&) override {}
  void set_status(om::EdgeHandle, const om::Attributes::StatusInfo&) override {}
  void set_normal(om::FaceHandle, const om::Vec3f&) override {}
  void set_normal(om::FaceHandle, const om::Vec3d&) override {}
  void set_color(om::FaceHandle, const om::Vec3uc&) override {}
  void set_color(om::FaceHandle, const om::Vec4uc&) override {}
  void set_color(om::FaceHandle, const om::Vec3f&) override {}
  void set_color(om::FaceHandle, const om::Vec4f&) override {}
  void set_status(om::FaceHandle, const om::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  PolygonSoup& soup_;
};

// Mutes OpenMesh's error stream for the lifetime of the object.
class MuteOpenMesh {
 public:
  MuteOpenMesh() : was_enabled_(::omerr().is_enabled()) { ::omerr().disable(); }
  ~MuteOpenMesh() {
    if (was_enabled_) ::omerr().enable();
  }
  MuteOpenMesh(const MuteOpenMesh&) = delete;
  MuteOpenMesh& operator=(const MuteOpenMesh&) = delete;

 private:
  bool was_enabled_;
};

// One read through OpenMesh's IOManager: from the file at `path`, or, when `text` is given, from
// that text with `path`'s extension.
Result<PolygonSoup> read_serialised(const std::string& path, const std::string* text) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  PolygonSoup soup;
  SoupImporter importer(soup);
  om::IO::Options options;  // positions and faces only; no custom properties
  bool ok = false;
  try {
    const MuteOpenMesh mute;
    if (text != nullptr) {
      std::istringstream stream(*text);
      const std::string ext = std::filesystem::path(path).extension().string();
      ok = om::IO::IOManager().read(stream, ext.empty() ? ext : ext.substr(1), importer, options);
    } else {
      ok = om::IO::IOManager().read(path, importer, options);
    }
  } catch (const std::exception& e) {
    return Status(StatusCode::kParseError, std::string("OpenMesh's reader failed: ") + e.what());
  }
  if (!ok) return Status(StatusCode::kParseError, "OpenMesh's reader could not read the file");
  return soup;
}

}  // namespace

Result<PolygonSoup> read_with_openmesh(const std::string& path) {
  return read_serialised(path, nullptr);
}

Result<PolygonSoup> read_text_with_openmesh(const std::string& path, const std::string& text) {
  return read_serialised(path, &text);
}

}  // namespace sww
