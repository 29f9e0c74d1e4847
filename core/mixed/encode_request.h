// EncodeRequest: one encoding as `swingwrapper encode` and the Python module's encode() ask for
// it (lossless, at a size in bytes, or at an edge length), checked and turned into the coders'
// settings in one place, so that both write the same bytes for the same mesh and options.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "codec/lossless_codec.h"
#include "codec/rate_control.h"
#include "common/status.h"
#include "geometry/sizing.h"
#include "mesh/indexed_mesh.h"
#include "retile/retiler.h"

namespace sww {

struct EncodeRequest {
  bool lossless = false;
  int quantization_bits = kDefaultQuantizationBits;  // with lossless, 1..kMaxQuantizationBits
  size_t size_bytes = 0;     // > 0: the file's target size (sets L, and the mode below decides)
  double length = 0;         // > 0: the edge length L in model units (one retiling)
  double snap = 0.5;         // the snap threshold as a fraction of L
  int angle_bits = 0;        // 0: matched to L, else kMinAngleBits..kMaxAngleBits
  int64_t seed_vertex = -1;  // < 0: the retiler's choice
  bool paper = false;        // the paper's coder: no lift, sharpening or denoising
  bool close_corners = true;
  int threads = 0;            // the --size trials at once (0..64; 0: two when two cores are free)
  SizingOptions adapt;        // the adaptive edge length (strength 0: uniform)
  std::string lift = "auto";  // auto, off, or a strength in (0, 1) as text
  std::string sharpen = "auto";  // auto or off
  std::string denoise = "auto";  // auto or off
  std::string mode = "auto";     // with size_bytes: auto, retile or simplify
  // With length: the retiling's ceiling on triangles (0: none; size_bytes sets its own from the
  // budget, codec/rate_control.h).
  size_t max_triangles = kDefaultMaxTriangles;
};

// Checks what the command line's parser checks: exactly one of lossless, size_bytes and length;
// the mode only with a size; the ranges and names of the other fields. kInvalidArgument naming
// the option as the command line spells it ("--lift: expected auto, off or a strength in
// (0, 1), got '2'").
Status check_encode_request(const EncodeRequest& request);

// The retiling coder's settings of a (checked) request.
SwingWrapperEncodeSettings swingwrapper_settings(const EncodeRequest& request);

// Encodes `mesh` (validated, as load_mesh() or validate_mesh() returns it) as the request says
// and returns the file's bytes: those `swingwrapper encode` writes for the same mesh and
// options. `cancelled`, when given, is polled by the sized search (mixed_encoder.h).
Result<std::vector<uint8_t>> encode_request(const IndexedMesh& mesh, const EncodeRequest& request,
                                            const std::function<bool()>& cancelled = {});

}  // namespace sww
