// The hard-input sweep: every generated CAD-like asset (assets/cad/: handles, thin walls,
// slivers, large flat faces) retiled at five sizes, each case in a child process with a time
// limit, so that a case that runs away is reported as such instead of stalling the sweep.
// Prints per case: the outcome (retiled with its triangle count and genus check, a retiling
// failure with its report, or over the limit), the time, and the success rate.
//
// `budget` instead: inputs whose work the byte budget must bound (a needle 1 wide and 100,000
// long, one triangle, a cube, a seamed UV sphere loaded without welding), each encoded at
// 2,000 bytes in every mode in a child process, with the time, the child's peak memory and the
// outcome (the file's bytes, or the error).
//
// Usage: sww_hard_inputs_bench [SECONDS_PER_CASE]   (default 30)
//        sww_hard_inputs_bench budget [SECONDS_PER_CASE]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "mesh/corner_table.h"
#include "mesh/topology.h"
#include "sww.h"

namespace {

constexpr const char* kAssets[] = {"plate_g20",    "thin_plate_g12", "plate_g22",
                                   "lattice_g16",  "torus_chain",    "torus_chain_g10",
                                   "fan_cylinder", "chamfered_box",  "sliver_slab"};
constexpr double kTriangles[] = {300, 1000, 3000, 8000, 20000};

// The genus of `mesh` and whether it is closed; false when it is not a manifold.
bool closed_genus(const sww::IndexedMesh& mesh, int64_t* genus) {
  sww::Result<sww::CornerTable> table =
      sww::CornerTable::build(mesh.triangles, static_cast<uint32_t>(mesh.num_vertices()));
  if (!table.is_ok()) return false;
  const sww::TopologyInfo topology = sww::compute_topology(*table);
  *genus = topology.genus;
  return topology.num_boundary_loops == 0;
}

// Runs one retiling in this (child) process and writes a one-line outcome to `fd`: "retiled"
// only when M' is closed and of the input's genus.
int run_case(const std::string& path, double triangles, int fd) {
  auto say = [&](const std::string& line) {
    if (write(fd, line.data(), line.size()) < 0) return 2;
    return 0;
  };
  sww::Result<sww::IndexedMesh> mesh = sww::load_mesh(path, {}, nullptr);
  if (!mesh.is_ok()) return say("error " + mesh.status().message());
  sww::RetileOptions options;
  options.edge_length = sww::edge_length_for_triangles(*mesh, triangles);
  sww::RetileFailure failure;
  sww::Result<sww::RetileResult> r = sww::retile(*mesh, options, &failure);
  if (!r.is_ok()) return say("failed " + r.status().message().substr(0, 100));
  const sww::IndexedMesh retiled = sww::without_holes(*r);
  int64_t genus_in = -1, genus_out = -1;
  const bool closed_in = closed_genus(*mesh, &genus_in);
  const bool closed_out = closed_genus(retiled, &genus_out);
  const std::string shape = std::to_string(retiled.num_triangles()) + " triangles, genus " +
                            std::to_string(genus_out) + (closed_out ? ", closed" : ", open");
  if (closed_in != closed_out || genus_in != genus_out)
    return say("wrong " + shape + " (the input: genus " + std::to_string(genus_in) + ")");
  return say("retiled " + shape);
}

sww::IndexedMesh needle() {
  sww::IndexedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 100000, 0}, {0, 100000, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

sww::IndexedMesh cube() {
  sww::IndexedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return m;
}

// A UV sphere as texturing exporters write it, unwelded: a seam column and a pole vertex per
// column, so open sheets (32 rings, 64 segments, 3,968 triangles).
sww::IndexedMesh seamed_sphere() {
  const uint32_t rings = 32, segments = 64;
  sww::IndexedMesh m;
  const auto id = [&](uint32_t i, uint32_t j) { return i * (segments + 1) + j; };
  for (uint32_t i = 0; i <= rings; ++i) {
    const double theta = M_PI * i / rings;
    for (uint32_t j = 0; j <= segments; ++j) {
      const double phi = 2 * M_PI * (j % segments) / segments;
      if (i == 0 || i == rings) {
        m.positions.emplace_back(0.0, 0.0, i == 0 ? 1.0 : -1.0);
      } else {
        m.positions.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                 std::cos(theta));
      }
    }
  }
  for (uint32_t i = 0; i < rings; ++i) {
    for (uint32_t j = 0; j < segments; ++j) {
      if (i + 1 < rings) m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      if (i > 0) m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return m;
}

// One encoding at 2,000 bytes in `mode`, its outcome to `fd`.
int run_budget_case(const sww::IndexedMesh& mesh, sww::EncodeMode mode, int fd) {
  sww::MixedEncodeSettings settings;
  settings.mode = mode;
  settings.size.target_bytes = 2000;
  settings.size.threads = 1;
  sww::Result<sww::MixedEncoding> r = sww::encode_mixed(mesh, settings);
  const std::string line = r.is_ok() ? "file " + std::to_string(r->file.size()) + " B, " +
                                           std::to_string(r->decoded.num_triangles()) + " triangles"
                                     : "error " + r.status().message().substr(0, 160);
  return write(fd, line.data(), line.size()) < 0 ? 2 : 0;
}

int budget_sweep(double limit) {
  const std::pair<const char*, sww::IndexedMesh> inputs[] = {
      {"needle", needle()},
      {"triangle", {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}}},
      {"cube", cube()},
      {"seamed_sphere", seamed_sphere()}};
  for (const auto& [name, mesh] : inputs) {
    for (sww::EncodeMode mode :
         {sww::EncodeMode::kAuto, sww::EncodeMode::kRetile, sww::EncodeMode::kSimplify}) {
      int fds[2];
      if (pipe(fds) != 0) return 1;
      const auto start = std::chrono::steady_clock::now();
      const pid_t child = fork();
      if (child == 0) {
        close(fds[0]);
        _exit(run_budget_case(mesh, mode, fds[1]));
      }
      close(fds[1]);
      int status = 0;
      struct rusage usage {};
      bool over = false;
      while (wait4(child, &status, WNOHANG, &usage) == 0) {
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            limit) {
          kill(child, SIGKILL);
          wait4(child, &status, 0, &usage);
          over = true;
          break;
        }
        usleep(10000);
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      char line[256] = {0};
      const ssize_t n = read(fds[0], line, sizeof(line) - 1);
      close(fds[0]);
      std::printf("%-14s %-8s %7.2f s %7.1f MB  %s\n", name, sww::encode_mode_name(mode), seconds,
                  static_cast<double>(usage.ru_maxrss) / 1024,
                  over    ? "over the limit"
                  : n > 0 ? std::string(line, size_t(n)).c_str()
                          : "?");
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "budget") == 0) {
    return budget_sweep(argc > 2 ? std::atof(argv[2]) : 300.0);
  }
  const double limit = argc > 1 ? std::atof(argv[1]) : 30.0;
  const std::string dir = std::string(SWW_ASSETS_DIR) + "/cad/";
  int retiled = 0, failed = 0, wrong = 0, timed_out = 0;
  double slowest = 0, total_seconds = 0;
  std::string slowest_case;
  for (const char* name : kAssets) {
    for (double triangles : kTriangles) {
      int fds[2];
      if (pipe(fds) != 0) return 1;
      const auto start = std::chrono::steady_clock::now();
      const pid_t child = fork();
      if (child == 0) {
        close(fds[0]);
        _exit(run_case(dir + name + ".obj", triangles, fds[1]));
      }
      close(fds[1]);
      int status = 0;
      double seconds = 0;
      bool over = false;
      while (waitpid(child, &status, WNOHANG) == 0) {
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (seconds > limit) {
          kill(child, SIGKILL);
          waitpid(child, &status, 0);
          over = true;
          break;
        }
        usleep(10000);
      }
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      char line[256] = {0};
      const ssize_t n = read(fds[0], line, sizeof(line) - 1);
      close(fds[0]);
      std::string outcome = over ? "over the limit" : n > 0 ? std::string(line, size_t(n)) : "?";
      if (over) {
        ++timed_out;
      } else if (outcome.rfind("retiled", 0) == 0) {
        ++retiled;
      } else if (outcome.rfind("wrong", 0) == 0) {
        ++wrong;
      } else {
        ++failed;
      }
      total_seconds += seconds;
      if (seconds > slowest) {
        slowest = seconds;
        slowest_case = std::string(name) + " at " + std::to_string(int(triangles));
      }
      std::printf("%-16s %6.0f  %7.2f s  %s\n", name, triangles, seconds, outcome.c_str());
      std::fflush(stdout);
    }
  }
  const int total = retiled + failed + wrong + timed_out;
  std::printf(
      "retiled %d of %d (%.0f %%), failed with a report %d, retiled with the wrong topology %d, "
      "over the %.0f s limit %d\n",
      retiled, total, total > 0 ? 100.0 * retiled / total : 0.0, failed, wrong, limit, timed_out);
  std::printf("time: %.2f s in all, slowest case %.2f s (%s)\n", total_seconds, slowest,
              slowest_case.c_str());
  return 0;
}
