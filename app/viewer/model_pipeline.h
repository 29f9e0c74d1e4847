// The viewer's work, off the UI thread: loading a model and coding it losslessly (stream demo,
// stats, error map of the decoded mesh), and coding it at a target size in the mode asked
// (mixed/mixed_encoder.h: retiled or simplified per part, auto by default): the retiling's
// partition, clers and error views (codec/rate_control.h chooses L by real trials), M' sharpened
// when the encoder flagged the file, and the simplification at the same bytes beside it.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "background_job.h"
#include "draw_data.h"
#include "sww.h"

namespace sww::viewer {

struct LoadedModel {
  std::string path;
  IndexedMesh mesh;  // M
  MeshReport report;
  MeshBounds bounds;
  double area = 0;
  std::shared_ptr<const SurfaceIndex> surface_index;  // of M, shared with the retile jobs
  // The lossless .swg of M: the stream demo plays it until a SwingWrapper file exists.
  std::shared_ptr<const std::vector<uint8_t>> swg;
  LosslessEncodeStats lossless;
  double encode_ms = 0, decode_ms = 0;
  IndexedMesh decoded;                    // the .swg decoded (quantized positions)
  std::vector<double> decoded_distances;  // per vertex of `decoded`, to M
  SurfaceDistance decoded_distance;       // M versus `decoded`
};

// Loads, validates, encodes, decodes and measures `path`. Errors carry the load_mesh message;
// kCancelled when `progress` is cancelled.
Result<LoadedModel> load_model(const std::string& path, JobProgress& progress);

struct RetileSettings {
  uint64_t target_bytes = 4000;
  double snap_threshold_rel = 0.5;
  bool close_corners = true;    // RetileOptions::close_corners
  bool auto_angle_bits = true;  // k matched to L by the codec (auto_angle_bits())
  int angle_bits = 8;           // k when not automatic
  // The adaptive edge length (RetileOptions::adapt): strength 0..1 (0: uniform L) and where
  // L_g comes from (derived by the decoder, or one signalled code per C vertex).
  double adapt_strength = 0;
  SizingSignal adapt_signal = SizingSignal::kDerived;
  bool adapt_matched_angles = false;  // the angle step matched to L_g (SizingOptions)
  bool auto_lift = true;              // the encoder fits the lift strength; false: no lift
  // Which representation the delivered file uses (encode --mode): auto picks per part.
  EncodeMode mode = EncodeMode::kAuto;
  // Length mode: > 0 retiles and encodes at exactly this L (encode --length; no size search,
  // no simplification, target_bytes unused), so that a failing L can be reproduced.
  double edge_length = 0;
  bool length_mode() const { return edge_length > 0; }
};

// The codec's settings for the viewer's: the retiler's options, k and the lift as asked (the
// lift's strength fitted by the encoder when auto, none otherwise).
SwingWrapperEncodeSettings codec_settings(const RetileSettings& settings);

// A coding of M other than the retiling the views are built on: the simplification at the same
// bytes, or the delivered file when it holds several parts. Decoded and measured against M.
struct CodingView {
  std::shared_ptr<const std::vector<uint8_t>> swg;
  size_t triangles = 0;
  int quantization_bits = 0;  // the simplification's grid (0 for a parts file)
  double encode_ms = 0;
  IndexedMesh mesh;
  std::vector<double> vertex_distances;  // per vertex of `mesh`, to M
  std::vector<double> input_distances;   // per vertex of M, to `mesh`
  SurfaceDistance distance;              // M versus `mesh`
};

// The sharpened M' (sharpen/sharpen.h) of a flagged file: what a decoder delivers by default.
// labels are the decoder's (StreamDecoder::labels()): the Clers symbol as a number,
// kFirstFaceLabel or kSplitFaceLabel for a part the sharpener split off and appended.
struct SharpenedView {
  IndexedMesh mesh;
  std::vector<uint8_t> labels;
  std::vector<double> vertex_distances;  // per vertex of `mesh`, to M
  std::vector<double> input_distances;   // per vertex of M, to `mesh`
  SurfaceDistance distance;              // M versus the sharpened M'
  size_t split_faces = 0;                // faces labelled kSplitFaceLabel
};

struct RetiledModel {
  RetileSettings settings;
  // The file the mode gives (what `encode --mode` writes; the stream plays it and "Save .swg"
  // writes it) and, per part, the mode chosen, both candidates and why (encode_mixed()).
  std::shared_ptr<const std::vector<uint8_t>> delivered;
  std::vector<PartReport> parts;
  // The whole of M simplified at the target (the other candidate of a one-part retiling), and
  // the delivered file decoded when it holds several parts; simplify_failure says why there is
  // no simplification.
  std::optional<CodingView> simplified;
  std::string simplify_failure;
  std::optional<CodingView> mixed;
  // Why the retiling views are empty though nothing failed: the mode asked for simplification,
  // or auto judged the budget past what retiling serves (mixed_encoder.h).
  std::string retile_skipped;
  // The SwingWrapper coding, when a trial retiled (encoded); otherwise `failure` says why.
  bool encoded = false;
  std::shared_ptr<const std::vector<uint8_t>> swg;  // the .swg of M', shared with the stream demo
  SwingWrapperEncodeStats stats;  // real byte counts; stats.edge_length is L as decoded
  double requested_length = 0;    // the L given to the retiler
  // The size search's trials in order (in length mode the one retiling at L), each failed one
  // with its RetileFailure.
  std::vector<SwingWrapperTrial> trials;
  bool within_tolerance = false;
  std::string note;  // why the target size was missed, when it was
  RetileStats retile_stats;
  // The adaptive edge length as coded (strength 0: uniform) and the reference curvature it was
  // centred on, for a step-through with the same field.
  SizingParams sizing;
  double reference_curvature = 0;
  // The run that retiled it (its seed and the choices its repairs avoided), for a step-through
  // of that same run.
  uint32_t seed_vertex = kInvalidIndex;
  std::vector<RetileOptions::Avoid> avoided;
  // Per face of `mesh`: the mean L_g of its vertices over L (edge_lengths.h); all 1 for a
  // uniform L, empty when no trial retiled.
  std::vector<double> face_length_ratios;
  std::optional<RetileFailure> failure;  // where sampling failed, when no trial retiled
  std::string failure_message;
  // What the views show: M' as delivered (without_holes()) and one label per delivered face,
  // with the decoded (lifted) positions, before any sharpening (`sharpened` below); when no
  // trial retiled, M' as far as the failed run got.
  // partition_ids name faces of the traversal mesh (RetileResult::mesh), hole faces included.
  IndexedMesh mesh;
  std::vector<Clers> labels;
  IndexedMesh partition;
  std::vector<int32_t> partition_ids;
  std::vector<std::vector<glm::dvec3>> paths;
  std::array<size_t, kNumClersSymbols> histogram{};
  double encode_ms = 0;                  // every trial of encode_to_size
  double decode_ms = 0;                  // decode_swg of `swg`
  bool measured = false;                 // false when no trial retiled
  std::vector<double> vertex_distances;  // per vertex of `mesh`, to M
  // Per vertex of M, to M': the other side of the error, where M' cuts corners off M (a
  // rounded crease shows here, not in vertex_distances, since M' has its vertices on M).
  std::vector<double> input_distances;
  SurfaceDistance distance;  // M versus M'
  double measure_ms = 0;
  // The encoder's sharpening decision: stats.sharpen is the header's threshold code (0: not
  // flagged) and `sharpen_fit` what it measured (its own estimate of the L2 before and after;
  // zeros when it did not decide). `sharpened` holds the sharpened M', measured, when the file
  // is flagged and M' was measured.
  SharpenFit sharpen_fit;
  DenoiseFit denoise_fit;  // what the denoising decision measured
  std::optional<SharpenedView> sharpened;
};

// What the clers and error views show of a coding: M' sharpened when `sharpen` is on (the
// viewer's toggle: as the encoder decided) and the file is flagged, else M' unsharpened.
struct ShownCoding {
  const IndexedMesh* mesh = nullptr;
  const std::vector<double>* vertex_distances = nullptr;
  const std::vector<double>* input_distances = nullptr;
  const SurfaceDistance* distance = nullptr;
  bool sharpened = false;
};
ShownCoding shown_coding(const RetiledModel& retiled, bool sharpen);

// The error map's scale for a coding, mesh units: the largest finite distance of M', of the
// sharpened M' when there is one and of the simplification, so that the toggle and the two
// candidates side by side compare on one scale; per vertex of the coded meshes (to M), or per
// vertex of M (to them) when `on_input`.
double coding_error_max(const RetiledModel& retiled, bool on_input = false);

// The decode options that match the toggle: as the file says (kAuto) when on, kOff when off.
DecodeOptions sharpen_decode_options(bool sharpen);

// Drops the faces flagged in `holes` (per face; shorter means the rest are kept) from `mesh`
// and `labels` alike: the faces that close holes of M are not shown.
void drop_hole_faces(const std::vector<uint8_t>& holes, IndexedMesh* mesh,
                     std::vector<Clers>* labels);

// The options of a Retiler that replays `trial`'s first run, the one whose failure the trial
// reports (retile()'s first seed, no repairs): the settings' snap and corner closing at the
// trial's L and k, with a uniform field (an adaptive field's centre comes from a retiling).
// Stepped to its end it stops at trial.retile_failure->step for a uniform trial.
RetileOptions trial_retile_options(const RetileSettings& settings, const SwingWrapperTrial& trial);

// Codes `model` at about settings.target_bytes in settings.mode (encode_mixed(), one progress
// step per retiling trial, cancel checked between trials), and the views: the retiling of the
// whole M (the one-part auto or retile coding's own; a search of its own when the file holds
// several parts) decoded and measured, and the simplification of the whole M at the same bytes.
// When no trial retiles, this is not an error: the result then holds the failure of the first
// trial's L and M' as far as that run got. In length mode (settings.edge_length > 0) it is
// encode_mesh_swingwrapper() at that L alone, as `swingwrapper encode --length` writes it,
// decoded and measured; when it fails, the failure and M' as far as the failing run got. Errors:
// kInvalidArgument from the retiler's options, kCancelled, kCorruptData when the file does not
// decode to M'.
Result<RetiledModel> retile_model(const LoadedModel& model, const RetileSettings& settings,
                                  JobProgress& progress);

// The lines between triangloids of a partition (M split along the bounding paths): one segment
// per edge whose two faces belong to different triangloids.
std::vector<std::vector<glm::dvec3>> partition_boundaries(const IndexedMesh& partition,
                                                          const std::vector<int32_t>& ids);

}  // namespace sww::viewer
