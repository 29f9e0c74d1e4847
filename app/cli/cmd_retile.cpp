// swingwrapper retile IN -o OUT: the SwingWrapper retiling M' of a mesh, its clers labels and,
// with --partition, the triangloid partition of the input (core/retile/retiler.h).
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.h"
#include "command.h"
#include "sww.h"

namespace sww::cli {
namespace {

struct RetileArgs {
  std::string input, output, partition;
  double length = 0;
  size_t triangles = 0;
  double snap = 0.5;
  int angle_bits = 8;
  int64_t seed_vertex = -1;
  int path_iterations = 10;
  int attempts = 4;
  std::string holes = "auto";
  bool corners = true;
  bool json = false;
  bool repair = false;
  bool no_weld = false;
  bool largest = false;
  SizingOptions adapt;
};

// A distinct color per triangloid (golden-ratio hue steps).
std::array<uint8_t, 3> triangloid_color(int32_t id) {
  if (id < 0) return {40, 40, 40};
  const double h = std::fmod(static_cast<double>(id) * 0.618033988749895, 1.0) * 6;
  const double s = 0.55, v = 0.95;
  const int i = static_cast<int>(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (i % 6) {
    case 1:
      r = q;
      g = v;
      b = p;
      break;
    case 2:
      r = p;
      g = v;
      b = t;
      break;
    case 3:
      r = p;
      g = q;
      b = v;
      break;
    case 4:
      r = t;
      g = p;
      b = v;
      break;
    case 5:
      r = v;
      g = p;
      b = q;
      break;
    default:
      break;
  }
  return {static_cast<uint8_t>(r * 255), static_cast<uint8_t>(g * 255),
          static_cast<uint8_t>(b * 255)};
}

nlohmann::json failure_json(const RetileFailure& f) {
  return {{"stage", f.stage},
          {"reason", f.reason},
          {"step", f.step},
          {"point", {f.point.x, f.point.y, f.point.z}},
          {"original_face",
           f.original_face == kInvalidIndex ? -1 : static_cast<int64_t>(f.original_face)},
          {"gate",
           {f.gate_a == kInvalidIndex ? -1 : static_cast<int64_t>(f.gate_a),
            f.gate_b == kInvalidIndex ? -1 : static_cast<int64_t>(f.gate_b)}},
          {"triangloid", f.triangloid},
          {"message", f.message()}};
}

// The retiler's options from the command's (L from --triangles when given).
RetileOptions retile_options(const RetileArgs& args, const IndexedMesh& mesh) {
  RetileOptions options;
  options.edge_length = args.length;
  if (args.triangles > 0) {
    options.edge_length = edge_length_for_triangles(mesh, static_cast<double>(args.triangles));
  }
  options.snap_threshold_rel = args.snap;
  options.angle_bits = args.angle_bits;
  options.path_iterations = args.path_iterations;
  options.attempts = args.attempts;
  options.holes = args.holes == "fans"      ? HoleMode::kDummyFans
                  : args.holes == "patches" ? HoleMode::kPatches
                                            : HoleMode::kAuto;
  options.close_corners = args.corners;
  options.adapt = args.adapt;
  if (args.seed_vertex >= 0) options.seed_vertex = static_cast<uint32_t>(args.seed_vertex);
  return options;
}

// A retiling at the options' L or, with --largest, at the largest L that works from there
// (which then becomes the options' L); `failed_length` the smallest L that failed, if any.
Result<RetileResult> retile_mesh(const RetileArgs& args, const IndexedMesh& mesh,
                                 RetileOptions* options, RetileFailure* failure,
                                 double* failed_length) {
  *failed_length = 0;
  if (!args.largest) return retile(mesh, *options, failure);
  Result<LargestLength> largest = find_largest_length(mesh, *options, 12, failure);
  if (!largest.is_ok()) return largest.status();
  options->edge_length = largest->edge_length;
  *failed_length = largest->failed_length;
  return std::move(largest->result);
}

// Writes --partition: M split into triangloids, one colour and id each.
Status write_partition(const std::string& path, const RetileResult& result) {
  SaveOptions part;
  part.face_ids = result.partition_ids;
  for (int32_t id : result.partition_ids) part.face_colors.push_back(triangloid_color(id));
  return save_mesh(path, result.partition, part);
}

// What --json prints for a retiling M' of `mesh`.
nlohmann::json retile_json(const RetileArgs& args, const IndexedMesh& mesh,
                           const RetileOptions& options, const RetileResult& result,
                           const IndexedMesh& retiled, double failed_length, double load_seconds,
                           const Stopwatch& total) {
  size_t hole_faces = 0;
  for (uint8_t h : result.hole_faces) hole_faces += h;
  const RetileStats& s = result.stats;
  return {{"input", args.input},
          {"output", args.output},
          {"length", result.edge_length},
          {"requested_length", options.edge_length},
          {"smallest_failed_length", failed_length},
          {"triangles", retiled.num_triangles()},
          {"vertices", retiled.num_vertices()},
          {"hole_faces", hole_faces},
          {"hole_mode",
           result.dummy_vertices.empty() ? (hole_faces == 0 ? "none" : "patches") : "fans"},
          {"close_corners", options.close_corners},
          {"corner_closings", s.corner_closings},
          {"input_triangles", mesh.num_triangles()},
          {"labels", labels_json(s.labels)},
          {"valence6_fraction", s.valence6_fraction},
          {"adapt", adapt_json(result)},
          {"paths", {{"plane", s.plane_paths}, {"fallback", s.fallback_paths}}},
          {"timings",
           {{"load_seconds", load_seconds},
            {"retile_seconds", s.seconds},
            {"total_seconds", total.seconds()}}},
          {"memory", memory_json()}};
}

// The text report: counts, L, labels and paths.
void print_retile(const RetileArgs& args, const IndexedMesh& mesh, const RetileResult& result,
                  const IndexedMesh& retiled) {
  const RetileStats& s = result.stats;
  std::printf("%s: %zu triangles -> %zu triangles, %zu vertices (L = %.6g)\n", args.input.c_str(),
              mesh.num_triangles(), retiled.num_triangles(), retiled.num_vertices(),
              result.edge_length);
  std::printf("labels: C %zu  L %zu  E %zu  R %zu  S %zu  M %zu; valence 6: %.1f%%\n", s.labels[0],
              s.labels[1], s.labels[2], s.labels[3], s.labels[4], s.labels[5],
              100 * s.valence6_fraction);
  std::printf("paths: %zu plane walks, %zu graph fallbacks; retiling took %.3f s\n", s.plane_paths,
              s.fallback_paths, s.seconds);
}

void run_retile(const RetileArgs& args) {
  const Stopwatch total;
  Result<IndexedMesh> mesh = load_input(args.input, args.repair, !args.no_weld, args.json);
  if (!mesh) return fail(mesh.status().message());
  const double load_seconds = total.seconds();
  // Retile; a failure's report goes to --json.
  RetileOptions options = retile_options(args, *mesh);
  RetileFailure failure;
  double failed_length = 0;
  Result<RetileResult> result = retile_mesh(args, *mesh, &options, &failure, &failed_length);
  if (!result) {
    if (args.json && result.status().code() == StatusCode::kRetileFailure) {
      print_json({{"input", args.input},
                  {"length", options.edge_length},
                  {"failure", failure_json(failure)}});
    }
    return fail(args.input + ": " + result.status().message());
  }
  // Write M' and the partition.
  const IndexedMesh retiled = without_holes(*result);
  Status saved = save_mesh(args.output, retiled);
  if (!saved.is_ok()) return fail(saved.message());
  if (!args.partition.empty()) {
    Status written = write_partition(args.partition, *result);
    if (!written.is_ok()) return fail(written.message());
  }
  // Report.
  if (args.json) {
    return print_json(
        retile_json(args, *mesh, options, *result, retiled, failed_length, load_seconds, total));
  }
  print_retile(args, *mesh, *result, retiled);
}

void setup_retile(CLI::App& app) {
  auto args = std::make_shared<RetileArgs>();
  CLI::App* cmd = app.add_subcommand("retile", "Retile a mesh with SwingWrapper (writes M')");
  cmd->add_option("input", args->input, "Input mesh (OBJ, PLY, OFF, STL, glTF)")->required();
  cmd->add_option("-o,--output", args->output,
                  "Retiled mesh (OBJ, PLY, OFF, or glTF .glb/.gltf with float positions)")
      ->required();
  auto* length = cmd->add_option("--length", args->length, "Edge length L in model units")
                     ->check(CLI::PositiveNumber);
  auto* triangles =
      cmd->add_option("--triangles", args->triangles, "Aim at about N triangles (sets L)")
          ->check(CLI::PositiveNumber);
  length->excludes(triangles);
  cmd->add_option("--snap", args->snap, "Snap threshold as a fraction of L")->capture_default_str();
  cmd->add_option("--angle-bits", args->angle_bits, "Bits per dihedral angle")
      ->capture_default_str();
  cmd->add_option("--seed-vertex", args->seed_vertex, "Vertex where retiling starts");
  cmd->add_option("--path-iterations", args->path_iterations, "Path shortening passes")
      ->capture_default_str();
  cmd->add_option("--attempts", args->attempts, "Runs from other seeds when one fails")
      ->capture_default_str();
  cmd->add_option("--holes", args->holes,
                  "Holes of M: fans (dummy vertices), patches, or auto (fans, then patches)")
      ->check(CLI::IsMember({"auto", "fans", "patches"}))
      ->capture_default_str();
  add_corners_option(cmd, &args->corners);
  add_adapt_options(cmd, &args->adapt);
  cmd->add_option("--partition", args->partition, "Also write M split into triangloids (PLY)");
  cmd->add_flag(
      "--largest", args->largest,
      "Search the largest L that retiles (bisection), starting from --length/--triangles");
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->add_flag("--repair", args->repair, "Repair non-manifold input");
  add_no_weld_flag(cmd, &args->no_weld);
  cmd->callback([args, cmd]() {
    if (args->length <= 0 && args->triangles == 0) {
      return fail("retile: give --length L or --triangles N");
    }
    (void)cmd;
    run_retile(*args);
  });
}

SWW_REGISTER_COMMAND("retile", setup_retile);

}  // namespace
}  // namespace sww::cli
