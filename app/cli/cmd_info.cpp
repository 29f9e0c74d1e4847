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

const char* clers_context_name(SwClersContext c) {
  return c == SwClersContext::kOrder2 ? "order2" : "geometric";
}

const char* prediction_name(SwAnglePrediction p) {
  switch (p) {
    case SwAnglePrediction::kZero:
      return "zero";
    case SwAnglePrediction::kPrevious:
      return "previous";
    case SwAnglePrediction::kNeighbours:
      return "neighbours";
  }
  return "unknown";
}

// The SwingWrapper payload header's fields into `j`; its face count.
Result<uint64_t> add_swingwrapper_header(const ContainerView& view, nlohmann::json* out) {
  Result<SwingWrapperHeader> h =
      parse_swingwrapper_header(view.payload, view.payload_size, view.payload_size);
  if (!h) return h.status();
  nlohmann::json& j = *out;
  j["triangles"] = h->faces;
  j["vertices"] = h->vertices;
  j["components"] = h->components;
  j["angle_bits"] = h->angle_bits;
  j["lift"] = lift_strength(h->lift);
  j["sharpen"] = h->sharpen;
  if (h->sharpen != 0) {
    // The byte's meaning changed with format version 3 (sharpen/sharpen.h).
    const bool plan = view.version() >= kFirstSharpenPlanVersion;
    const uint8_t threshold = plan ? sharpen_threshold_code(h->sharpen) : h->sharpen;
    j["sharpen_degrees"] = std::acos(sharpen_cos_threshold(threshold)) * 57.29577951308232;
    j["sharpen_passes"] = !plan ? "2 face-split"
                          : valid_sharpen_code(h->sharpen)
                              ? sharpen_plan_name(sharpen_plan(h->sharpen))
                              : "none (no such plan: the file is corrupt)";
  }
  j["denoise"] = h->denoise;
  if (h->sizing.enabled()) j["adapt"] = sizing_json(h->sizing);
  j["clers_context"] = clers_context_name(h->clers_context);
  j["angle_prediction"] = prediction_name(h->angle_prediction);
  j["header_bytes"] = kContainerHeaderSize + h->header_bytes;
  return h->faces;
}

// The lossless header's fields into `j`; its face count (with the hole fans' faces).
Result<uint64_t> add_lossless_header(const ContainerView& view, nlohmann::json* out) {
  Result<LosslessHeader> h = read_lossless_header(view.payload, view.payload_size);
  if (!h) return h.status();
  nlohmann::json& j = *out;
  j["triangles"] = h->faces;
  j["vertices"] = h->vertices;
  j["components"] = h->components;
  j["holes"] = h->holes;
  j["quantization_bits"] = h->quantization_bits;
  j["quantization_step"] = h->quantization_step;
  // The grid's origin and step as stored: four floats (the compact grid) or four doubles.
  j["grid"] = h->compact_grid ? "float" : "double";
  j["header_bytes"] = kContainerHeaderSize + h->header_bytes;
  return h->faces;
}

// The parts table into `j` (each part with its own payload header's fields); the triangles of
// all parts (the table's counts).
Result<uint64_t> add_parts_header(const ContainerView& view, nlohmann::json* out) {
  Result<std::vector<PartEntry>> table =
      read_parts_table(view.payload, view.payload_size, view.payload_size);
  if (!table) return table.status();
  nlohmann::json parts = nlohmann::json::array();
  uint64_t triangles = 0;
  for (size_t i = 0; i < table->size(); ++i) {
    const PartEntry& e = (*table)[i];
    ContainerView sub = view;
    sub.header.mode = e.mode;
    sub.payload = view.payload + e.payload_offset;
    sub.payload_size = e.payload_size;
    nlohmann::json p = {{"mode", e.mode == ContainerMode::kSwingWrapper ? "retiled"
                                 : e.simplified                         ? "simplified"
                                                                        : "lossless"},
                        {"payload_bytes", e.payload_size}};
    Result<uint64_t> faces = e.mode == ContainerMode::kSwingWrapper
                                 ? add_swingwrapper_header(sub, &p)
                                 : add_lossless_header(sub, &p);
    if (!faces) {
      return Status(faces.status().code(),
                    "part " + std::to_string(i + 1) + ": " + faces.status().message());
    }
    p["triangles"] = e.triangles;  // as decoded (without hole faces)
    p.erase("header_bytes");
    triangles += e.triangles;
    parts.push_back(std::move(p));
  }
  (*out)["triangles"] = triangles;
  (*out)["parts"] = std::move(parts);
  (*out)["header_bytes"] = kContainerHeaderSize + (*table)[0].payload_offset;
  return triangles;
}

// The payload's fields as its mode has them.
Result<uint64_t> add_payload_header(const ContainerView& view, nlohmann::json* j) {
  switch (view.mode()) {
    case ContainerMode::kSwingWrapper:
      return add_swingwrapper_header(view, j);
    case ContainerMode::kParts:
      return add_parts_header(view, j);
    case ContainerMode::kLossless:
      break;
  }
  Result<uint64_t> faces = add_lossless_header(view, j);
  if (!faces) return faces.status().with_context("lossless header");
  return faces;
}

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
void print_info(const InfoArgs& args, const ContainerView& view, size_t bytes,
                const nlohmann::json& j) {
  std::printf("%s: %zu bytes, mode %s, version %d\n", args.input.c_str(), bytes,
              container_mode_name(view.mode()), static_cast<int>(view.version()));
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
  // The container: mode, version and payload.
  Result<ContainerView> view = parse_container(file->data(), file->size());
  if (!view) return fail(args.input + ": " + view.status().message());
  nlohmann::json j = {{"input", args.input},
                      {"bytes", file->size()},
                      {"mode", container_mode_name(view->mode())},
                      {"version", view->version()},
                      {"payload_bytes", view->payload_size}};
  // The payload header of the mode.
  Result<uint64_t> faces = add_payload_header(*view, &j);
  if (!faces) return fail(args.input + ": " + faces.status().message());
  j["bits_per_triangle"] = {
      {"total",
       *faces > 0 ? 8.0 * static_cast<double>(file->size()) / static_cast<double>(*faces) : 0.0}};
  // --decode: decode it and time that.
  if (args.decode) {
    Result<nlohmann::json> decoded = decode_json(*file);
    if (!decoded) return fail(args.input + ": " + decoded.status().message());
    j["decoded"] = std::move(*decoded);
  }
  j["timings"] = {{"total_seconds", total.seconds()}};
  // Report.
  if (args.json) return print_json(j);
  print_info(args, *view, file->size(), j);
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
