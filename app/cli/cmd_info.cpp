// swingwrapper info IN.swg: what a .swg file holds, from its container and payload headers
// (mode, version, counts, sizes) without decoding; --decode also decodes it and times that.
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.h"
#include "command.h"
#include "sww.h"

namespace sww::cli {
namespace {

struct InfoArgs {
  std::string input;
  bool decode = false;
  bool json = false;
  bool repair = false;
};

// --decode: the decoded counts and the decode's time.
Result<nlohmann::json> decode_json(const std::vector<uint8_t>& file) {
  const Stopwatch watch;
  Result<IndexedMesh> mesh = decode_swg(file);
  if (!mesh) return mesh.status();
  const double seconds = watch.seconds();
  return nlohmann::json{{"triangles", mesh->num_triangles()},
                        {"vertices", mesh->num_vertices()},
                        {"decode_seconds", seconds},
                        {"triangles_per_second",
                         seconds > 0 ? static_cast<double>(mesh->num_triangles()) / seconds : 0}};
}

// The text report: the header's fields as --json has them, one per line.
void print_info(const InfoArgs& args, const nlohmann::json& j) {
  std::printf("%s: %s bytes, mode %s, version %s\n", args.input.c_str(), j["bytes"].dump().c_str(),
              j["mode"].get<std::string>().c_str(), j["version"].dump().c_str());
  for (const char* key : {"triangles", "vertices", "components", "holes", "angle_bits", "lift",
                          "sharpen", "sharpen_degrees", "sharpen_passes", "denoise", "adapt",
                          "clers_context", "angle_prediction", "quantization_bits",
                          "quantization_step", "grid", "header_bytes", "payload_bytes"}) {
    if (j.contains(key)) std::printf("  %-18s %s\n", key, j[key].dump().c_str());
  }
  if (j.contains("parts")) {
    for (size_t i = 0; i < j["parts"].size(); ++i) {
      const nlohmann::json& p = j["parts"][i];
      std::printf("  part %-13zu %s, %s bytes, %s triangles", i + 1,
                  p["mode"].get<std::string>().c_str(), p["payload_bytes"].dump().c_str(),
                  p["triangles"].dump().c_str());
      if (p.contains("quantization_bits")) {
        std::printf(", %s-bit positions", p["quantization_bits"].dump().c_str());
      }
      if (p.contains("angle_bits")) std::printf(", %s-bit angles", p["angle_bits"].dump().c_str());
      std::printf("\n");
    }
  }
  std::printf("  %-18s %.3f\n", "bits/triangle", j["bits_per_triangle"]["total"].get<double>());
  if (args.decode) {
    std::printf("  decoded            %s triangles in %.4f s\n",
                j["decoded"]["triangles"].dump().c_str(),
                j["decoded"]["decode_seconds"].get<double>());
  }
}

void run_info(const InfoArgs& args) {
  const Stopwatch total;
  Result<std::vector<uint8_t>> file = read_file(args.input);
  if (!file) return fail(file.status().message());
  // The container's and the payload header's fields.
  Result<nlohmann::json> info = file_info_json(*file);
  if (!info) return fail(args.input + ": " + info.status().message());
  nlohmann::json j = std::move(*info);
  j["input"] = args.input;
  // --decode: decode it and time that.
  if (args.decode) {
    Result<nlohmann::json> decoded = decode_json(*file);
    if (!decoded) return fail(args.input + ": " + decoded.status().message());
    j["decoded"] = std::move(*decoded);
  }
  j["timings"] = {{"total_seconds", total.seconds()}};
  // Report.
  if (args.json) return print_json(j);
  print_info(args, j);
}

void setup_info(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand("info", "Show what a .swg file holds (mode, counts, sizes)");
  cmd->add_option("input", args->input, "Input .swg file")->required();
  cmd->add_flag("--decode", args->decode, "Also decode the file and time it");
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->add_flag("--repair", args->repair, "Accepted for symmetry; .swg files need none");
  cmd->callback([args]() { run_info(*args); });
}

}  // namespace

SWW_REGISTER_COMMAND("info", setup_info);

}  // namespace sww::cli
