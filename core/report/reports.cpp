// The JSON reports of `info` and `measure` (see reports.h).
#include "report/reports.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "bitstream/container.h"
#include "codec/lossless_codec.h"
#include "codec/parts_codec.h"
#include "codec/swingwrapper_codec.h"
#include "geometry/lift.h"
#include "sharpen/sharpen.h"

namespace sww {
namespace {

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

}  // namespace

Result<nlohmann::json> file_info_json(const std::vector<uint8_t>& file) {
  // The container: mode, version and payload.
  Result<ContainerView> view = parse_container(file.data(), file.size());
  if (!view) return view.status();
  nlohmann::json j = {{"bytes", file.size()},
                      {"mode", container_mode_name(view->mode())},
                      {"version", view->version()},
                      {"payload_bytes", view->payload_size}};
  // The payload header of the mode.
  Result<uint64_t> faces = add_payload_header(*view, &j);
  if (!faces) return faces.status();
  j["bits_per_triangle"] = {
      {"total",
       *faces > 0 ? 8.0 * static_cast<double>(file.size()) / static_cast<double>(*faces) : 0.0}};
  return j;
}

nlohmann::json sizing_json(const SizingParams& p) {
  return {{"strength", p.strength / 100.0},
          {"signal", p.signal_name()},
          {"angles", p.matched_angles() ? "matched" : "fixed"},
          {"range", p.enabled() ? p.range / 10.0 : 1.0},
          {"grading", 1 + p.grading / 64.0}};
}

namespace {

nlohmann::json stats_json(const DistanceStats& s) {
  return {{"mean", s.mean},         {"rms", s.rms},         {"max", s.max},
          {"mean_pct", s.mean_pct}, {"rms_pct", s.rms_pct}, {"max_pct", s.max_pct},
          {"samples", s.samples}};
}

}  // namespace

nlohmann::json distance_json(const SurfaceDistance& d) {
  const double measure_seconds =
      d.timings.build_seconds + d.timings.forward_seconds + d.timings.backward_seconds;
  return {{"forward", stats_json(d.forward)},
          {"backward", stats_json(d.backward)},
          {"symmetric", stats_json(d.symmetric)},
          {"diagonal", d.diagonal},
          {"timings",
           {{"build_seconds", d.timings.build_seconds},
            {"forward_seconds", d.timings.forward_seconds},
            {"backward_seconds", d.timings.backward_seconds},
            {"measure_seconds", measure_seconds}}}};
}

}  // namespace sww
