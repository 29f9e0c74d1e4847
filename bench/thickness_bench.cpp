// The thickness map (metrics/thickness.h): the largest L it predicts (retile/length_prediction.h)
// and what it costs.
//
//   sww_thickness_bench table [NAME...]  per model: the genus, thickness quantile and measured
//                                        share of the component that sets the prediction, its
//                                        thickness and size limits, the prediction, the largest
//                                        L find_largest_length() finds (12 retilings from the L
//                                        of 1,000 triangles) and their ratio; the CAD parts,
//                                        the tori and the shared models, or the named ones
//                                        (file names without .obj)
//   sww_thickness_bench cost [MESH]      the map's time on the bunny (or MESH) against one
//                                        retiling at the L that `encode --size 4000` picks
//
// Each model runs in a child process with a time limit (SWW_BENCH_SECONDS, default 300), so
// that a search that runs long is reported as such. It prints figures and never fails on one.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_support.h"
#include "metrics/thickness.h"
#include "metrics/triangle_bvh.h"
#include "retile/length_prediction.h"
#include "sww.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Model {
  std::string name;
  std::string path;
};

std::vector<Model> all_models() {
  const std::string assets = SWW_ASSETS_DIR;
  std::vector<Model> models;
  for (const char* n :
       {"bracket_g4", "chamfered_box", "fan_cylinder", "lattice_g16", "plate_g20", "plate_g22",
        "sliver_slab", "thin_plate_g12", "torus_chain", "torus_chain_g10"}) {
    models.push_back({n, assets + "/cad/" + n + ".obj"});
  }
  for (const char* n : {"torus_g1", "torus_g2", "torus_g3", "sphere_3holes", "two_spheres"}) {
    models.push_back({n, assets + "/" + n + ".obj"});
  }
  for (const char* n : {"alligator", "beetle-alt", "fandisk", "glmark2-bunny", "rocker-arm", "spot",
                        "stanford-bunny", "suzanne", "teapot"}) {
    models.push_back({n, sww::bench::model_path((std::string(n) + ".obj").c_str())});
  }
  return models;
}

// One row of the table, in this (child) process, written to `fd`.
int table_row(const Model& model, int fd) {
  char line[512];
  sww::LoadOptions load;
  load.repair = true;  // suzanne and the teapot are not manifold as found
  sww::Result<sww::IndexedMesh> mesh = sww::load_mesh(model.path, load, nullptr);
  if (!mesh.is_ok()) {
    std::snprintf(line, sizeof(line), "%-16s skipped: %s", model.name.c_str(),
                  mesh.status().message().c_str());
    return write(fd, line, std::strlen(line)) < 0 ? 2 : 0;
  }
  const auto start = Clock::now();
  sww::Result<std::vector<double>> map = sww::thickness_map(*mesh);
  if (!map.is_ok()) return 2;
  const double map_seconds = seconds_since(start);
  sww::Result<sww::LengthPrediction> p = sww::predict_largest_length(*mesh, *map);
  if (!p.is_ok()) return 2;
  sww::RetileOptions options;
  options.edge_length = sww::edge_length_for_triangles(*mesh, 1000);
  sww::Result<sww::LargestLength> found = sww::find_largest_length(*mesh, options);
  const double found_length = found.is_ok() ? found->edge_length : 0;
  std::snprintf(line, sizeof(line),
                "%-16s %7zu %5lld  %9.4g %5.2f  %9.4g %9.4g  %9.4g %9.4g  %5.2f  %s%.2f s map",
                model.name.c_str(), mesh->num_triangles(), static_cast<long long>(p->genus),
                p->thickness, p->measured_fraction, p->thickness_limit, p->size_limit,
                p->edge_length, found_length,
                found_length > 0 ? p->edge_length / found_length : 0.0,
                found.is_ok() ? "" : "(no L retiles) ", map_seconds);
  return write(fd, line, std::strlen(line)) < 0 ? 2 : 0;
}

// Runs `row` in a child with a time limit and prints its line.
template <class Row>
void run_limited(const Model& model, double limit, const Row& row) {
  int fds[2];
  if (pipe(fds) != 0) return;
  const auto start = Clock::now();
  const pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    _exit(row(model, fds[1]));
  }
  close(fds[1]);
  int status = 0;
  bool over = false;
  while (waitpid(child, &status, WNOHANG) == 0) {
    if (seconds_since(start) > limit) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      over = true;
      break;
    }
    usleep(20000);
  }
  char line[1024] = {0};
  const ssize_t n = read(fds[0], line, sizeof(line) - 1);
  close(fds[0]);
  if (over) {
    std::printf("%-16s over the %.0f s limit\n", model.name.c_str(), limit);
  } else {
    std::printf("%s (%.1f s)\n", n > 0 ? line : "?", seconds_since(start));
  }
  std::fflush(stdout);
}

int table(int argc, char** argv) {
  const char* env = std::getenv("SWW_BENCH_SECONDS");
  const double limit = env != nullptr ? std::atof(env) : 300.0;
  std::printf("%-16s %7s %5s  %9s %5s  %9s %9s  %9s %9s  %5s\n", "model", "faces", "genus",
              "thickness", "meas", "L(thick)", "L(size)", "predicted", "found", "ratio");
  for (const Model& model : all_models()) {
    bool wanted = argc <= 2;
    for (int i = 2; i < argc; ++i) wanted = wanted || model.name == argv[i];
    if (wanted) run_limited(model, limit, table_row);
  }
  return 0;
}

int cost(int argc, char** argv) {
  const std::string path = argc > 2 ? argv[2] : "/usr/share/glmark2/models/bunny.obj";
  sww::Result<sww::IndexedMesh> mesh = sww::load_mesh(path, {}, nullptr);
  if (!sww::bench::usable(mesh)) return 0;
  // The L of `encode --size 4000` (its rate control, retiling only).
  sww::TargetSizeOptions size;
  size.target_bytes = 4000;
  size.threads = 1;
  sww::Result<sww::TargetSizeResult> sized = sww::encode_to_size(*mesh, {}, size);
  if (!sww::bench::usable(sized)) return 0;
  sww::RetileOptions options;
  options.edge_length = sized->best.requested_length;
  options.angle_bits = sized->best.stats.angle_bits;
  // Best of three rounds of each, interleaved, so that the machine's load weighs alike.
  double trial_seconds = 1e30, bvh_seconds = 1e30, map_seconds[2] = {1e30, 1e30};
  size_t triangles = 0;
  for (int round = 0; round < 3; ++round) {
    auto start = Clock::now();
    sww::Result<sww::RetileResult> trial = sww::retile(*mesh, options);
    trial_seconds = std::min(trial_seconds, seconds_since(start));
    if (!sww::bench::usable(trial)) return 0;
    triangles = trial->mesh.num_triangles();
    start = Clock::now();
    sww::Result<sww::TriangleBvh> bvh = sww::TriangleBvh::build(*mesh);
    bvh_seconds = std::min(bvh_seconds, seconds_since(start));
    if (!sww::bench::usable(bvh)) return 0;
    for (uint32_t threads : {1u, 2u}) {
      sww::ThicknessOptions o;
      o.num_threads = threads;
      start = Clock::now();
      sww::Result<std::vector<double>> map = sww::thickness_map(*mesh, *bvh, o);
      map_seconds[threads - 1] = std::min(map_seconds[threads - 1], seconds_since(start));
      if (!sww::bench::usable(map)) return 0;
    }
  }
  std::printf("%s: %zu vertices, best of 3\n", path.c_str(), mesh->num_vertices());
  std::printf("thickness map (%u rays): %.3f s on 1 thread, %.3f s on 2, + BVH %.3f s\n",
              sww::ThicknessOptions{}.rays, map_seconds[0], map_seconds[1], bvh_seconds);
  std::printf("one retiling at L = %.6g (encode --size 4000): %.3f s, %zu triangles\n",
              options.edge_length, trial_seconds, triangles);
  std::printf("map / retiling: %.2f on 1 thread, %.2f on 2\n",
              (map_seconds[0] + bvh_seconds) / trial_seconds,
              (map_seconds[1] + bvh_seconds) / trial_seconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "table";
  if (mode == "table") return table(argc, argv);
  if (mode == "cost") return cost(argc, argv);
  std::fprintf(stderr, "usage: sww_thickness_bench table [NAME...] | cost [MESH]\n");
  return 1;
}
