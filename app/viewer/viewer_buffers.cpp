// The viewer's GPU buffers, one per view, rebuilt only when their data changes: M, the error
// map, the L_g map, the partition with its paths, the clers labels, the step-through's and the
// failure's overlays, and the stream demo's mesh as the decoder grows it (see viewer_app.h).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "palette.h"
#include "viewer_app.h"

namespace sww::viewer {
namespace {

// Overlay colours: gate, circle, candidates, sample, snap radius, tip, failure.
constexpr Rgba8 kGateColor{255, 230, 0, 255};
constexpr Rgba8 kCircleColor{255, 255, 255, 255};
constexpr Rgba8 kCandidateColor{255, 140, 0, 255};
constexpr Rgba8 kSampleColor{0, 255, 120, 255};
constexpr Rgba8 kSnapColor{0, 200, 255, 255};
constexpr Rgba8 kTipColor{255, 0, 200, 255};
constexpr Rgba8 kFailureColor{255, 30, 30, 255};
constexpr Rgba8 kPathColor{20, 20, 20, 255};
constexpr Rgba8 kHighlightColor{255, 255, 255, 255};
constexpr Rgba8 kOriginalColor{190, 175, 150, 255};

// `mesh` coloured by its per-vertex `distances` on the error scale from 0 to `scale`.
void upload_error_colours(const IndexedMesh& mesh, const std::vector<double>& distances,
                          double scale, GlBuffer& buffer) {
  const std::vector<Rgba8> vertex_colors = error_vertex_colors(distances, scale);
  const std::vector<glm::vec3> normals = vertex_normals(mesh.positions, mesh.triangles);
  SoupColors colors;
  colors.per_vertex = &vertex_colors;
  const IndexedDrawData data = build_indexed(mesh.positions, mesh.triangles, normals, colors);
  buffer.upload_indexed(data.vertices, data.indices);
}

glm::dvec3 position_or_zero(const std::vector<glm::dvec3>& positions, uint32_t v) {
  return v < positions.size() ? positions[v] : glm::dvec3(0.0);
}

}  // namespace

void ViewerApp::upload_original() {
  const std::vector<glm::vec3> normals =
      vertex_normals(model_->mesh.positions, model_->mesh.triangles);
  SoupColors colors;
  colors.uniform = kOriginalColor;
  const IndexedDrawData data =
      build_indexed(model_->mesh.positions, model_->mesh.triangles, normals, colors);
  original_buf_.upload_indexed(data.vertices, data.indices);
}

void ViewerApp::upload_error() {
  if (!model_) return;
  const bool retiled = retiled_ && retiled_->measured;
  const bool on_input = retiled && error_on_input_;
  const ShownCoding coding = shown();
  const IndexedMesh& mesh = on_input ? model_->mesh : retiled ? *coding.mesh : model_->decoded;
  const std::vector<double>& distances = on_input  ? *coding.input_distances
                                         : retiled ? *coding.vertex_distances
                                                   : model_->decoded_distances;
  if (!retiled) {
    error_source_ = "lossless-decoded M (12-bit) to M";
  } else {
    error_source_ = on_input ? "M to retiled M'" : "retiled M' to M";
    if (coding.sharpened) {
      error_source_ += ", sharpened";
    } else if (retiled_->stats.sharpen != 0) {
      error_source_ += ", unsharpened (flagged)";
    }
  }
  error_max_ = 0.0;
  if (retiled) {
    error_max_ = coding_error_max(*retiled_, on_input);
  } else {
    for (double d : distances) {
      if (std::isfinite(d)) error_max_ = std::max(error_max_, d);
    }
  }
  upload_error_colours(mesh, distances, error_max_, error_buf_);
  upload_simplified();  // on the same scale
}

void ViewerApp::upload_simplified() {
  simplified_buf_.clear();
  simplified_error_max_ = 0;
  if (!model_ || !retiled_ || !retiled_->simplified) return;
  const CodingView& view = *retiled_->simplified;
  const bool on_input = error_on_input_;
  const IndexedMesh& mesh = on_input ? model_->mesh : view.mesh;
  const std::vector<double>& distances = on_input ? view.input_distances : view.vertex_distances;
  // The error view's scale: coding_error_max() spans both candidates.
  simplified_error_max_ = coding_error_max(*retiled_, on_input);
  upload_error_colours(mesh, distances, simplified_error_max_, simplified_buf_);
}

void ViewerApp::upload_lengths() {
  // M' as coded, each face by its vertices' mean L_g / L (flat: one colour per face); before a
  // coding, or after a failed one, nothing.
  lengths_buf_.clear();
  length_min_ = length_max_ = length_span_ = 1.0;
  if (!retiled_ || !retiled_->encoded) return;
  const std::vector<double>& ratios = retiled_->face_length_ratios;
  if (!ratios.empty()) {
    const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
    length_min_ = *lo;
    length_max_ = *hi;
  }
  length_span_ = length_ratio_span(ratios);
  const std::vector<Rgba8> face_colors = length_ratio_colors(ratios, length_span_);
  SoupColors colors;
  colors.per_face = &face_colors;
  const IndexedMesh& mesh = retiled_->mesh;
  lengths_buf_.upload(
      build_soup(mesh.positions, mesh.triangles, 0, mesh.num_triangles(), nullptr, colors));
}

void ViewerApp::upload_retile_display() {
  // Partition of M, one colour per triangloid, the marked or offending one highlighted.
  std::vector<Rgba8> part_colors = triangloid_face_colors(display_.partition_ids);
  if (display_.highlight_triangloid >= 0) {
    for (size_t f = 0; f < part_colors.size(); ++f) {
      if (display_.partition_ids[f] == display_.highlight_triangloid) {
        part_colors[f] = display_.highlight_is_failure ? kFailureColor : kHighlightColor;
      }
    }
  }
  SoupColors colors;
  colors.per_face = &part_colors;
  const IndexedMesh& part = display_.partition;
  const std::vector<glm::vec3> part_normals = vertex_normals(part.positions, part.triangles);
  partition_buf_.upload(
      build_soup(part.positions, part.triangles, 0, part.num_triangles(), &part_normals, colors));
  std::vector<LineVertex> lines;
  for (const auto& path : display_.paths) append_polyline(path, false, kPathColor, &lines);
  paths_buf_.upload(lines);

  // M' coloured by label (sharpened: the decoder's labels, split parts apart); flat normals
  // (nullptr): its triangles are large.
  const bool sharpened = !display_.sharpened_labels.empty();
  const IndexedMesh& shown_mesh = sharpened ? display_.sharpened_mesh : display_.mesh;
  const std::vector<Rgba8> label_colors =
      sharpened ? face_label_colors(display_.sharpened_labels) : clers_face_colors(display_.labels);
  SoupColors clers;
  clers.per_face = &label_colors;
  clers_buf_.upload(build_soup(shown_mesh.positions, shown_mesh.triangles, 0,
                               shown_mesh.num_triangles(), nullptr, clers));
}

void ViewerApp::upload_step_overlay() {
  std::vector<LineVertex> lines;
  if (stepper_ && stepper_->last_step()) {
    const RetileStep& s = *stepper_->last_step();
    const std::vector<glm::dvec3>& pos = display_.mesh.positions;
    const glm::dvec3 a = position_or_zero(pos, s.gate_a), b = position_or_zero(pos, s.gate_b);
    const double mark = std::max(s.circle_radius * 0.12, 1e-9);
    // The gate, the sampling circle in the gate's bisecting plane, where it meets M.
    append_polyline({a, b}, false, kGateColor, &lines);
    append_circle(s.circle_center, s.circle_axis, s.circle_radius, 48, kCircleColor, &lines);
    for (const glm::dvec3& c : s.candidates) append_cross(c, mark, kCandidateColor, &lines);
    if (s.has_sample) {
      // The chosen sample and the snap radius around it (drawn in the circle's plane).
      append_cross(s.sample, mark * 1.6, kSampleColor, &lines);
      append_circle(s.sample, s.circle_axis, s.snap_radius, 32, kSnapColor, &lines);
    }
    // The tip: the new triangle's third vertex, joined to both gate ends.
    const glm::dvec3 tip = position_or_zero(pos, s.tip);
    append_polyline({a, tip, b}, false, kTipColor, &lines);
  }
  step_lines_buf_.upload(lines);
}

void ViewerApp::upload_failure_overlay(const RetileFailure& failure,
                                       const std::vector<glm::dvec3>& pos) {
  std::vector<LineVertex> lines;
  const double mark = camera_.scene_radius() * 0.04;
  append_cross(failure.point, mark, kFailureColor, &lines);
  if (failure.gate_a < pos.size() && failure.gate_b < pos.size()) {
    append_polyline({pos[failure.gate_a], pos[failure.gate_b]}, false, kFailureColor, &lines);
  }
  failure_lines_buf_.upload(lines);
}

void ViewerApp::reset_stream() {
  if (!model_) return;
  stream_.set_decode_options(sharpen_decode_options(sharpen_));
  if (retiled_ && retiled_->delivered) {
    stream_.reset(retiled_->delivered);
    char at_length[64];
    std::snprintf(at_length, sizeof at_length, " (at L = %.5g)", retiled_->settings.edge_length);
    const std::string target =
        retiled_->settings.length_mode()
            ? std::string(at_length)
            : " (target " + std::to_string(retiled_->settings.target_bytes) + " B)";
    const std::vector<PartReport>& parts = retiled_->parts;
    if (parts.size() > 1) {
      size_t retiled = 0;
      for (const PartReport& part : parts) retiled += part.chosen == EncodeMode::kRetile ? 1 : 0;
      stream_label_ = "parts .swg of M, " + std::to_string(retiled) + " retiled and " +
                      std::to_string(parts.size() - retiled) + " simplified" + target;
    } else if (!parts.empty() && parts.front().chosen == EncodeMode::kSimplify) {
      stream_label_ = "simplified lossless .swg of M" + target;
    } else {
      stream_label_ = "SwingWrapper .swg of M'" + target;
    }
  } else {
    stream_.reset(model_->swg);
    stream_label_ = "lossless .swg of M (no retiling yet)";
  }
  stream_.set_bandwidth(stream_bandwidth_);
  stream_buf_.clear();
  stream_drawn_ = 0;
  stream_final_ = false;
}

void ViewerApp::advance_stream(float dt_seconds) {
  stream_.advance(dt_seconds);
  const StreamDecoder& decoder = stream_.decoder();
  const size_t have = decoder.triangles().size();
  if (have < stream_drawn_ || (stream_final_ && !decoder.done())) {  // rewound
    stream_buf_.clear();
    stream_drawn_ = 0;
    stream_final_ = false;
  }
  // Once done, the decoder's last steps may have moved vertices (the lift) and rewritten faces
  // in place (the sharpening): the finished mesh is drawn anew, once.
  if (decoder.done() && !stream_final_) {
    stream_buf_.clear();
    stream_drawn_ = 0;
    stream_final_ = true;
  }
  if (have == stream_drawn_ || !model_) return;
  // Colour by arrival order, so that the traversal's growth shows; the parts the sharpener
  // appended come last, in the split colour.
  // Until the count is known (holes, sharpening), the header's estimate spreads the colours.
  const size_t expected = std::max<size_t>(decoder.announced_triangles(), 1);
  const std::vector<uint8_t>& labels = decoder.labels();
  std::vector<Rgba8> face_colors(have);
  for (size_t f = stream_drawn_; f < have; ++f) {
    face_colors[f] = f < labels.size() && labels[f] == kSplitFaceLabel
                         ? split_face_color()
                         : error_color(static_cast<double>(f) / static_cast<double>(expected));
  }
  SoupColors colors;
  colors.per_face = &face_colors;
  stream_buf_.append(
      build_soup(decoder.positions(), decoder.triangles(), stream_drawn_, have, nullptr, colors));
  stream_drawn_ = have;
}

}  // namespace sww::viewer
