// Loading, lossless coding and SwingWrapper coding for the viewer (see model_pipeline.h).
#include "model_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <unordered_map>

#include "edge_lengths.h"
#include "palette.h"
#include "sww.h"

namespace sww::viewer {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

Status cancelled() {
  return Status(StatusCode::kCancelled, "cancelled");
}

// Per vertex of M, its distance to `test`.
Result<std::vector<double>> input_distances_to(const LoadedModel& model, const IndexedMesh& test) {
  Result<SurfaceIndex> index = SurfaceIndex::build(test);
  if (!index) return index.status();
  return vertex_distances(model.mesh, *index);
}

// The measuring part shared by both pipelines: per-vertex distances of `test` to M and the
// two-sided surface distance.
Status measure_against(const LoadedModel& model, const IndexedMesh& test,
                       std::vector<double>* vertex_distance, SurfaceDistance* distance) {
  *vertex_distance = vertex_distances(test, *model.surface_index);
  Result<SurfaceDistance> measured = measure_surface_distance(model.mesh, test);
  if (!measured) return measured.status();
  *distance = *measured;
  return Status::ok();
}

// Both sides of a coding's error: measure_against(), and per vertex of M its distance to `test`
// (input_distances_to()).
Status measure_both_ways(const LoadedModel& model, const IndexedMesh& test,
                         std::vector<double>* vertex_distance, std::vector<double>* input_distance,
                         SurfaceDistance* distance) {
  SWW_RETURN_IF_ERROR(measure_against(model, test, vertex_distance, distance));
  Result<std::vector<double>> input = input_distances_to(model, test);
  if (!input) return input.status();
  *input_distance = std::move(*input);
  return Status::ok();
}

}  // namespace

std::vector<std::vector<glm::dvec3>> partition_boundaries(const IndexedMesh& partition,
                                                          const std::vector<int32_t>& ids) {
  // Each undirected edge meets its first face here; the second face compares ids with it.
  std::unordered_map<uint64_t, int32_t> first_face_id;
  first_face_id.reserve(partition.triangles.size() * 2);
  std::vector<std::vector<glm::dvec3>> lines;
  for (size_t f = 0; f < partition.triangles.size() && f < ids.size(); ++f) {
    const Triangle& t = partition.triangles[f];
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = t[i], b = t[(i + 1) % 3];
      const uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      const auto [at, inserted] = first_face_id.emplace(key, ids[f]);
      if (!inserted && at->second != ids[f]) {
        lines.push_back({partition.positions[a], partition.positions[b]});
      }
    }
  }
  return lines;
}

Result<LoadedModel> load_model(const std::string& path, JobProgress& progress) {
  LoadedModel model;
  model.path = path;
  // load_mesh: read and validate M.
  progress.set(0.02f, "loading");
  Result<IndexedMesh> mesh = load_mesh(path, LoadOptions{}, &model.report);
  if (!mesh) return mesh.status();
  model.mesh = std::move(*mesh);
  model.bounds = mesh_bounds(model.mesh);
  model.area = mesh_area(model.mesh);
  if (progress.is_cancelled()) return cancelled();

  // encode_lossless: the .swg the stream demo plays.
  progress.set(0.15f, "encoding (lossless)");
  const Clock::time_point encode_start = Clock::now();
  Result<std::vector<uint8_t>> swg = encode_lossless(model.mesh, {}, &model.lossless);
  if (!swg) return swg.status().with_context(path);
  model.encode_ms = ms_since(encode_start);
  model.swg = std::make_shared<const std::vector<uint8_t>>(std::move(*swg));
  if (progress.is_cancelled()) return cancelled();

  // decode_swg: timing and the decoded mesh for the quantization error map.
  progress.set(0.35f, "decoding");
  const Clock::time_point decode_start = Clock::now();
  Result<IndexedMesh> decoded = decode_swg(*model.swg);
  if (!decoded) return decoded.status().with_context(path + ": decoding its own .swg");
  model.decode_ms = ms_since(decode_start);
  model.decoded = std::move(*decoded);
  if (progress.is_cancelled()) return cancelled();

  // SurfaceIndex::build and measure: distance of the decoded mesh to M.
  progress.set(0.5f, "measuring (decoded vs M)");
  Result<SurfaceIndex> index = SurfaceIndex::build(model.mesh);
  if (!index) return index.status().with_context(path);
  model.surface_index = std::make_shared<const SurfaceIndex>(std::move(*index));
  SWW_RETURN_IF_ERROR(
      measure_against(model, model.decoded, &model.decoded_distances, &model.decoded_distance));
  progress.set(1.0f, "done");
  return model;
}

void drop_hole_faces(const std::vector<uint8_t>& holes, IndexedMesh* mesh,
                     std::vector<Clers>* labels) {
  size_t kept = 0;
  for (size_t f = 0; f < mesh->triangles.size(); ++f) {
    if (f < holes.size() && holes[f] != 0) continue;
    mesh->triangles[kept] = mesh->triangles[f];
    if (f < labels->size()) (*labels)[kept] = (*labels)[f];
    ++kept;
  }
  mesh->triangles.resize(kept);
  labels->resize(std::min(labels->size(), kept));
}

namespace {

// The views of a coded M': the delivered mesh, the labels of its faces (face_labels has one per
// face of the traversal mesh, hole faces included, in the same order) and their L_g.
Status show_encoding(const RetileResult& retiled, RetiledModel* out) {
  out->mesh = without_holes(retiled);
  out->labels.clear();
  out->labels.reserve(out->mesh.num_triangles());
  for (size_t f = 0; f < retiled.face_labels.size(); ++f) {
    if (f < retiled.hole_faces.size() && retiled.hole_faces[f]) continue;
    out->labels.push_back(retiled.face_labels[f]);
  }
  out->partition = retiled.partition;
  out->partition_ids = retiled.partition_ids;
  out->paths = partition_boundaries(out->partition, out->partition_ids);
  out->histogram = clers_histogram(out->labels);
  out->retile_stats = retiled.stats;
  out->seed_vertex = retiled.seed_vertex;
  out->avoided = retiled.avoided;
  out->sizing = retiled.sizing;
  out->reference_curvature = retiled.reference_curvature;
  Result<std::vector<double>> lengths = vertex_edge_lengths(retiled);
  if (!lengths) return lengths.status();
  out->face_length_ratios = face_length_ratios(retiled, *lengths);
  return Status::ok();
}

// No trial retiled: runs the retiler once more at the first trial's L, step by step, to show
// where sampling fails and M' as far as it got.
Status show_failure(const LoadedModel& model, const RetileOptions& options, JobProgress& progress,
                    RetiledModel* out) {
  progress.set(0.8f, "locating the failure");
  Result<std::unique_ptr<Retiler>> retiler = Retiler::create(model.mesh, options);
  if (!retiler) return retiler.status();
  Status status;
  while (!(*retiler)->finished() && status.is_ok()) {
    if (progress.is_cancelled()) return cancelled();
    status = (*retiler)->step();
  }
  if (!status && status.code() != StatusCode::kRetileFailure) return status;
  RetileSnapshot snapshot = (*retiler)->snapshot();
  if (snapshot.failure) {
    // A Retiler run alone leaves the failure's thickness unknown (retiler.h).
    out->failure = snapshot.failure;
    measure_failure_thickness(model.mesh, &*out->failure);
    out->failure_message = out->failure->message();
  }
  out->mesh = std::move(snapshot.mesh);
  out->labels = std::move(snapshot.labels);
  drop_hole_faces(snapshot.hole_faces, &out->mesh, &out->labels);
  out->partition = std::move(snapshot.partition);
  out->partition_ids = std::move(snapshot.partition_ids);
  out->paths = std::move(snapshot.paths);
  out->histogram = clers_histogram(out->labels);
  return Status::ok();
}

// The sharpened M' of a flagged file, as a streaming receiver gets it (with its labels), and
// its distance to M.
Result<SharpenedView> decode_sharpened(const LoadedModel& model, const std::vector<uint8_t>& file) {
  StreamDecoder decoder(sharpen_decode_options(true));
  SWW_RETURN_IF_ERROR(decoder.feed(file.data(), file.size()));
  if (!decoder.done()) {
    return Status(StatusCode::kTruncated, "the SwingWrapper .swg ends before its last face");
  }
  SharpenedView view;
  view.mesh = decoder.mesh();
  view.labels = decoder.labels();
  view.split_faces =
      static_cast<size_t>(std::count(view.labels.begin(), view.labels.end(), kSplitFaceLabel));
  SWW_RETURN_IF_ERROR(measure_both_ways(model, view.mesh, &view.vertex_distances,
                                        &view.input_distances, &view.distance));
  return view;
}

}  // namespace

double coding_error_max(const RetiledModel& retiled, bool on_input) {
  double largest = 0.0;
  auto take = [&largest](const std::vector<double>& distances) {
    for (double d : distances) {
      if (std::isfinite(d)) largest = std::max(largest, d);
    }
  };
  take(on_input ? retiled.input_distances : retiled.vertex_distances);
  if (retiled.sharpened) {
    take(on_input ? retiled.sharpened->input_distances : retiled.sharpened->vertex_distances);
  }
  if (retiled.simplified) {
    take(on_input ? retiled.simplified->input_distances : retiled.simplified->vertex_distances);
  }
  return largest;
}

DecodeOptions sharpen_decode_options(bool sharpen) {
  DecodeOptions options;
  options.sharpen = sharpen ? SharpenMode::kAuto : SharpenMode::kOff;
  return options;
}

ShownCoding shown_coding(const RetiledModel& retiled, bool sharpen) {
  ShownCoding shown;
  if (sharpen && retiled.sharpened) {
    shown.mesh = &retiled.sharpened->mesh;
    shown.vertex_distances = &retiled.sharpened->vertex_distances;
    shown.input_distances = &retiled.sharpened->input_distances;
    shown.distance = &retiled.sharpened->distance;
    shown.sharpened = true;
    return shown;
  }
  shown.mesh = &retiled.mesh;
  shown.vertex_distances = &retiled.vertex_distances;
  shown.input_distances = &retiled.input_distances;
  shown.distance = &retiled.distance;
  return shown;
}

namespace {

// The job's progress for the retiling trials: each trial's outcome (kept in `trials`) and the
// triangles the trials under way have grown.
struct TrialProgress {
  std::function<void(const SwingWrapperTrial&)> on_trial;
  std::function<void(size_t, size_t)> on_growth;
};

TrialProgress trial_progress(const TargetSizeOptions& target, JobProgress& progress,
                             std::vector<SwingWrapperTrial>* trials) {
  TrialProgress out;
  const int max_trials = target.max_trials;
  out.on_trial = [&progress, trials, max_trials](const SwingWrapperTrial& trial) {
    trials->push_back(trial);
    char stage[96];
    if (trial.ok) {
      std::snprintf(stage, sizeof stage, "coding: trial %zu, L = %.4g: %zu bytes", trials->size(),
                    trial.requested_length, trial.bytes);
    } else {
      std::snprintf(stage, sizeof stage, "coding: trial %zu, L = %.4g: retiling failed",
                    trials->size(), trial.requested_length);
    }
    const double share = static_cast<double>(trials->size()) / max_trials;
    progress.set(static_cast<float>(0.6 * std::min(share, 1.0)), stage);
  };
  // The trials under way (two at once on two cores) show the triangles they have grown.
  out.on_growth = [&progress](size_t trial, size_t triangles) {
    char stage[96];
    std::snprintf(stage, sizeof stage, "coding: trial %zu, %zu triangles grown", trial, triangles);
    progress.set(progress.fraction(), stage);
  };
  return out;
}

// encode_mixed() in the mode asked, with the job's progress; cancelled between trials.
Result<MixedEncoding> encode_in_mode(const LoadedModel& model,
                                     const SwingWrapperEncodeSettings& codec,
                                     const RetileSettings& settings, JobProgress& progress,
                                     std::vector<SwingWrapperTrial>* trials) {
  MixedEncodeSettings mixed;
  mixed.mode = settings.mode;
  mixed.retile = codec;
  mixed.size.target_bytes = static_cast<size_t>(settings.target_bytes);
  const TrialProgress report = trial_progress(mixed.size, progress, trials);
  mixed.size.on_growth = report.on_growth;
  return encode_mixed(model.mesh, mixed, report.on_trial,
                      [&progress] { return progress.is_cancelled(); });
}

// encode_to_size of the whole M, for the retiling views of a file of several parts.
Result<TargetSizeResult> encode_near_target(const LoadedModel& model,
                                            const SwingWrapperEncodeSettings& codec,
                                            TargetSizeOptions target, JobProgress& progress,
                                            std::vector<SwingWrapperTrial>* trials) {
  const TrialProgress report = trial_progress(target, progress, trials);
  target.on_growth = report.on_growth;
  return encode_to_size(model.mesh, codec, target, report.on_trial,
                        [&progress] { return progress.is_cancelled(); });
}

// A file decoded (as delivered, sharpened when flagged) and measured against M.
Result<CodingView> view_of(const LoadedModel& model, std::vector<uint8_t> file) {
  CodingView view;
  Result<IndexedMesh> decoded = decode_swg(file);
  if (!decoded) return decoded.status();
  view.mesh = std::move(*decoded);
  view.triangles = view.mesh.num_triangles();
  view.swg = std::make_shared<const std::vector<uint8_t>>(std::move(file));
  SWW_RETURN_IF_ERROR(measure_both_ways(model, view.mesh, &view.vertex_distances,
                                        &view.input_distances, &view.distance));
  return view;
}

// The simplification of the whole M at the target: the one-part coding's own candidate, or a
// search of its own.
Status show_simplified(const LoadedModel& model, const RetileSettings& settings,
                       std::optional<SimplifiedEncoding> done, JobProgress& progress,
                       RetiledModel* out) {
  progress.set(0.65f, "simplifying at the same bytes");
  const Clock::time_point start = Clock::now();
  if (!done) {
    Result<SimplifiedEncoding> simplified =
        encode_simplified_to_size(model.mesh, static_cast<size_t>(settings.target_bytes));
    if (!simplified) {
      if (simplified.status().code() == StatusCode::kCancelled) return simplified.status();
      out->simplify_failure = simplified.status().message();
      return Status::ok();
    }
    done = std::move(*simplified);
  }
  const int bits = done->quantization_bits;
  Result<CodingView> view = view_of(model, std::move(done->file));
  if (!view) return view.status().with_context("decoding the simplified .swg");
  view->quantization_bits = bits;
  view->encode_ms = ms_since(start);
  out->simplified = std::move(*view);
  return Status::ok();
}

// The options of the step-by-step rerun after no trial retiled: the paper's L for the target
// and a uniform field, since the field's reference curvature only comes from a retiling (the
// rerun shows where the uniform field fails).
RetileOptions failure_rerun_options(const LoadedModel& model, const RetileSettings& settings,
                                    const RetileOptions& retile, size_t target_bytes) {
  RetileOptions options = retile;
  options.adapt = SizingOptions{};
  options.edge_length = paper_edge_length(model.area, target_bytes);
  if (settings.auto_angle_bits) {
    options.angle_bits = auto_angle_bits(options.edge_length, model.bounds.diagonal());
  }
  return options;
}

// The chosen trial: its file, its stats and last-step fits, and the views of its M'.
Status take_best(TargetSizeResult coded, RetiledModel* out) {
  out->encoded = true;
  out->within_tolerance = coded.within_tolerance;
  out->note = coded.note;
  out->stats = coded.best.stats;
  out->sharpen_fit = coded.best.sharpen;
  out->denoise_fit = coded.best.denoise;
  out->requested_length = coded.best.requested_length;
  out->swg = std::make_shared<const std::vector<uint8_t>>(std::move(coded.best.file));
  return show_encoding(coded.best.retiled, out);
}

// Decodes the file as the receiver does, timed; the receiver's mesh must be the delivered M',
// and its positions replace the retiler's.
Status decode_delivered(JobProgress& progress, RetiledModel* out) {
  progress.set(0.8f, "decoding");
  const Clock::time_point decode_start = Clock::now();
  // The partition and L_g views colour M' face by face, so M' itself is decoded before
  // sharpening (which splits faces, sharpen/sharpen.h): with the lift, the sharpening off. The
  // sharpened M' comes after the measuring, with the decoder's labels.
  DecodeOptions unsharpened;
  unsharpened.sharpen = SharpenMode::kOff;
  Result<IndexedMesh> decoded = decode_swg(*out->swg, unsharpened);
  if (!decoded) return decoded.status().with_context("decoding the SwingWrapper .swg");
  out->decode_ms = ms_since(decode_start);
  const size_t delivered = decoded->num_triangles(), expected = out->mesh.num_triangles();
  if (delivered != expected) {
    return Status(StatusCode::kCorruptData,
                  "the SwingWrapper .swg decodes to " + std::to_string(decoded->num_triangles()) +
                      " triangles, M' has " + std::to_string(out->mesh.num_triangles()));
  }
  // The views and the measures show what the receiver gets: the decoded positions, lifted and
  // denoised as the file says.
  if (decoded->positions.size() == out->mesh.positions.size() &&
      decoded->triangles == out->mesh.triangles) {
    out->mesh.positions = std::move(decoded->positions);
  }
  return Status::ok();
}

// M' against M, timed: the distances of M''s vertices to M and of M's to M', and the
// two-sided surface distance.
Status measure_coding(const LoadedModel& model, JobProgress& progress, RetiledModel* out) {
  progress.set(0.85f, "measuring (M' vs M)");
  const Clock::time_point measure_start = Clock::now();
  SWW_RETURN_IF_ERROR(measure_both_ways(model, out->mesh, &out->vertex_distances,
                                        &out->input_distances, &out->distance));
  out->measure_ms = ms_since(measure_start);
  out->measured = true;
  return Status::ok();
}

// The retiling's views: take_best (the file and the views of the trial the rate control
// chose), decode_delivered (timing; the receiver's mesh must be the delivered M'),
// measure_coding (M' against M) and decode_sharpened (what the receiver gets by default when
// the encoder flagged the file).
Status show_retiling(const LoadedModel& model, TargetSizeResult retiling, JobProgress& progress,
                     RetiledModel* out) {
  SWW_RETURN_IF_ERROR(take_best(std::move(retiling), out));
  if (progress.is_cancelled()) return cancelled();
  SWW_RETURN_IF_ERROR(decode_delivered(progress, out));
  if (progress.is_cancelled()) return cancelled();
  SWW_RETURN_IF_ERROR(measure_coding(model, progress, out));
  if (out->stats.sharpen != 0) {
    if (progress.is_cancelled()) return cancelled();
    progress.set(0.92f, "decoding and measuring (sharpened M')");
    Result<SharpenedView> sharpened = decode_sharpened(model, *out->swg);
    if (!sharpened) return sharpened.status().with_context("sharpening the decoded M'");
    out->sharpened = std::move(*sharpened);
  }
  return Status::ok();
}

}  // namespace

RetileOptions trial_retile_options(const RetileSettings& settings, const SwingWrapperTrial& trial) {
  RetileOptions options = codec_settings(settings).retile;
  options.adapt = SizingOptions{};
  options.edge_length = trial.requested_length;
  options.angle_bits = trial.angle_bits;
  return options;
}

namespace {

// Length mode: the retiling and encoding at exactly settings.edge_length, kept as a trial of
// its own; its failure shown as show_failure() shows a size search's.
Result<RetiledModel> retile_at_length(const LoadedModel& model, const RetileSettings& settings,
                                      JobProgress& progress) {
  RetiledModel out;
  out.settings = settings;
  SwingWrapperEncodeSettings codec = codec_settings(settings);
  codec.retile.edge_length = settings.edge_length;
  codec.retile.on_progress = [&progress](size_t triangles) {
    char stage[96];
    std::snprintf(stage, sizeof stage, "coding at L: %zu triangles grown", triangles);
    progress.set(0.3f, stage);
    return !progress.is_cancelled();
  };
  SwingWrapperTrial trial;
  trial.requested_length = settings.edge_length;
  trial.angle_bits = settings.auto_angle_bits
                         ? auto_angle_bits(settings.edge_length, bounding_box_diagonal(model.mesh))
                         : settings.angle_bits;
  progress.set(0.0f, "coding at L");
  const Clock::time_point start = Clock::now();
  RetileFailure failure;
  Result<SwingWrapperEncoding> encoded = encode_mesh_swingwrapper(model.mesh, codec, &failure);
  out.encode_ms = ms_since(start);
  trial.seconds = out.encode_ms / 1000.0;
  if (!encoded) {
    if (encoded.status().code() != StatusCode::kRetileFailure) return encoded.status();
    trial.failure = encoded.status().message();
    if (!failure.stage.empty()) trial.retile_failure = failure;
    out.trials.push_back(trial);
    SWW_RETURN_IF_ERROR(show_failure(model, trial_retile_options(settings, trial), progress, &out));
    if (!out.failure) out.failure_message = trial.failure;
    progress.set(1.0f, "done");
    return out;
  }
  trial.ok = true;
  trial.bytes = encoded->file.size();
  trial.angle_bits = encoded->stats.angle_bits;
  out.trials.push_back(trial);
  out.delivered = std::make_shared<const std::vector<uint8_t>>(encoded->file);
  TargetSizeResult at_length;
  at_length.best = std::move(*encoded);
  at_length.within_tolerance = true;  // no target to miss
  SWW_RETURN_IF_ERROR(show_retiling(model, std::move(at_length), progress, &out));
  progress.set(1.0f, "done");
  return out;
}

}  // namespace

SwingWrapperEncodeSettings codec_settings(const RetileSettings& settings) {
  SwingWrapperEncodeSettings codec;
  codec.retile.snap_threshold_rel = settings.snap_threshold_rel;
  codec.retile.close_corners = settings.close_corners;
  codec.retile.angle_bits = settings.angle_bits;
  codec.auto_angle_bits = settings.auto_angle_bits;
  codec.retile.adapt.strength = settings.adapt_strength;
  codec.retile.adapt.signal = settings.adapt_signal;
  codec.retile.adapt.match_angle_step = settings.adapt_matched_angles;
  codec.auto_lift = settings.auto_lift;
  codec.codec.lift = 0;
  return codec;
}

Result<RetiledModel> retile_model(const LoadedModel& model, const RetileSettings& settings,
                                  JobProgress& progress) {
  if (settings.length_mode()) return retile_at_length(model, settings, progress);
  RetiledModel out;
  out.settings = settings;
  const SwingWrapperEncodeSettings codec = codec_settings(settings);
  TargetSizeOptions target;
  target.target_bytes = static_cast<size_t>(settings.target_bytes);

  // encode_in_mode: the delivered file, with a one-part coding's two candidates.
  progress.set(0.0f, "coding: trial 1");
  const Clock::time_point start = Clock::now();
  Result<MixedEncoding> mixed = encode_in_mode(model, codec, settings, progress, &out.trials);
  out.encode_ms = ms_since(start);
  // show_failure: nothing fits, not even a retiling; a step-by-step rerun at the paper's L
  // shows where sampling fails.
  if (!mixed) {
    if (mixed.status().code() != StatusCode::kRetileFailure) return mixed.status();
    const RetileOptions options =
        failure_rerun_options(model, settings, codec.retile, target.target_bytes);
    SWW_RETURN_IF_ERROR(show_failure(model, options, progress, &out));
    if (!out.failure) out.failure_message = mixed.status().message();
    progress.set(1.0f, "done");
    return out;
  }
  out.delivered = std::make_shared<const std::vector<uint8_t>>(std::move(mixed->file));
  out.parts = std::move(mixed->parts);
  std::optional<TargetSizeResult> retiling = std::move(mixed->retiling);
  std::optional<SimplifiedEncoding> simplification = std::move(mixed->simplified);
  if (out.parts.size() > 1) {
    Result<CodingView> view = view_of(model, *out.delivered);
    if (!view) return view.status().with_context("decoding the parts .swg");
    out.mixed = std::move(*view);
  } else if (!retiling) {
    out.retile_skipped = out.parts.empty() ? std::string() : out.parts.front().retile.failure;
    if (out.retile_skipped.empty()) out.retile_skipped = "not asked (mode simplify)";
  }

  // encode_near_target: the retiling of the whole M when the file holds several parts.
  if (out.parts.size() > 1) {
    if (progress.is_cancelled()) return cancelled();
    out.trials.clear();
    Result<TargetSizeResult> coded =
        encode_near_target(model, codec, target, progress, &out.trials);
    if (coded) {
      retiling = std::move(*coded);
    } else if (coded.status().code() == StatusCode::kRetileFailure) {
      out.retile_skipped = "the whole model does not retile: " + coded.status().message();
    } else {
      return coded.status();
    }
  }

  // show_simplified: the other candidate at the same bytes.
  if (progress.is_cancelled()) return cancelled();
  SWW_RETURN_IF_ERROR(show_simplified(model, settings, std::move(simplification), progress, &out));
  if (!retiling) {
    progress.set(1.0f, "done");
    return out;
  }

  // show_retiling: the file and the views of the trial the rate control chose, decoded and
  // measured.
  SWW_RETURN_IF_ERROR(show_retiling(model, std::move(*retiling), progress, &out));
  progress.set(1.0f, "done");
  return out;
}

}  // namespace sww::viewer
