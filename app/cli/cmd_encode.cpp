// swingwrapper encode IN -o OUT.swg: the SwingWrapper coder (retiling at L, or at the L that
// meets --size BYTES, core/codec/rate_control.h) or, with --lossless, the input's own
// connectivity with quantized geometry (core/codec/lossless_codec.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.h"
#include "command.h"
#include "progress_line.h"
#include "sww.h"

namespace sww::cli {
namespace {

struct EncodeArgs {
  std::string input, output;
  bool lossless = false;
  int qbits = kDefaultQuantizationBits;
  bool qbits_given = false;  // --qbits on the command line: refuse rather than raise it
  size_t size = 0;
  double length = 0;
  size_t max_triangles = kDefaultMaxTriangles;  // --length: the retiling's ceiling
  double snap = 0.5;
  int angle_bits = 0;  // 0: matched to L
  int64_t seed_vertex = -1;
  bool paper = false;
  bool corners = true;
  bool json = false;
  bool repair = false;
  bool no_weld = false;
  bool weld = false;  // --lossless keeps the file's vertices unless given --weld
  int threads = 0;    // --size trials at once; 0: two when two cores are free
  SizingOptions adapt;
  std::string lift = "auto";     // auto, off, or a strength in (0, 1)
  std::string sharpen = "auto";  // auto (decided by measuring against the input) or off
  std::string denoise = "auto";  // the same
  std::string mode = "auto";     // with --size: auto, retile or simplify (EncodeMode)
};

// The encoder's own L2 estimates before and after a last step, when it decided it.
void add_fit_estimate(const LastStepFit& fit, nlohmann::json* j) {
  if (!(fit.rms_before > 0)) return;
  (*j)["l2_before"] = fit.rms_before;
  (*j)["l2_after"] = fit.rms_after;
  (*j)["l2_gain"] = fit.rms_after > 0 ? fit.rms_before / fit.rms_after : 1.0;
}

// What the encoder measured when deciding the sharpening (decode applies it when applied).
nlohmann::json sharpen_json(const SwingWrapperEncoding& e) {
  const uint8_t code = e.stats.sharpen;
  nlohmann::json j = {{"applied", code != 0},
                      {"threshold_degrees",
                       code != 0 ? 2 * std::asin(code / 256.0) * 180 / 3.14159265358979 : 0.0}};
  add_fit_estimate(e.sharpen, &j);
  return j;
}

// The same for the denoising (geometry/denoise.h).
nlohmann::json denoise_json(const SwingWrapperEncoding& e) {
  const uint8_t code = e.stats.denoise;
  nlohmann::json j = {{"applied", code != 0}, {"code", code}};
  if (code != 0) {
    const DenoiseParams p = denoise_params(code);
    j["sigma"] = p.sigma;
    j["normal_iterations"] = p.normal_iterations;
    j["vertex_iterations"] = p.vertex_iterations;
  }
  add_fit_estimate(e.denoise, &j);
  return j;
}

CLI::Validator lift_validator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (value == "auto" || value == "off") return {};
        try {
          size_t used = 0;
          const double c = std::stod(value, &used);
          if (used == value.size() && c > 0 && c < 1) return {};
        } catch (const std::exception&) {
        }
        return "--lift: expected auto, off or a strength in (0, 1), got '" + value + "'";
      },
      "auto|off|(0,1)");
}

nlohmann::json bits_json(size_t connectivity_bytes, size_t geometry_bytes, size_t total_bytes,
                         size_t triangles) {
  const double t = triangles > 0 ? static_cast<double>(triangles) : 1;
  return {{"connectivity", 8.0 * static_cast<double>(connectivity_bytes) / t},
          {"geometry", 8.0 * static_cast<double>(geometry_bytes) / t},
          {"total", 8.0 * static_cast<double>(total_bytes) / t}};
}

// The SwingWrapper split: connectivity, angles (geometry) and the sizing field's codes.
nlohmann::json sw_bits_json(const SwingWrapperEncodeStats& s) {
  nlohmann::json j = bits_json(s.connectivity_bytes, s.geometry_bytes, s.total_bytes, s.triangles);
  const double t = s.triangles > 0 ? static_cast<double>(s.triangles) : 1;
  j["sizing"] = 8.0 * static_cast<double>(s.sizing_bytes) / t;
  return j;
}

void run_lossless(const EncodeArgs& args, const IndexedMesh& mesh, const Stopwatch& total,
                  double load_seconds) {
  const Stopwatch watch;
  LosslessEncodeOptions options;
  options.quantization_bits = args.qbits;
  // The default bits rise where the grid would collapse a face (a part thinner than the step).
  const bool flattens =
      grid_flattens_an_axis(mesh.positions, fit_lossless_grid(mesh.positions, args.qbits));
  const int enough =
      flattens ? bits_keeping_faces(mesh.positions, mesh.triangles, args.qbits) : args.qbits;
  if (!args.qbits_given && enough > args.qbits && enough <= kMaxQuantizationBits) {
    options.quantization_bits = enough;
    if (!args.json) {
      std::fprintf(stderr,
                   "swingwrapper: note: %s: %d bits, not %d: a grid of %d bits would make faces "
                   "of no area\n",
                   args.input.c_str(), enough, args.qbits, args.qbits);
    }
  }
  LosslessEncodeStats stats;
  Result<std::vector<uint8_t>> file = encode_lossless(mesh, options, &stats);
  if (!file) return fail(args.input + ": " + file.status().message());
  const double encode_seconds = watch.seconds();
  Status written = write_file_atomic(args.output, *file);
  if (!written.is_ok()) return fail(written.message());
  if (args.json) {
    print_json({{"input", args.input},
                {"output", args.output},
                {"mode", "lossless"},
                {"bytes", stats.total_bytes},
                {"header_bytes", stats.header_bytes},
                {"connectivity_bytes", stats.connectivity_bytes},
                {"geometry_bytes", stats.geometry_bytes},
                {"triangles", stats.triangles},
                {"vertices", stats.vertices},
                {"components", stats.components},
                {"holes", stats.holes},
                {"handles", stats.handles},
                {"quantization_bits", options.quantization_bits},
                {"quantization_step", stats.quantization_step},
                {"bits_per_triangle", bits_json(stats.connectivity_bytes, stats.geometry_bytes,
                                                stats.total_bytes, stats.triangles)},
                {"timings",
                 {{"load_seconds", load_seconds},
                  {"encode_seconds", encode_seconds},
                  {"total_seconds", total.seconds()}}},
                {"memory", memory_json()}});
    return;
  }
  std::printf("%s: %zu triangles, %zu vertices -> %s: %zu bytes (lossless, %d bits)\n",
              args.input.c_str(), stats.triangles, stats.vertices, args.output.c_str(),
              stats.total_bytes, options.quantization_bits);
  const double t = static_cast<double>(stats.triangles);
  std::printf("bits per triangle: connectivity %.3f, geometry %.3f, total %.3f; %.3f s\n",
              8.0 * static_cast<double>(stats.connectivity_bytes) / t,
              8.0 * static_cast<double>(stats.geometry_bytes) / t,
              8.0 * static_cast<double>(stats.total_bytes) / t, encode_seconds);
}

nlohmann::json trials_json(const std::vector<SwingWrapperTrial>& trials) {
  nlohmann::json out = nlohmann::json::array();
  for (const SwingWrapperTrial& t : trials) {
    nlohmann::json j = {{"length", t.requested_length}, {"ok", t.ok}, {"seconds", t.seconds}};
    if (t.ok) {
      j["bytes"] = t.bytes;
      j["angle_bits"] = t.angle_bits;
    } else {
      j["failure"] = t.failure;
    }
    out.push_back(j);
  }
  return out;
}

// The options as the core's request (mixed/encode_request.h), which makes the coders' settings.
EncodeRequest encode_request_of(const EncodeArgs& args) {
  EncodeRequest r;
  r.lossless = args.lossless;
  r.quantization_bits = args.qbits;
  r.size_bytes = args.size;
  r.length = args.length;
  r.snap = args.snap;
  r.angle_bits = args.angle_bits;
  r.seed_vertex = args.seed_vertex;
  r.paper = args.paper;
  r.close_corners = args.corners;
  r.threads = args.threads;
  r.adapt = args.adapt;
  r.lift = args.lift;
  r.sharpen = args.sharpen;
  r.denoise = args.denoise;
  r.mode = args.mode;
  r.max_triangles = args.max_triangles;
  return r;
}

// On a terminal, each --size trial as it ends.
std::function<void(const SwingWrapperTrial&)> trial_lines(ProgressLine& line) {
  auto trials = std::make_shared<size_t>(0);
  return [&line, trials](const SwingWrapperTrial& t) {
    ++*trials;
    char text[160];
    if (t.ok) {
      std::snprintf(text, sizeof text, "  trial %zu: L = %.6g (k = %d) -> %s B (%.2f s)", *trials,
                    t.requested_length, t.angle_bits, with_thousands(t.bytes).c_str(), t.seconds);
    } else {
      std::snprintf(text, sizeof text, "  trial %zu: L = %.6g -> retiling failed (%.2f s)", *trials,
                    t.requested_length, t.seconds);
    }
    line.finished(*trials, text);
  };
}

// The search for --size BYTES in the chosen mode; on a terminal each retiling trial as it
// ends, and the triangles grown by those under way.
Result<MixedEncoding> encode_sized(const EncodeArgs& args, const IndexedMesh& mesh,
                                   const SwingWrapperEncodeSettings& settings, ProgressLine& line) {
  MixedEncodeSettings mixed;
  mixed.mode = *encode_mode_from_name(args.mode);
  mixed.retile = settings;
  mixed.size.target_bytes = args.size;
  mixed.size.threads = args.threads;
  if (line.enabled()) mixed.size.on_growth = [&](size_t n, size_t t) { line.growing(n, t); };
  Result<MixedEncoding> r = encode_mixed(mesh, mixed, trial_lines(line));
  line.clear();
  return r;
}

// One encoding at --length L; on a terminal the triangles grown so far.
Result<SwingWrapperEncoding> encode_at_length(const IndexedMesh& mesh,
                                              SwingWrapperEncodeSettings settings,
                                              ProgressLine& line) {
  if (line.enabled()) {
    settings.retile.on_progress = [&](size_t t) {
      line.growing(1, t);
      return true;
    };
  }
  Result<SwingWrapperEncoding> r = encode_mesh_swingwrapper(mesh, settings);
  line.clear();
  return r;
}

// What --json prints for a SwingWrapper encoding (`target` with --size).
nlohmann::json swingwrapper_json(const EncodeArgs& args, const IndexedMesh& mesh,
                                 const SwingWrapperEncoding& encoding,
                                 const TargetSizeResult& target, double load_seconds,
                                 double encode_seconds, const Stopwatch& total) {
  const SwingWrapperEncodeStats& s = encoding.stats;
  const RetileStats& rs = encoding.retiled.stats;
  nlohmann::json j = {{"input", args.input},
                      {"output", args.output},
                      {"mode", "swingwrapper"},
                      {"bytes", s.total_bytes},
                      {"header_bytes", s.header_bytes},
                      {"first_vertex_bytes", s.first_vertex_bytes},
                      {"connectivity_bytes", s.connectivity_bytes},
                      {"geometry_bytes", s.geometry_bytes},
                      {"length", s.edge_length},
                      {"requested_length", encoding.requested_length},
                      {"angle_bits", s.angle_bits},
                      {"lift", lift_strength(s.lift)},
                      {"sharpen", sharpen_json(encoding)},
                      {"denoise", denoise_json(encoding)},
                      {"triangles", s.triangles},
                      {"vertices", s.vertices},
                      {"components", s.components},
                      {"handles", s.handles},
                      {"input_triangles", mesh.num_triangles()},
                      {"labels", labels_json(s.labels)},
                      {"valence6_fraction", rs.valence6_fraction},
                      {"adapt", adapt_json(encoding.retiled)},
                      {"bytes_per_stream",
                       {{"header", s.header_bytes},
                        {"first_vertices", s.first_vertex_bytes},
                        {"connectivity", s.connectivity_bytes},
                        {"geometry", s.geometry_bytes},
                        {"sizing", s.sizing_bytes}}},
                      {"bits_per_triangle", sw_bits_json(s)},
                      {"timings",
                       {{"load_seconds", load_seconds},
                        {"retile_seconds", rs.seconds},
                        {"encode_seconds", encode_seconds},
                        {"total_seconds", total.seconds()}}},
                      {"memory", memory_json()}};
  if (args.size > 0) {
    j["requested_bytes"] = args.size;
    j["within_tolerance"] = target.within_tolerance;
    j["first_length"] = target.first_length;
    j["largest_workable_length"] = target.largest_workable_length;
    j["note"] = target.note;
    j["trials"] = trials_json(target.trials);
  }
  return j;
}

// The text report: counts, L, labels and bits per triangle.
void print_swingwrapper(const EncodeArgs& args, const IndexedMesh& mesh,
                        const SwingWrapperEncoding& encoding, double encode_seconds) {
  const SwingWrapperEncodeStats& s = encoding.stats;
  std::printf("%s: %zu triangles -> %s: %zu triangles, %zu vertices, %zu bytes", args.input.c_str(),
              mesh.num_triangles(), args.output.c_str(), s.triangles, s.vertices, s.total_bytes);
  if (args.size > 0) std::printf(" (%zu requested)", args.size);
  std::printf(
      "\nL = %.6g, %d angle bits; labels C %zu L %zu E %zu R %zu S %zu M %zu; "
      "valence 6: %.1f%%\n",
      s.edge_length, s.angle_bits, s.labels[0], s.labels[1], s.labels[2], s.labels[3], s.labels[4],
      s.labels[5], 100 * encoding.retiled.stats.valence6_fraction);
  const double t = static_cast<double>(s.triangles);
  std::printf("bits per triangle: connectivity %.3f, geometry %.3f, total %.3f; %.2f s\n",
              8.0 * static_cast<double>(s.connectivity_bytes) / t,
              8.0 * static_cast<double>(s.geometry_bytes) / t,
              8.0 * static_cast<double>(s.total_bytes) / t, encode_seconds);
}

nlohmann::json candidate_json(const ModeCandidate& c) {
  nlohmann::json j = {{"tried", c.tried}, {"ok", c.ok}};
  if (c.ok) {
    j["bytes"] = c.bytes;
    j["triangles"] = c.triangles;
    if (c.l2_pct > 0) j["l2_pct"] = c.l2_pct;
  }
  if (!c.failure.empty()) j["failure"] = c.failure;
  j["seconds"] = c.seconds;
  return j;
}

// Each part's choice: the mode, both candidates and why one won.
nlohmann::json parts_json(const std::vector<PartReport>& parts) {
  nlohmann::json list = nlohmann::json::array();
  for (const PartReport& p : parts) {
    list.push_back({{"components", p.components},
                    {"input_triangles", p.input_triangles},
                    {"area", p.area},
                    {"budget_bytes", p.budget_bytes},
                    {"mode", encode_mode_name(p.chosen)},
                    {"reason", p.reason},
                    {"retile", candidate_json(p.retile)},
                    {"simplify", candidate_json(p.simplify)}});
  }
  return list;
}

void print_choices(const std::vector<PartReport>& parts) {
  for (size_t i = 0; i < parts.size(); ++i) {
    const PartReport& p = parts[i];
    if (parts.size() == 1) {
      std::printf("mode: %s\n", p.reason.c_str());
    } else {
      std::printf("part %zu (%zu components, %zu triangles, %zu bytes budget): %s\n", i + 1,
                  p.components, p.input_triangles, p.budget_bytes, p.reason.c_str());
    }
  }
}

// A file that is not one retiling (one simplified part, or parts): what --json prints.
nlohmann::json mixed_json(const EncodeArgs& args, const IndexedMesh& mesh, const MixedEncoding& e,
                          double load_seconds, double encode_seconds, const Stopwatch& total) {
  nlohmann::json j = {{"input", args.input},
                      {"output", args.output},
                      {"mode", container_mode_name(static_cast<ContainerMode>(e.file[5]))},
                      {"encode_mode", args.mode},
                      {"bytes", e.file.size()},
                      {"requested_bytes", args.size},
                      {"triangles", e.decoded.num_triangles()},
                      {"vertices", e.decoded.num_vertices()},
                      {"input_triangles", mesh.num_triangles()},
                      {"parts", parts_json(e.parts)},
                      {"timings",
                       {{"load_seconds", load_seconds},
                        {"encode_seconds", encode_seconds},
                        {"total_seconds", total.seconds()}}},
                      {"memory", memory_json()}};
  if (e.simplified && e.parts.size() == 1) {
    j["quantization_bits"] = e.simplified->quantization_bits;
    j["l2_pct"] = e.simplified->l2_pct;
  }
  return j;
}

void print_mixed(const EncodeArgs& args, const IndexedMesh& mesh, const MixedEncoding& e,
                 double encode_seconds) {
  std::printf("%s: %zu triangles -> %s: %zu triangles, %zu vertices, %zu bytes (%zu requested)\n",
              args.input.c_str(), mesh.num_triangles(), args.output.c_str(),
              e.decoded.num_triangles(), e.decoded.num_vertices(), e.file.size(), args.size);
  if (e.simplified && e.parts.size() == 1) {
    std::printf("simplified to %zu triangles, %d-bit positions; L2 %.4g%% of the diagonal\n",
                e.simplified->triangles, e.simplified->quantization_bits, e.simplified->l2_pct);
    // A budget above what the model needs: the file is the input itself, on the grid.
    if (e.simplified->triangles == mesh.num_triangles()) {
      std::printf("the whole mesh fits losslessly at %d bits in %s of %s bytes\n",
                  e.simplified->quantization_bits, with_thousands(e.file.size()).c_str(),
                  with_thousands(args.size).c_str());
    }
  }
  print_choices(e.parts);
  std::printf("%.2f s\n", encode_seconds);
}

// --mode retile where no retiling fits (a triangle, an open sheet narrower than any L the
// budget allows): when the budget holds the whole mesh losslessly, that file is the best that
// fits (it is the input, on the grid), and the note says why; else the retiling's error.
Result<MixedEncoding> whole_mesh_instead(const EncodeArgs& args, const IndexedMesh& mesh,
                                         const SwingWrapperEncodeSettings& settings,
                                         const Status& failure, ProgressLine& line) {
  if (failure.code() != StatusCode::kRetileFailure) return failure;
  EncodeArgs simplify = args;
  simplify.mode = "simplify";
  Result<MixedEncoding> r = encode_sized(simplify, mesh, settings, line);
  if (!r || !r->simplified || r->simplified->triangles != mesh.num_triangles()) return failure;
  if (!args.json) {
    std::fprintf(stderr,
                 "swingwrapper: note: %s: no retiling fits in %zu bytes (%s); the whole mesh "
                 "fits losslessly\n",
                 args.input.c_str(), args.size, failure.message().c_str());
  }
  return r;
}

// --size: the chosen mode's file; a one-part retiling reports as a retiling always has.
void run_sized(const EncodeArgs& args, const IndexedMesh& mesh, const Stopwatch& total,
               double load_seconds) {
  // The settings from the options.
  const SwingWrapperEncodeSettings settings = swingwrapper_settings(encode_request_of(args));
  // Encode at --size in the chosen mode.
  const Stopwatch watch;
  ProgressLine line(!args.json);
  const bool whole = args.mode == "retile" && whole_mesh_fits_losslessly(mesh, args.size);
  if (whole && !args.json) {
    std::fprintf(stderr,
                 "swingwrapper: note: %s: no retiling is tried: %zu bytes hold the whole mesh "
                 "losslessly at 16 bits\n",
                 args.input.c_str(), args.size);
  }
  Result<MixedEncoding> r = encode_sized(args, mesh, settings, line);
  if (!r && args.mode == "retile" && !whole) {
    r = whole_mesh_instead(args, mesh, settings, r.status(), line);
  }
  if (!r) return fail(args.input + ": " + r.status().message());
  const double encode_seconds = watch.seconds();
  // Write the file.
  Status written = write_file_atomic(args.output, r->file);
  if (!written.is_ok()) return fail(written.message());
  // Report: a retiling as before, with the choice; anything else by its parts.
  const bool retiled = r->parts.size() == 1 && r->parts[0].chosen == EncodeMode::kRetile;
  if (!retiled) {
    if (args.json)
      return print_json(mixed_json(args, mesh, *r, load_seconds, encode_seconds, total));
    return print_mixed(args, mesh, *r, encode_seconds);
  }
  const TargetSizeResult& target = *r->retiling;
  if (!target.within_tolerance && !args.json) {
    std::fprintf(stderr, "swingwrapper: warning: %s: %zu bytes requested, %zu obtained: %s\n",
                 args.input.c_str(), args.size, target.best.stats.total_bytes, target.note.c_str());
  }
  if (args.json) {
    nlohmann::json j =
        swingwrapper_json(args, mesh, target.best, target, load_seconds, encode_seconds, total);
    j["encode_mode"] = args.mode;
    j["parts"] = parts_json(r->parts);
    return print_json(j);
  }
  print_swingwrapper(args, mesh, target.best, encode_seconds);
  if (args.mode == "auto") print_choices(r->parts);
}

// --length: one retiling at that L.
void run_at_length(const EncodeArgs& args, const IndexedMesh& mesh, const Stopwatch& total,
                   double load_seconds) {
  // The settings from the options.
  const SwingWrapperEncodeSettings settings = swingwrapper_settings(encode_request_of(args));
  // Encode at --length.
  const Stopwatch watch;
  ProgressLine line(!args.json);
  Result<SwingWrapperEncoding> r = encode_at_length(mesh, settings, line);
  if (!r) return fail(args.input + ": " + r.status().message());
  const double encode_seconds = watch.seconds();
  // Write the file, then report.
  Status written = write_file_atomic(args.output, r->file);
  if (!written.is_ok()) return fail(written.message());
  if (args.json) {
    return print_json(
        swingwrapper_json(args, mesh, *r, TargetSizeResult{}, load_seconds, encode_seconds, total));
  }
  print_swingwrapper(args, mesh, *r, encode_seconds);
}

void run_encode(const EncodeArgs& args) {
  const Stopwatch total;
  Result<IndexedMesh> mesh =
      load_input(args.input, args.repair, args.lossless ? args.weld : !args.no_weld, args.json);
  if (!mesh) return fail(mesh.status().message());
  const double load_seconds = total.seconds();
  if (args.lossless) return run_lossless(args, *mesh, total, load_seconds);
  if (args.size > 0) return run_sized(args, *mesh, total, load_seconds);
  run_at_length(args, *mesh, total, load_seconds);
}

void setup_encode(CLI::App& app) {
  auto args = std::make_shared<EncodeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "encode", "Encode a mesh as .swg: SwingWrapper (--size or --length) or --lossless");
  cmd->add_option("input", args->input, "Input mesh (OBJ, PLY, OFF, STL, glTF)")->required();
  cmd->add_option("-o,--output", args->output, "Output .swg file")->required();
  auto* lossless = cmd->add_flag("--lossless", args->lossless,
                                 "Keep the input's connectivity, quantize its geometry");
  auto* qbits = cmd->add_option("--qbits", args->qbits,
                                "Quantization bits per coordinate (--lossless; by default 12, "
                                "more where 12 would make faces of no area)")
                    ->check(CLI::Range(1, kMaxQuantizationBits))
                    ->capture_default_str();
  auto* size = cmd->add_option("--size", args->size, "Target file size in bytes (sets L)")
                   ->check(CLI::PositiveNumber);
  auto* length = cmd->add_option("--length", args->length, "Edge length L in model units")
                     ->check(CLI::PositiveNumber);
  size->excludes(length);
  size->excludes(lossless);
  length->excludes(lossless);
  cmd->add_option("--snap", args->snap, "Snap threshold as a fraction of L")->capture_default_str();
  cmd->add_option("--angle-bits", args->angle_bits,
                  "Bits per dihedral angle (default: matched to L)")
      ->check(CLI::Range(kMinAngleBits, kMaxAngleBits));
  cmd->add_option("--seed-vertex", args->seed_vertex, "Vertex where retiling starts");
  cmd->add_option("--max-triangles", args->max_triangles,
                  "With --length: stop a retiling whose M' passes N triangles (0: no ceiling)")
      ->capture_default_str();
  add_corners_option(cmd, &args->corners);
  add_adapt_options(cmd, &args->adapt);
  cmd->add_option("--lift", args->lift,
                  "The decoder's last step, vertices moved off M along their normals by the "
                  "umbrella's depth times a strength: auto (fitted to the input, default), off, "
                  "or a strength in (0, 1)")
      ->check(lift_validator())
      ->capture_default_str();
  cmd->add_option("--sharpen", args->sharpen,
                  "Sharp features restored after decoding: auto (flagged when it lowers the L2 "
                  "distance to the input, default) or off")
      ->check(CLI::IsMember({"auto", "off"}))
      ->capture_default_str();
  cmd->add_option("--denoise", args->denoise,
                  "The angles' quantization noise filtered out after decoding, creases kept: "
                  "auto (flagged when it lowers the L2 distance to the input, default) or off")
      ->check(CLI::IsMember({"auto", "off"}))
      ->capture_default_str();
  cmd->add_flag("--paper", args->paper,
                "The paper's coder: 180-degree prediction, clers contexts by previous symbols, "
                "no lift, no sharpening, no denoising");
  cmd->add_option("--threads", args->threads,
                  "Threads for the --size trials (0: two when two cores are free; same file)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  auto* mode = cmd->add_option("--mode", args->mode,
                               "With --size: auto (per part, the better of retiling and "
                               "simplification, measured; default), retile or simplify "
                               "(quadric simplification + the lossless coder)")
                   ->check(CLI::IsMember({"auto", "retile", "simplify"}))
                   ->capture_default_str();
  mode->needs(size);
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->add_flag("--repair", args->repair, "Repair non-manifold input");
  add_no_weld_flag(cmd, &args->no_weld);
  cmd->add_flag("--weld", args->weld,
                "With --lossless: join vertices at the same position (the default of --size and "
                "--length; a lossless file keeps the file's vertices otherwise)")
      ->excludes("--no-weld");
  cmd->callback([args, qbits]() {
    args->qbits_given = qbits->count() > 0;
    if (!args->lossless && args->size == 0 && args->length <= 0) {
      return fail(args->input + ": give --size BYTES, --length L or --lossless");
    }
    run_encode(*args);
  });
}

}  // namespace

SWW_REGISTER_COMMAND("encode", setup_encode);

}  // namespace sww::cli
