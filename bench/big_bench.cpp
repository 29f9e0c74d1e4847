// The big-input ladder: the bunny midpoint-subdivided 0, 1, 2 and 3 times (about 70 k, 280 k,
// 1.1 M and 4.5 M triangles; 17.8 M with --huge), each rung written as binary PLY, then
// `swingwrapper encode --size 8000` (and 16,000 on the top rung) and `draco_encoder -cl 10` run
// on the same file as subprocesses of this one. Per run: wall seconds, the encoder's load
// seconds (from its --json), the child's peak RSS (wait4's ru_maxrss) and that peak per input
// triangle.
//
//   sww_big_bench [--bin DIR] [--out DIR] [--levels N] [--huge] [--draco PATH] [MESH]
//
// --bin: where `swingwrapper` is (default: this program's folder), so that another build's
// encoder can be measured on the same files; --out: where the rungs and outputs go (default
// /tmp/sww_big_bench); --levels: the top rung (default 3).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "bench_support.h"
#include "mesh/mesh_io.h"

namespace {

struct Args {
  std::string bin;
  std::string out = "/tmp/sww_big_bench";
  std::string draco = "draco_encoder";
  std::string mesh;
  int levels = 3;
};

// `mesh` with every triangle split into four at its edges' midpoints (shared between the two
// triangles of an edge, so the result stays closed where the input is).
sww::IndexedMesh midpoint_subdivided(const sww::IndexedMesh& mesh) {
  sww::IndexedMesh out;
  out.positions = mesh.positions;
  out.triangles.reserve(4 * mesh.triangles.size());
  std::unordered_map<uint64_t, uint32_t> midpoints;
  midpoints.reserve(3 * mesh.triangles.size() / 2);
  const auto midpoint = [&](uint32_t a, uint32_t b) {
    const uint64_t key = (uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    const auto [it, added] =
        midpoints.try_emplace(key, static_cast<uint32_t>(out.positions.size()));
    if (added) out.positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[b]));
    return it->second;
  };
  for (const sww::Triangle& t : mesh.triangles) {
    const uint32_t ab = midpoint(t[0], t[1]);
    const uint32_t bc = midpoint(t[1], t[2]);
    const uint32_t ca = midpoint(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

struct Run {
  bool ok = false;
  double wall_seconds = 0;
  long peak_rss_kb = 0;
  std::string stdout_text;
};

// Runs `argv` with stdout to `log`; waits for it and takes its rusage.
Run run_child(const std::vector<std::string>& argv, const std::string& log) {
  Run run;
  std::fflush(stdout);  // or the child's freopen() writes our buffered lines again
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    if (std::freopen(log.c_str(), "w", stdout) == nullptr) _exit(127);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) return run;
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.peak_rss_kb = usage.ru_maxrss;
  run.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  run.stdout_text = text.str();
  return run;
}

// The number after `"key":` in a JSON text; -1 when absent.
double json_number(const std::string& text, const std::string& key) {
  const size_t at = text.find("\"" + key + "\":");
  if (at == std::string::npos) return -1;
  return std::strtod(text.c_str() + at + key.size() + 3, nullptr);
}

bool parse_args(int argc, char** argv, Args& args) {
  args.bin = std::filesystem::path(argv[0]).parent_path().string();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--bin" && has_value) {
      args.bin = argv[++i];
    } else if (a == "--out" && has_value) {
      args.out = argv[++i];
    } else if (a == "--draco" && has_value) {
      args.draco = argv[++i];
    } else if (a == "--levels" && has_value) {
      args.levels = std::atoi(argv[++i]);
    } else if (a == "--huge") {
      args.levels = 4;
    } else if (!a.empty() && a[0] != '-') {
      args.mesh = a;
    } else {
      std::fprintf(stderr,
                   "usage: sww_big_bench [--bin DIR] [--out DIR] [--levels N] [--huge] "
                   "[--draco PATH] [MESH]\n");
      return false;
    }
  }
  if (args.mesh.empty()) args.mesh = sww::bench::model_path("glmark2-bunny.obj");
  return true;
}

void print_row(size_t triangles, const char* who, size_t size, const Run& run, double load) {
  const double mb = static_cast<double>(run.peak_rss_kb) / 1024.0;
  std::printf("| %10zu | %-12s | %6zu | %7.2f | %7s | %8.0f | %7.0f |%s\n", triangles, who, size,
              run.wall_seconds, load >= 0 ? std::to_string(load).substr(0, 5).c_str() : "-", mb,
              1024.0 * static_cast<double>(run.peak_rss_kb) / static_cast<double>(triangles),
              run.ok ? "" : " FAILED");
  std::fflush(stdout);
}

// Encodes one rung with ours (each size) and with Draco, printing a row for each.
void bench_rung(const Args& args, const std::string& file, size_t triangles, bool top) {
  std::vector<size_t> sizes = {8000};
  if (top) sizes.push_back(16000);
  for (size_t size : sizes) {
    const std::string out = file + "." + std::to_string(size) + ".swg";
    const Run run = run_child({args.bin + "/swingwrapper", "encode", file, "-o", out, "--size",
                               std::to_string(size), "--json"},
                              out + ".json");
    print_row(triangles, "swingwrapper", size, run, json_number(run.stdout_text, "load_seconds"));
  }
  const Run draco =
      run_child({args.draco, "-i", file, "-o", file + ".drc", "-cl", "10"}, file + ".drc.log");
  print_row(triangles, "draco -cl 10", 0, draco, -1);
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, args)) return 2;
  sww::Result<sww::IndexedMesh> mesh = sww::load_mesh(args.mesh, sww::LoadOptions{}, nullptr);
  if (!mesh.is_ok()) {
    std::fprintf(stderr, "sww_big_bench: %s\n", mesh.status().message().c_str());
    return 1;
  }
  std::filesystem::create_directories(args.out);
  std::printf("encoder: %s/swingwrapper; peak RSS of each child process\n\n", args.bin.c_str());
  std::printf("| triangles  | coder        | size B | wall s  | load s  | peak MB  | B/tri   |\n");
  std::printf("|------------|--------------|--------|---------|---------|----------|---------|\n");
  sww::IndexedMesh rung = std::move(mesh).value();
  sww::SaveOptions ply;
  ply.ply_precision = sww::PlyPrecision::kFloat;
  for (int level = 0; level <= args.levels; ++level) {
    if (level > 0) rung = midpoint_subdivided(rung);
    const std::string file = args.out + "/bunny_mid" + std::to_string(level) + ".ply";
    if (!std::filesystem::exists(file)) {
      const sww::Status saved = sww::save_mesh(file, rung, ply);
      if (!saved.is_ok()) {
        std::fprintf(stderr, "sww_big_bench: %s\n", saved.message().c_str());
        return 1;
      }
    }
    bench_rung(args, file, rung.num_triangles(), level == args.levels);
  }
  return 0;
}
