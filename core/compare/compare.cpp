// Decimation + Draco baseline and the measured SwingWrapper side of the comparison (compare.h).
#include "compare/compare.h"

// OpenMesh's properties push default-constructed (uninitialized) vectors; GCC warns inside its
// templates (as in retile/surface.h).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "codec/stream_decoder.h"
#include "metrics/surface_distance.h"

namespace sww {
namespace {

struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using DecimationMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

Result<MeasuredMesh> measure(const IndexedMesh& reference, const IndexedMesh& test, size_t bytes) {
  Result<SurfaceDistance> d = measure_surface_distance(reference, test);
  if (!d.is_ok()) return d.status();
  MeasuredMesh m;
  m.bytes = bytes;
  m.triangles = test.num_triangles();
  m.vertices = test.num_vertices();
  m.l2_pct = d->symmetric.rms_pct;
  m.hausdorff_pct = d->symmetric.max_pct;
  return m;
}

}  // namespace

Result<IndexedMesh> decimate_quadric(const IndexedMesh& mesh, size_t target_vertices) {
  DecimationMesh m;
  std::vector<DecimationMesh::VertexHandle> handles;
  handles.reserve(mesh.num_vertices());
  for (const glm::dvec3& p : mesh.positions) {
    handles.push_back(m.add_vertex(DecimationMesh::Point(p.x, p.y, p.z)));
  }
  for (size_t f = 0; f < mesh.num_triangles(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (!m.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid()) {
      return Status(StatusCode::kInvalidMesh,
                    "decimation: OpenMesh refuses face " + std::to_string(f));
    }
  }
  using Decimater = OpenMesh::Decimater::DecimaterT<DecimationMesh>;
  // Face normals first, so that the normal-flip module finds them instead of computing them
  // with a warning on OpenMesh's log.
  m.request_face_normals();
  m.update_face_normals();
  Decimater decimater(m);
  OpenMesh::Decimater::ModQuadricT<DecimationMesh>::Handle quadric;
  decimater.add(quadric);
  decimater.module(quadric).unset_max_err();
  // A collapse that turns a face's normal by 90 degrees or more is refused: without it the
  // decimater folds thin parts over (fandisk at 2-4 KB: ten times the error).
  OpenMesh::Decimater::ModNormalFlippingT<DecimationMesh>::Handle no_flips;
  decimater.add(no_flips);
  if (!decimater.initialize()) {
    return Status(StatusCode::kInternal, "decimation: the decimater did not initialize");
  }
  decimater.decimate_to(target_vertices);
  m.garbage_collection();
  IndexedMesh out;
  out.positions.reserve(m.n_vertices());
  for (const auto v : m.vertices()) {
    const DecimationMesh::Point& p = m.point(v);
    out.positions.emplace_back(p[0], p[1], p[2]);
  }
  out.triangles.reserve(m.n_faces());
  for (const auto f : m.faces()) {
    Triangle t{};
    size_t k = 0;
    for (const auto v : m.fv_range(f)) {
      if (k < 3) t[k] = static_cast<uint32_t>(v.idx());
      ++k;
    }
    if (k == 3) out.triangles.push_back(t);
  }
  return out;
}

Result<DracoEncoding> draco_encode(const IndexedMesh& mesh, int quantization_bits,
                                   int compression_level) {
  if (quantization_bits < 1 || quantization_bits > 30 || compression_level < 0 ||
      compression_level > 10) {
    return Status(StatusCode::kInvalidArgument, "draco: invalid quantization or level");
  }
  // Positions and faces only, as a mesh with one point per vertex.
  draco::Mesh dm;
  dm.set_num_points(static_cast<uint32_t>(mesh.num_vertices()));
  draco::GeometryAttribute position;
  position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false,
                sizeof(float) * 3, 0);
  const int att = dm.AddAttribute(position, true, static_cast<uint32_t>(mesh.num_vertices()));
  draco::PointAttribute* pa = dm.attribute(att);
  for (size_t v = 0; v < mesh.num_vertices(); ++v) {
    const float value[3] = {static_cast<float>(mesh.positions[v].x),
                            static_cast<float>(mesh.positions[v].y),
                            static_cast<float>(mesh.positions[v].z)};
    pa->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(v)), value);
  }
  for (const Triangle& t : mesh.triangles) {
    dm.AddFace({draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});
  }
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, quantization_bits);
  encoder.SetSpeedOptions(10 - compression_level, 10 - compression_level);
  encoder.SetEncodingMethod(draco::MESH_EDGEBREAKER_ENCODING);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(dm, &buffer);
  if (!status.ok()) {
    return Status(StatusCode::kInternal, std::string("draco encode: ") + status.error_msg());
  }
  DracoEncoding out;
  out.bytes.assign(buffer.data(), buffer.data() + buffer.size());
  // Decode it back, to measure what a receiver gets.
  draco::DecoderBuffer in;
  in.Init(buffer.data(), buffer.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&in);
  if (!decoded.ok()) {
    return Status(StatusCode::kInternal,
                  std::string("draco decode: ") + decoded.status().error_msg());
  }
  const std::unique_ptr<draco::Mesh> dmesh = std::move(decoded).value();
  const draco::PointAttribute* dpos = dmesh->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (dpos == nullptr) return Status(StatusCode::kInternal, "draco decode: no positions");
  out.decoded.positions.resize(dmesh->num_points());
  for (uint32_t p = 0; p < dmesh->num_points(); ++p) {
    float value[3] = {0, 0, 0};
    dpos->GetMappedValue(draco::PointIndex(p), value);
    out.decoded.positions[p] = glm::dvec3(value[0], value[1], value[2]);
  }
  out.decoded.triangles.reserve(dmesh->num_faces());
  for (uint32_t f = 0; f < dmesh->num_faces(); ++f) {
    const draco::Mesh::Face& face = dmesh->face(draco::FaceIndex(f));
    out.decoded.triangles.push_back({face[0].value(), face[1].value(), face[2].value()});
  }
  return out;
}

Result<BaselineResult> baseline_at_budget(const IndexedMesh& mesh, size_t budget_bytes,
                                          int min_bits, int max_bits) {
  const auto budget = static_cast<double>(budget_bytes);
  std::optional<BaselineResult> best;
  // A first guess of the vertex count from about 2 q bits per vertex, refined per q from the
  // bytes each try gives (Draco's size is close to affine in the vertex count).
  double guess = budget * 8 / (2.0 * min_bits + 2);
  for (int q = min_bits; q <= max_bits; ++q) {
    size_t fitted = 0;
    std::optional<DracoEncoding> fit;
    double n = std::min(guess, static_cast<double>(mesh.num_vertices()));
    for (int attempt = 0; attempt < 5 && n >= 4; ++attempt) {
      const auto target = static_cast<size_t>(n);
      Result<IndexedMesh> decimated = decimate_quadric(mesh, target);
      if (!decimated.is_ok()) return decimated.status();
      Result<DracoEncoding> encoded = draco_encode(*decimated, q);
      if (!encoded.is_ok()) return encoded.status();
      const auto bytes = static_cast<double>(encoded->bytes.size());
      if (bytes <= budget && target > fitted) {
        fitted = target;
        fit = std::move(*encoded);
      }
      // Aim 1% under the budget; stop once within 3% under it.
      if (bytes <= budget && bytes >= 0.97 * budget) break;
      if (target >= mesh.num_vertices() && bytes <= budget) break;
      n = std::min(n * (0.99 * budget) / bytes, static_cast<double>(mesh.num_vertices()));
      if (fit && n <= static_cast<double>(fitted)) break;
    }
    if (!fit) continue;
    guess = static_cast<double>(fitted) * (q < max_bits ? 0.9 : 1.0);
    Result<MeasuredMesh> m = measure(mesh, fit->decoded, fit->bytes.size());
    if (!m.is_ok()) return m.status();
    if (!best || m->l2_pct < best->measured.l2_pct) {
      BaselineResult r;
      r.measured = *m;
      r.quantization_bits = q;
      r.decimation_vertices = fitted;
      best = r;
    }
  }
  if (!best) {
    return Status(StatusCode::kInvalidArgument,
                  "baseline: no decimation fits in " + std::to_string(budget_bytes) + " bytes");
  }
  return *best;
}

Result<SwingWrapperMeasured> swingwrapper_at_size(const IndexedMesh& mesh, size_t target_bytes,
                                                  const SwingWrapperEncodeSettings& settings,
                                                  const std::function<bool()>& cancelled) {
  TargetSizeOptions options;
  options.target_bytes = target_bytes;
  Result<TargetSizeResult> r = encode_to_size(mesh, settings, options, {}, cancelled);
  if (!r.is_ok()) return r.status();
  // Measure what the decoder returns, not the encoder's copy.
  Result<IndexedMesh> decoded = decode_swg(r->best.file);
  if (!decoded.is_ok()) return decoded.status();
  Result<MeasuredMesh> m = measure(mesh, *decoded, r->best.file.size());
  if (!m.is_ok()) return m.status();
  SwingWrapperMeasured out;
  out.measured = *m;
  out.edge_length = r->best.stats.edge_length;
  out.angle_bits = r->best.stats.angle_bits;
  out.within_tolerance = r->within_tolerance;
  return out;
}

Result<MixedMeasured> mixed_at_size(const IndexedMesh& mesh, size_t target_bytes,
                                    MixedEncodeSettings settings) {
  settings.size.target_bytes = target_bytes;
  Result<MixedEncoding> r = encode_mixed(mesh, settings);
  if (!r.is_ok()) return r.status();
  Result<MeasuredMesh> m = measure(mesh, r->decoded, r->file.size());
  if (!m.is_ok()) return m.status();
  MixedMeasured out;
  out.measured = *m;
  for (const PartReport& p : r->parts) {
    if (!out.modes.empty()) out.modes += '+';
    out.modes += encode_mode_name(p.chosen);
  }
  if (r->retiling && r->parts.size() == 1 && r->parts[0].retile.ok) {
    const TargetSizeResult& t = *r->retiling;
    Result<IndexedMesh> decoded = decode_swg(t.best.file);
    if (!decoded.is_ok()) return decoded.status();
    Result<MeasuredMesh> rm = measure(mesh, *decoded, t.best.file.size());
    if (!rm.is_ok()) return rm.status();
    SwingWrapperMeasured sw;
    sw.measured = *rm;
    sw.edge_length = t.best.stats.edge_length;
    sw.angle_bits = t.best.stats.angle_bits;
    sw.within_tolerance = t.within_tolerance;
    out.retiled = sw;
  }
  return out;
}

}  // namespace sww
