// Target-size encoding speed, next to Draco's encoder on the same file in the same run: the
// Debian bunny at 4,000 bytes, a 155k-triangle input (the beetle after one Loop subdivision) at
// 5,000 bytes and the one-million triangle bunny (two subdivisions) at 8,000 bytes.
//
// Prints, per case, the wall and CPU seconds of encode_to_size() (the mesh already loaded; CPU
// counts every thread) with its trials, and the wall and CPU seconds of `draco_encoder -cl 10`
// on the same OBJ file (Draco's time includes reading it; SwingWrapper's load is printed apart).
// Absolute times on a shared machine wander: the Draco column is the yardstick.
//
// Goals: bunny in at most 1 s wall on 2 cores (stretch 0.5 s), the ~100k input in at most 3 s,
// the million in at most 10 s.
//
// Usage: sww_speed_bench [--threads N] [--only NAME] [--keep DIR]
//   N: encode_to_size's threads (0 = auto); DIR: keep the generated OBJ files there.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_support.h"
#include "codec/rate_control.h"
#include "mesh/mesh_io.h"
#include "subdivision.h"

namespace {

using namespace sww;
using Clock = std::chrono::steady_clock;

double cpu_seconds(int who) {
  rusage usage{};
  getrusage(who, &usage);
  auto sec = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; };
  return sec(usage.ru_utime) + sec(usage.ru_stime);
}

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Case {
  std::string name;
  std::string model;  // shared model file
  int subdivisions = 0;
  size_t target_bytes = 0;
};

// Draco's encoder on `obj`: wall and CPU seconds and the file's size, or false when it did not run.
bool run_draco(const std::string& obj, const std::string& out, double* wall, double* cpu,
               uintmax_t* bytes) {
  const std::string command =
      "draco_encoder -i '" + obj + "' -o '" + out + "' -cl 10 > /dev/null 2>&1";
  const double cpu0 = cpu_seconds(RUSAGE_CHILDREN);
  const Clock::time_point t0 = Clock::now();
  const int status = std::system(command.c_str());
  *wall = since(t0);
  *cpu = cpu_seconds(RUSAGE_CHILDREN) - cpu0;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return false;
  std::error_code error;
  *bytes = std::filesystem::file_size(out, error);
  return !error;
}

void run_case(const Case& c, const std::filesystem::path& dir, int threads) {
  // The input, and the OBJ file Draco reads.
  const std::string model = bench::model_path(c.model.c_str());
  const Clock::time_point load0 = Clock::now();
  Result<IndexedMesh> loaded = load_mesh(model, {}, nullptr);
  const double load_seconds = since(load0);
  if (!bench::usable(loaded)) return;
  IndexedMesh mesh = c.subdivisions > 0 ? bench::subdivided(*loaded, c.subdivisions) : *loaded;
  std::string obj = model;
  if (c.subdivisions > 0) {
    obj = (dir / (c.name + ".obj")).string();
    if (Status saved = save_mesh(obj, mesh); !saved.is_ok()) {
      std::printf("skipping %s: %s\n", c.name.c_str(), saved.message().c_str());
      return;
    }
  }
  std::printf("\n%s: %zu triangles, target %zu bytes (load %.2f s)\n", c.name.c_str(),
              mesh.num_triangles(), c.target_bytes, load_seconds);
  // SwingWrapper at the target size.
  SwingWrapperEncodeSettings settings;
  TargetSizeOptions options;
  options.threads = threads;
  options.target_bytes = c.target_bytes;
  const double cpu0 = cpu_seconds(RUSAGE_SELF);
  const Clock::time_point t0 = Clock::now();
  Result<TargetSizeResult> r = encode_to_size(mesh, settings, options);
  const double wall = since(t0), cpu = cpu_seconds(RUSAGE_SELF) - cpu0;
  if (!bench::usable(r)) return;
  for (const SwingWrapperTrial& t : r->trials) {
    std::printf("  trial L = %.5g: %s%zu bytes, %.2f s\n", t.requested_length,
                t.ok ? "" : "failed, ", t.bytes, t.seconds);
  }
  std::printf(
      "  swingwrapper   %8zu bytes %s  %6.2f s wall %6.2f s cpu  (%zu trials, %zu triangles)\n",
      r->best.file.size(), r->within_tolerance ? "(in 3%)" : "(missed)", wall, cpu,
      r->trials.size(), r->best.retiled.mesh.num_triangles());
  // Draco on the same file.
  double draco_wall = 0, draco_cpu = 0;
  uintmax_t draco_bytes = 0;
  if (run_draco(obj, (dir / (c.name + ".drc")).string(), &draco_wall, &draco_cpu, &draco_bytes)) {
    std::printf("  draco -cl 10   %8ju bytes           %6.2f s wall %6.2f s cpu\n", draco_bytes,
                draco_wall, draco_cpu);
  } else {
    std::printf("  draco -cl 10   did not run (is draco_encoder on PATH?)\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 0;
  std::string only, keep;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--threads") == 0) threads = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--only") == 0) only = argv[i + 1];
    if (std::strcmp(argv[i], "--keep") == 0) keep = argv[i + 1];
  }
  const std::vector<Case> cases = {
      {"bunny", "glmark2-bunny.obj", 0, 4000},
      {"beetle-x4", "beetle-alt.obj", 1, 5000},
      {"bunny-x16", "glmark2-bunny.obj", 2, 8000},
  };
  std::error_code error;
  const std::filesystem::path dir = !keep.empty()
                                        ? std::filesystem::path(keep)
                                        : std::filesystem::temp_directory_path() /
                                              ("sww_speed_bench." + std::to_string(getpid()));
  std::filesystem::create_directories(dir, error);
  std::printf("encode_to_size threads: %d (0 = auto)\n", threads);
  for (const Case& c : cases) {
    if (only.empty() || only == c.name) run_case(c, dir, threads);
  }
  if (keep.empty()) std::filesystem::remove_all(dir, error);
  return 0;
}
