// Command line of swingwrapper-viewer: the model to open and the scripted-capture flags.
//
//   swingwrapper-viewer [MODEL] [--screenshot PATH]
//                       [--view original|partition|clers|error|stream|L_g|simplified|thickness]
//                       [--size BYTES]
//                       [--snap F] [--angle-bits K|auto] [--adapt S] [--adapt-signal derived|codes]
//                       [--lift auto|off] [--sharpen auto|off]
//                       [--error-on coded|input] [--stream-fraction F] [--steps N]
//                       [--length L] [--show-trial N] [--benchmark-frames N]
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sww.h"

namespace sww::viewer {

// The views of the main window; the order is the order of the view switcher.
// kLengths colours M' by the adaptive edge length L_g relative to L.
// kSimplified: the simplification of M at the same bytes, coloured by its error on the error
// view's scale (beside the error view: the two candidates on one scale).
// kThickness colours M by its local thickness over the current L (thickness_view.h).
enum class ViewKind {
  kOriginal = 0,
  kPartition,
  kClers,
  kError,
  kStream,
  kLengths,
  kSimplified,
  kThickness
};
constexpr int kNumViewKinds = 8;

// "original", "partition", ..., "L_g", "simplified", "thickness".
const char* view_name(ViewKind view);
// A view's name; "lg" is accepted for "L_g".
std::optional<ViewKind> parse_view_name(const std::string& name);

// The model opened when none is given: Debian glmark2-data's bunny.
constexpr const char* kDefaultModelPath = "/usr/share/glmark2/models/bunny.obj";

struct ViewerOptions {
  std::string model_path = kDefaultModelPath;
  std::string screenshot_path;  // empty: interactive
  ViewKind view = ViewKind::kOriginal;
  std::optional<ViewKind> beside;     // a second view side by side with `view`
  uint64_t target_size_bytes = 4000;  // the SwingWrapper target file size
  double snap_threshold_rel = 0.5;    // snap radius as a fraction of L
  bool close_corners = true;          // corner closing for valence 6 (false: the paper's rule)
  bool auto_angle_bits = true;        // k matched to L by the codec; false: angle_bits
  int angle_bits = 8;
  double adapt_strength = 0;  // the adaptive edge length's strength 0..1 (0: uniform L)
  SizingSignal adapt_signal = SizingSignal::kDerived;
  bool adapt_matched_angles = false;
  bool auto_lift = true;                // the encoder fits the lift; false: no lift
  EncodeMode mode = EncodeMode::kAuto;  // the delivered file's representation, per part
  // The rate-distortion plot's budgets, in bits per input triangle; empty: no plot. Scripted
  // captures compute them before the frame, interactive sessions in the background.
  std::vector<double> rd_rates = {0.1, 0.4, 1, 2, 4};
  bool rd_rates_given = false;  // --rd-rates was given (captures plot only then)
  // The views and the stream show M' sharpened as the file says; false: unsharpened.
  bool sharpen = true;
  // The error view colours M' by its vertices' distances to M; true: M by its vertices'
  // distances to M' (where M' cuts corners off M).
  bool error_on_input = false;
  double stream_fraction = 0.5;  // --view stream captures: the share of the file received
  int benchmark_frames = 0;      // > 0: render that many frames, print the mean time, exit
  size_t steps = 0;              // > 0: capture the step-through after that many steps
  // > 0: length mode, the retiling and its encoding at exactly this L (no size search).
  double edge_length = 0;
  // > 0: after the size search, show its trial N (from 1) as "Show this trial" does: retiled
  // at that trial's L and k in length mode, and when it failed, the step-through run to the
  // failure with the camera at the failure point.
  size_t show_trial = 0;
  bool show_help = false;
};

// Parses argv. kInvalidArgument names the offending flag or value ("--size: expected a positive
// integer, got 'abc'").
Result<ViewerOptions> parse_viewer_options(const std::vector<std::string>& args);

// The text printed for --help.
std::string viewer_usage();

}  // namespace sww::viewer
