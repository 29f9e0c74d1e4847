// swingwrapper decode IN.swg -o OUT.(obj|ply|off|glb|gltf): decodes a .swg file of either mode
// (core/codec/stream_decoder.h) and saves the mesh atomically.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.h"
#include "command.h"
#include "sww.h"

namespace sww::cli {
namespace {

struct DecodeArgs {
  std::string input, output;
  bool json = false;
  bool repair = false;  // accepted for symmetry with the other commands; decoded meshes are valid
  std::string sharpen = "auto";  // auto (as the file says), on or off
};

DecodeOptions decode_options(const std::string& sharpen) {
  DecodeOptions options;
  if (sharpen == "on") options.sharpen = SharpenMode::kOn;
  if (sharpen == "off") options.sharpen = SharpenMode::kOff;
  return options;
}

// Whether the decoder sharpened: the file's flag, unless overridden.
bool sharpened(const std::vector<uint8_t>& file, const std::string& sharpen) {
  if (sharpen != "auto") return sharpen == "on";
  Result<ContainerView> view = parse_container(file.data(), file.size());
  if (!view || view->mode() != ContainerMode::kSwingWrapper) return false;
  Result<SwingWrapperHeader> h =
      parse_swingwrapper_header(view->payload, view->payload_size, view->payload_size);
  return h && h->sharpen != 0;
}

void run_decode(const DecodeArgs& args) {
  const Stopwatch total;
  Result<std::vector<uint8_t>> file = read_file(args.input);
  if (!file) return fail(file.status().message());
  const double read_seconds = total.seconds();
  const Stopwatch watch;
  Result<IndexedMesh> mesh = decode_swg(*file, decode_options(args.sharpen));
  if (!mesh) return fail(args.input + ": " + mesh.status().message());
  const double decode_seconds = watch.seconds();
  Status saved = save_mesh(args.output, *mesh);
  if (!saved.is_ok()) return fail(saved.message());
  Result<ContainerHeader> header = parse_container_header(file->data(), file->size());
  const char* mode = header ? container_mode_name(header->mode) : "unknown";
  const double t = mesh->num_triangles() > 0 ? static_cast<double>(mesh->num_triangles()) : 1;
  const double bits = 8.0 * static_cast<double>(file->size()) / t;
  if (args.json) {
    print_json({{"input", args.input},
                {"output", args.output},
                {"mode", mode},
                {"bytes", file->size()},
                {"triangles", mesh->num_triangles()},
                {"vertices", mesh->num_vertices()},
                {"sharpened", sharpened(*file, args.sharpen)},
                {"bits_per_triangle", {{"total", bits}}},
                {"triangles_per_second", decode_seconds > 0 ? t / decode_seconds : 0},
                {"timings",
                 {{"read_seconds", read_seconds},
                  {"decode_seconds", decode_seconds},
                  {"total_seconds", total.seconds()}}}});
    return;
  }
  std::printf(
      "%s (%s, %zu bytes) -> %s: %zu triangles, %zu vertices, %.3f bits per triangle, "
      "decoded in %.3f s\n",
      args.input.c_str(), mode, file->size(), args.output.c_str(), mesh->num_triangles(),
      mesh->num_vertices(), bits, decode_seconds);
}

void setup_decode(CLI::App& app) {
  auto args = std::make_shared<DecodeArgs>();
  CLI::App* cmd = app.add_subcommand("decode", "Decode a .swg file to OBJ, PLY, OFF or glTF");
  cmd->add_option("input", args->input, "Input .swg file")->required();
  cmd->add_option("-o,--output", args->output,
                  "Output mesh: .obj, .ply, .off (exact doubles), .glb or .gltf (binary or JSON "
                  "glTF 2.0, one self-contained file; positions rounded to float)")
      ->required();
  cmd->add_option("--sharpen", args->sharpen,
                  "Restore sharp features: auto (as the file's flag says, default), on, off")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->add_flag("--repair", args->repair, "Accepted for symmetry; decoded meshes need none");
  cmd->callback([args]() { run_decode(*args); });
}

}  // namespace

SWW_REGISTER_COMMAND("decode", setup_decode);

}  // namespace sww::cli
