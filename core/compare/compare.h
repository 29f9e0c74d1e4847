// The usual pipeline SwingWrapper is compared with: quadric-error decimation followed by Draco's
// Edgebreaker coder, at the same byte budget, both measured against the input.
//
// Based on M. Garland and P. Heckbert, "Surface simplification using quadric error metrics"
// (1997), as OpenMesh's Decimater implements it (ModQuadricT), the baseline of the SwingWrapper
// paper's Table 3, and on Google's Draco (libdraco from Debian) for the coding. Neither library
// appears in this header: compare.cpp is the only file that includes them.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "codec/rate_control.h"
#include "common/status.h"
#include "mesh/indexed_mesh.h"
#include "mixed/mixed_encoder.h"

namespace sww {

// Decimates `mesh` with quadric error collapses to at most `target_vertices` vertices.
// kInvalidMesh when OpenMesh refuses a face of the input.
Result<IndexedMesh> decimate_quadric(const IndexedMesh& mesh, size_t target_vertices);

struct DracoEncoding {
  std::vector<uint8_t> bytes;  // the .drc file
  IndexedMesh decoded;         // what a Draco decoder returns (quantized positions)
};

// Encodes positions and faces with Draco's Edgebreaker at `quantization_bits` per coordinate
// and compression level 0..10 (as draco_encoder -cl; 10 is the smallest), then decodes it.
Result<DracoEncoding> draco_encode(const IndexedMesh& mesh, int quantization_bits,
                                   int compression_level = 10);

struct MeasuredMesh {
  size_t bytes = 0;
  size_t triangles = 0, vertices = 0;
  double l2_pct = 0, hausdorff_pct = 0;  // symmetric, in % of the input's diagonal
};

struct BaselineResult {
  MeasuredMesh measured;
  int quantization_bits = 0;
  size_t decimation_vertices = 0;  // the decimation target that fitted
};

// The best (lowest L2) decimation + Draco result at or under `budget_bytes`: for each
// quantization in [min_bits, max_bits] the largest decimation that fits, then the best of those.
// kInvalidArgument when nothing fits (a budget below Draco's smallest mesh).
Result<BaselineResult> baseline_at_budget(const IndexedMesh& mesh, size_t budget_bytes,
                                          int min_bits = 8, int max_bits = 14);

struct SwingWrapperMeasured {
  MeasuredMesh measured;
  double edge_length = 0;
  int angle_bits = 0;
  bool within_tolerance = false;
};

// SwingWrapper at `target_bytes` (encode_to_size), decoded and measured against `mesh`.
// `cancelled`, when given, is asked as encode_to_size() asks it (kCancelled).
Result<SwingWrapperMeasured> swingwrapper_at_size(const IndexedMesh& mesh, size_t target_bytes,
                                                  const SwingWrapperEncodeSettings& settings,
                                                  const std::function<bool()>& cancelled = {});

struct MixedMeasured {
  MeasuredMesh measured;
  std::string modes;  // the parts' modes in file order, "retile" or "simplify", joined by '+'
  // The retiling candidate of a one-part mesh (auto encodes it anyway), measured; absent for
  // several parts or when the retiling failed.
  std::optional<SwingWrapperMeasured> retiled;
};

// The mixed encoder at `target_bytes` (encode_mixed, settings.mode as given: auto by default),
// decoded and measured against `mesh`.
Result<MixedMeasured> mixed_at_size(const IndexedMesh& mesh, size_t target_bytes,
                                    MixedEncodeSettings settings = {});

}  // namespace sww
