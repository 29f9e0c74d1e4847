// Command-line parsing for swingwrapper-viewer (see viewer_options.h).
#include "viewer_options.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "sww.h"

namespace sww::viewer {
namespace {

constexpr std::array<const char*, kNumViewKinds> kViewNames = {
    "original", "partition", "clers", "error", "stream", "L_g", "simplified", "thickness"};
constexpr const char* kViewList =
    "original, partition, clers, error, stream, L_g, simplified or thickness";

Status bad_value(const std::string& flag, const std::string& expected, const std::string& value) {
  return Status(StatusCode::kInvalidArgument,
                flag + ": expected " + expected + ", got '" + value + "'");
}

std::optional<uint64_t> parse_uint(const std::string& text) {
  if (text.empty() || text[0] == '-' || text[0] == '+') return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size()) return std::nullopt;
  return static_cast<uint64_t>(value);
}

std::optional<double> parse_double(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

// "off" (no plot) or a comma-separated list of rates in (0, 64] bits per input triangle, at most
// 12, in increasing order.
Status parse_rates(const std::string& flag, const std::string& value, std::vector<double>* rates) {
  rates->clear();
  if (value == "off") return Status::ok();
  const char* expected = "off or up to 12 increasing rates in (0, 64] bits per triangle";
  size_t begin = 0;
  while (begin <= value.size()) {
    const size_t end = std::min(value.find(',', begin), value.size());
    const auto rate = parse_double(value.substr(begin, end - begin));
    if (!rate || *rate <= 0.0 || *rate > 64.0 || (!rates->empty() && *rate <= rates->back()) ||
        rates->size() == 12) {
      return bad_value(flag, expected, value);
    }
    rates->push_back(*rate);
    begin = end + 1;
  }
  return Status::ok();
}

// The coding's mode and the captures' second view and plot: nullopt for any other flag.
std::optional<Status> apply_coding_flag(const std::string& flag, const std::string& value,
                                        ViewerOptions* options) {
  if (flag == "--beside") {
    const auto view = parse_view_name(value);
    if (!view) {
      return bad_value(flag, kViewList, value);
    }
    options->beside = *view;
  } else if (flag == "--mode") {
    const auto mode = encode_mode_from_name(value);
    if (!mode) return bad_value(flag, "auto, retile or simplify", value);
    options->mode = *mode;
  } else if (flag == "--length") {
    const auto length = parse_double(value);
    if (!length || *length <= 0.0) return bad_value(flag, "a positive edge length", value);
    options->edge_length = *length;
  } else if (flag == "--show-trial") {
    const auto trial = parse_uint(value);
    if (!trial || *trial == 0 || *trial > 1000) {
      return bad_value(flag, "a trial number in [1, 1000]", value);
    }
    options->show_trial = static_cast<size_t>(*trial);
  } else if (flag == "--rd-rates") {
    SWW_RETURN_IF_ERROR(parse_rates(flag, value, &options->rd_rates));
    options->rd_rates_given = true;
  } else {
    return std::nullopt;
  }
  return Status::ok();
}

// Applies one "--flag value" pair to `options`.
Status apply_flag(const std::string& flag, const std::string& value, ViewerOptions* options) {
  if (std::optional<Status> applied = apply_coding_flag(flag, value, options)) return *applied;
  if (flag == "--screenshot") {
    options->screenshot_path = value;
  } else if (flag == "--view") {
    const auto view = parse_view_name(value);
    if (!view) {
      return bad_value(flag, kViewList, value);
    }
    options->view = *view;
  } else if (flag == "--size") {
    const auto size = parse_uint(value);
    if (!size || *size == 0) return bad_value(flag, "a positive number of bytes", value);
    options->target_size_bytes = *size;
  } else if (flag == "--snap") {
    const auto snap = parse_double(value);
    if (!snap || *snap < 0.0 || *snap > 1.0) return bad_value(flag, "a number in [0, 1]", value);
    options->snap_threshold_rel = *snap;
  } else if (flag == "--corners") {
    if (value != "on" && value != "off") return bad_value(flag, "on or off", value);
    options->close_corners = value == "on";
  } else if (flag == "--angle-bits") {
    if (value == "auto") {
      options->auto_angle_bits = true;
      return Status::ok();
    }
    const auto bits = parse_uint(value);
    if (!bits || *bits < static_cast<uint64_t>(kMinAngleBits) ||
        *bits > static_cast<uint64_t>(kMaxAngleBits)) {
      return bad_value(flag,
                       "auto or an integer in [" + std::to_string(kMinAngleBits) + ", " +
                           std::to_string(kMaxAngleBits) + "]",
                       value);
    }
    options->auto_angle_bits = false;
    options->angle_bits = static_cast<int>(*bits);
  } else if (flag == "--adapt") {
    const auto strength = parse_double(value);
    if (!strength || *strength < 0.0 || *strength > 1.0) {
      return bad_value(flag, "a number in [0, 1]", value);
    }
    options->adapt_strength = *strength;
  } else if (flag == "--adapt-signal") {
    if (!sizing_signal_from_name(value, &options->adapt_signal)) {
      return bad_value(flag, "derived, codes or steps", value);
    }
  } else if (flag == "--adapt-angles") {
    if (value != "fixed" && value != "matched") return bad_value(flag, "fixed or matched", value);
    options->adapt_matched_angles = value == "matched";
  } else if (flag == "--lift") {
    if (value != "auto" && value != "off") return bad_value(flag, "auto or off", value);
    options->auto_lift = value == "auto";
  } else if (flag == "--error-on") {
    if (value != "coded" && value != "input") return bad_value(flag, "coded or input", value);
    options->error_on_input = value == "input";
  } else if (flag == "--sharpen") {
    if (value != "auto" && value != "off") return bad_value(flag, "auto or off", value);
    options->sharpen = value == "auto";
  } else if (flag == "--stream-fraction") {
    const auto fraction = parse_double(value);
    if (!fraction || *fraction < 0.0 || *fraction > 1.0) {
      return bad_value(flag, "a number in [0, 1]", value);
    }
    options->stream_fraction = *fraction;
  } else if (flag == "--steps") {
    const auto steps = parse_uint(value);
    if (!steps || *steps == 0) return bad_value(flag, "a positive number of steps", value);
    options->steps = static_cast<size_t>(*steps);
  } else if (flag == "--benchmark-frames") {
    const auto frames = parse_uint(value);
    if (!frames || *frames == 0 || *frames > 100000) {
      return bad_value(flag, "an integer in [1, 100000]", value);
    }
    options->benchmark_frames = static_cast<int>(*frames);
  } else {
    return Status(StatusCode::kInvalidArgument, "unknown option '" + flag + "'");
  }
  return Status::ok();
}

}  // namespace

const char* view_name(ViewKind view) {
  return kViewNames[static_cast<size_t>(view)];
}

std::optional<ViewKind> parse_view_name(const std::string& name) {
  if (name == "lg") return ViewKind::kLengths;
  for (size_t i = 0; i < kViewNames.size(); ++i) {
    if (name == kViewNames[i]) return static_cast<ViewKind>(i);
  }
  return std::nullopt;
}

Result<ViewerOptions> parse_viewer_options(const std::vector<std::string>& args) {
  ViewerOptions options;
  bool have_model = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-h" || arg == "--help") {
      options.show_help = true;
    } else if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
      if (i + 1 >= args.size()) {
        return Status(StatusCode::kInvalidArgument, arg + ": missing value");
      }
      SWW_RETURN_IF_ERROR(apply_flag(arg, args[i + 1], &options));
      ++i;
    } else if (!have_model) {
      options.model_path = arg;
      have_model = true;
    } else {
      return Status(StatusCode::kInvalidArgument, "more than one model given: '" + arg + "'");
    }
  }
  return options;
}

std::string viewer_usage() {
  return "usage: swingwrapper-viewer [MODEL] [options]\n"
         "  MODEL                   .obj, .ply, .off, .stl, .glb or .gltf (default: " +
         std::string(kDefaultModelPath) +
         ")\n"
         "  --screenshot PATH       render one 1280x800 frame after the work is done, write a PNG, "
         "exit\n"
         "  --view NAME             original, partition, clers, error, stream, L_g, simplified or "
         "thickness\n"
         "  --beside NAME           a second view side by side with the first\n"
         "  --mode auto|retile|simplify  the delivered file's representation (auto: per part, the "
         "better of the two)\n"
         "  --rd-rates R,R,...|off  the rate-distortion plot's budgets in bits per input triangle "
         "(default 0.1,0.4,1,2,4)\n"
         "  --size BYTES            SwingWrapper target file size (the codec searches L)\n"
         "  --length L              length mode: retile and encode at exactly this L (no size "
         "search)\n"
         "  --show-trial N          after the size search, show its trial N at its L and k; a "
         "failed one in the step-through, stopped at its failure\n"
         "  --snap F                snap threshold as a fraction of L\n"
         "  --angle-bits K|auto     bits per dihedral angle (default auto: matched to L)\n"
         "  --adapt S               adaptive edge length, strength 0..1 (default 0: uniform L)\n"
         "  --adapt-signal derived|codes|steps  L_g derived by the decoder, sent as codes, or "
         "derived in whole steps\n"
         "  --adapt-angles fixed|matched  each angle's step fixed or matched to L_g\n"
         "  --lift auto|off         fit the decoder's lift to the input (default) or none\n"
         "  --sharpen auto|off      show M' sharpened as the file says (default) or unsharpened\n"
         "  --error-on coded|input  error view on M' (distance to M, default) or on M (to M')\n"
         "  --corners on|off        corner closing for valence 6 (off: the paper's snap rule)\n"
         "  --stream-fraction F     share of the file received in a stream capture\n"
         "  --steps N               capture the step-through after N retiling steps\n"
         "  --benchmark-frames N    render N frames, print the mean frame time, exit\n";
}

}  // namespace sww::viewer
