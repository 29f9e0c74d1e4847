// KHR_draco_mesh_compression primitives decoded through libdraco (the extension's
// specification: the bufferView holds a Draco mesh whose attribute of the given unique id is
// POSITION, already dequantized to floats by the decoder; its faces are the triangles).
#include <draco/compression/decode.h>

#include "mesh/file_scan.h"
#include "mesh/gltf_internal.h"

namespace sww::gltf {

using scan::parse_error;
using scan::str;

Result<DecodedPrimitive> decode_draco(BufferViews& views, const tinygltf::Value& extension) {
  const std::string name = "KHR_draco_mesh_compression";
  if (!extension.IsObject() || !extension.Has("bufferView") || !extension.Has("attributes") ||
      !extension.Get("attributes").Has("POSITION")) {
    return parse_error(name + " lacks its bufferView or its POSITION attribute");
  }
  Result<BufferViews::Bytes> bytes = views.get(extension.Get("bufferView").GetNumberAsInt());
  if (!bytes) return bytes.status().with_context(name);
  const int id = extension.Get("attributes").Get("POSITION").GetNumberAsInt();
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes->data), bytes->size);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) {
    return parse_error(name + ": Draco cannot decode the bufferView (" +
                       decoded.status().error_msg_string() + ")");
  }
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  const draco::PointAttribute* position =
      id >= 0 ? mesh->GetAttributeByUniqueId(static_cast<uint32_t>(id)) : nullptr;
  if (position == nullptr || position->num_components() != 3) {
    return parse_error(name + ": the Draco mesh has no 3-component attribute " +
                       std::to_string(id));
  }
  DecodedPrimitive out;
  out.positions.resize(mesh->num_points());
  for (draco::PointIndex p(0); p < mesh->num_points(); ++p) {
    float v[3] = {0, 0, 0};
    if (!position->ConvertValue<float, 3>(position->mapped_index(p), v)) {
      return parse_error(name + ": point " + str(p.value()) + " has no position");
    }
    out.positions[p.value()] = glm::dvec3(v[0], v[1], v[2]);
  }
  out.indices.reserve(3 * static_cast<size_t>(mesh->num_faces()));
  for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f) {
    for (const draco::PointIndex& p : mesh->face(f)) {
      if (p.value() >= mesh->num_points()) {
        return parse_error(name + ": face " + str(f.value()) + " uses point " + str(p.value()));
      }
      out.indices.push_back(p.value());
    }
  }
  return out;
}

}  // namespace sww::gltf
