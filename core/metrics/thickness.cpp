// The thickness map: cone rays against one TriangleBvh and their median (see thickness.h for
// the method and its sources).
#include "metrics/thickness.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>
#include <thread>
#include <utility>

#include "metrics/triangle_bvh.h"

namespace sww {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGoldenAngle = 2.39996322972865332;  // pi (3 - sqrt(5)), in radians
// Hits nearer than this fraction of the bounding box diagonal are the ray's own start (the
// triangles around a vertex, which it touches at t = 0 up to rounding).
constexpr double kSelfHitRel = 1e-9;
constexpr uint32_t kMaxRays = 1025;
// Vertices per chunk of work handed to a thread.
constexpr size_t kChunkVertices = 1024;

Status check_options(const ThicknessOptions& options) {
  if (options.rays < 1 || options.rays > kMaxRays) {
    return Status(StatusCode::kInvalidArgument, "thickness: " + std::to_string(options.rays) +
                                                    " rays per point, expected 1 to " +
                                                    std::to_string(kMaxRays));
  }
  if (!(options.cone_degrees >= 0 && options.cone_degrees < 90)) {
    return Status(StatusCode::kInvalidArgument,
                  "thickness: the cone's half-angle must be in [0, 90) degrees");
  }
  return Status::ok();
}

// Two unit vectors completing `n` (unit) to an orthonormal frame, chosen by n alone.
std::pair<glm::dvec3, glm::dvec3> frame_of(const glm::dvec3& n) {
  const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(n, helper));
  return {u, glm::cross(n, u)};
}

// The median over the cone of rays around `inward` (unit) from `origin`; misses count as
// +infinity. `lengths` is scratch space.
double cone_median(const TriangleBvh& bvh, const glm::dvec3& origin, const glm::dvec3& inward,
                   uint32_t skip_face, const ThicknessOptions& options,
                   std::vector<double>* lengths) {
  const auto [u, w] = frame_of(inward);
  const double one_minus_cos = 1.0 - std::cos(options.cone_degrees * kPi / 180.0);
  const double t_min = kSelfHitRel * glm::distance(bvh.bounds_min(), bvh.bounds_max());
  lengths->clear();
  for (uint32_t i = 0; i < options.rays; ++i) {
    // Ray 0 along the axis, then a spiral of equal solid angles out to the cone's rim.
    const double cos_theta =
        i == 0 ? 1.0 : 1.0 - one_minus_cos * (i - 0.5) / static_cast<double>(options.rays - 1);
    const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
    const double phi = kGoldenAngle * static_cast<double>(i);
    Ray ray;
    ray.origin = origin;
    ray.direction =
        glm::normalize(cos_theta * inward + sin_theta * (std::cos(phi) * u + std::sin(phi) * w));
    ray.t_min = t_min;
    ray.skip_face = skip_face;
    lengths->push_back(bvh.intersect(ray, RayFacing::kAway).t);
  }
  const size_t middle = (lengths->size() - 1) / 2;
  std::nth_element(lengths->begin(), lengths->begin() + static_cast<std::ptrdiff_t>(middle),
                   lengths->end());
  return (*lengths)[middle];
}

// Area-weighted vertex normals (the sum of the incident triangles' cross products), not
// normalized; zero for an unused vertex.
std::vector<glm::dvec3> area_normals(const IndexedMesh& mesh) {
  std::vector<glm::dvec3> normals(mesh.positions.size(), glm::dvec3(0.0));
  for (const Triangle& t : mesh.triangles) {
    const glm::dvec3 n = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                    mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (uint32_t v : t) normals[v] += n;
  }
  return normals;
}

// Runs work(begin, end) over [0, count) in chunks on up to `threads` threads, the caller's
// included; each vertex's value depends on nothing but the vertex, so the split does not matter.
template <class Work>
void for_chunks(size_t count, uint32_t threads, const Work& work) {
  const size_t chunks = (count + kChunkVertices - 1) / kChunkVertices;
  const size_t used = std::max<size_t>(1, std::min<size_t>(threads, chunks));
  auto run = [&](size_t first_chunk) {
    for (size_t c = first_chunk; c < chunks; c += used) {
      work(c * kChunkVertices, std::min(count, (c + 1) * kChunkVertices));
    }
  };
  std::vector<std::thread> pool;
  for (size_t k = 1; k < used; ++k) pool.emplace_back(run, k);
  run(0);
  for (std::thread& t : pool) t.join();
}

}  // namespace

Result<std::vector<double>> thickness_map(const IndexedMesh& mesh,
                                          const ThicknessOptions& options) {
  SWW_RETURN_IF_ERROR(check_options(options));
  Result<TriangleBvh> bvh = TriangleBvh::build(mesh);
  if (!bvh.is_ok()) return bvh.status();
  return thickness_map(mesh, *bvh, options);
}

Result<std::vector<double>> thickness_map(const IndexedMesh& mesh, const TriangleBvh& bvh,
                                          const ThicknessOptions& options) {
  SWW_RETURN_IF_ERROR(check_options(options));
  if (bvh.num_triangles() != mesh.triangles.size()) {
    return Status(StatusCode::kInvalidArgument,
                  "thickness: the BVH holds " + std::to_string(bvh.num_triangles()) +
                      " triangles, the mesh " + std::to_string(mesh.triangles.size()));
  }
  const std::vector<glm::dvec3> normals = area_normals(mesh);
  std::vector<double> thickness(mesh.positions.size(), kNoThickness);
  const uint32_t threads =
      options.num_threads > 0 ? options.num_threads : std::thread::hardware_concurrency();
  for_chunks(mesh.positions.size(), threads, [&](size_t begin, size_t end) {
    std::vector<double> lengths;
    lengths.reserve(options.rays);
    for (size_t v = begin; v < end; ++v) {
      const double length = glm::length(normals[v]);
      if (!(length > 0) || !std::isfinite(length)) continue;
      thickness[v] = cone_median(bvh, mesh.positions[v], -normals[v] / length, kInvalidIndex,
                                 options, &lengths);
    }
  });
  return thickness;
}

double thickness_at(const TriangleBvh& bvh, const glm::dvec3& point, uint32_t face,
                    const ThicknessOptions& options) {
  if (face >= bvh.num_triangles() || !check_options(options).is_ok()) return kNoThickness;
  const std::array<glm::dvec3, 3> c = bvh.triangle(face);
  const glm::dvec3 n = glm::cross(c[1] - c[0], c[2] - c[0]);
  const double length = glm::length(n);
  if (!(length > 0) || !std::isfinite(length)) return kNoThickness;
  const glm::dvec3 origin = closest_point_on_triangle(point, c[0], c[1], c[2]);
  std::vector<double> lengths;
  lengths.reserve(options.rays);
  return cone_median(bvh, origin, -n / length, face, options, &lengths);
}

}  // namespace sww
