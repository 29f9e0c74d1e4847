// Writes the fuzzers' seed corpus: small valid files of both modes, from synthetic meshes
// (tests/support/synthetic_meshes.h) and one asset, each a few hundred bytes to ~2 KB.
//
//   build-fuzz/bin/sww_fuzz_corpus tests/fuzz_corpus
//
// writes OUT/<target>/<name> for fuzz_decode_swg and fuzz_stream_chunks (whole files; the
// stream target's inputs start with 4 chunking-seed bytes) and fuzz_lossless_payload /
// fuzz_swingwrapper_payload (payloads, after one split byte). Same bytes on every run.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bitstream/container.h"
#include "codec/lossless_codec.h"
#include "codec/parts_codec.h"
#include "codec/stream_decoder.h"
#include "codec/swingwrapper_codec.h"
#include "common/file_io.h"
#include "geometry/denoise.h"
#include "mesh/mesh_io.h"
#include "retile/retiler.h"
#include "sharpen/sharpen.h"
#include "simplify/encode_simplified.h"
#include "simplify/simplify_quadric.h"
#include "support/synthetic_meshes.h"

namespace sww {
namespace {

namespace fs = std::filesystem;

bool write(const fs::path& dir, const std::string& name, const std::vector<uint8_t>& bytes) {
  fs::create_directories(dir);
  const Status status = write_file_atomic((dir / name).string(), bytes);
  if (!status.is_ok()) std::fprintf(stderr, "sww_fuzz_corpus: %s\n", status.message().c_str());
  return status.is_ok();
}

// One .swg file, written for every target that takes its mode.
bool add_file(const fs::path& out, const std::string& name, const std::vector<uint8_t>& file) {
  const std::vector<uint8_t> payload(file.begin() + kContainerHeaderSize, file.end());
  const auto mode = static_cast<ContainerMode>(file[5]);
  const char* payload_target = mode == ContainerMode::kLossless ? "fuzz_lossless_payload"
                               : mode == ContainerMode::kParts  ? "fuzz_parts_payload"
                                                                : "fuzz_swingwrapper_payload";
  std::vector<uint8_t> chunked = {0x5e, 0x1f, 0x33, 0x07};
  chunked.insert(chunked.end(), file.begin(), file.end());
  std::vector<uint8_t> split = {0x80};
  split.insert(split.end(), payload.begin(), payload.end());
  return write(out / "fuzz_decode_swg", name, file) &&
         write(out / "fuzz_stream_chunks", name, chunked) &&
         write(out / payload_target, name, split);
}

bool add_lossless(const fs::path& out, const std::string& name, const IndexedMesh& mesh, int bits) {
  LosslessEncodeOptions options;
  options.quantization_bits = bits;
  Result<std::vector<uint8_t>> file = encode_lossless(mesh, options);
  if (!file.is_ok()) {
    std::fprintf(stderr, "sww_fuzz_corpus: %s: %s\n", name.c_str(),
                 file.status().message().c_str());
    return false;
  }
  return add_file(out, name, *file);
}

// `adapt`: the adaptive edge length (strength 0: uniform L); `lift`, `sharpen`, `denoise`: the
// last steps' codes (0: none).
bool add_swingwrapper(const fs::path& out, const std::string& name, const IndexedMesh& mesh,
                      double edge_length, const SizingOptions& adapt = {}, uint8_t lift = 0,
                      uint8_t sharpen = 0, uint8_t denoise = 0) {
  RetileOptions options;
  options.edge_length = edge_length;
  options.adapt = adapt;
  Result<RetileResult> retiled = retile(mesh, options);
  if (!retiled.is_ok()) {
    std::fprintf(stderr, "sww_fuzz_corpus: %s: %s\n", name.c_str(),
                 retiled.status().message().c_str());
    return false;
  }
  SwingWrapperEncodeOptions encode;
  encode.angle_bits = options.angle_bits;
  encode.lift = lift;
  encode.sharpen = sharpen;
  encode.denoise = denoise;
  Result<std::vector<uint8_t>> file = encode_swingwrapper(*retiled, encode);
  if (!file.is_ok()) {
    std::fprintf(stderr, "sww_fuzz_corpus: %s: %s\n", name.c_str(),
                 file.status().message().c_str());
    return false;
  }
  return add_file(out, name, *file);
}

// What the simplification writes at a small budget: a lossless file with the compact grid
// (format version 4).
bool add_simplified(const fs::path& out, const std::string& name, const IndexedMesh& mesh,
                    size_t budget) {
  SimplifiedSizeOptions options;
  options.measure.samples_per_direction = 20'000;
  options.screening_samples = 5'000;
  Result<SimplifiedEncoding> e = encode_simplified_to_size(mesh, budget, options);
  if (!e.is_ok()) {
    std::fprintf(stderr, "sww_fuzz_corpus: %s: %s\n", name.c_str(), e.status().message().c_str());
    return false;
  }
  return add_file(out, name, e->file);
}

// A file of three parts: a lossless sphere, a retiled sphere and a cube simplified to its 12
// triangles, coded losslessly.
bool add_parts(const fs::path& out, const std::string& name) {
  RetileOptions options;
  options.edge_length = 0.4;
  Result<RetileResult> retiled = retile(test::sphere(3), options);
  SwingWrapperEncodeOptions encode;
  encode.angle_bits = options.angle_bits;
  Result<std::vector<uint8_t>> swingwrapper =
      retiled.is_ok() ? encode_swingwrapper(*retiled, encode) : retiled.status();
  SimplifyOptions simplify;
  simplify.target_triangles = 12;
  Result<IndexedMesh> cube = simplify_quadric(test::grid_cube(4), simplify);
  LosslessEncodeOptions q8, q10;
  q8.quantization_bits = 8;
  q10.quantization_bits = 10;
  const Result<std::vector<uint8_t>> files[3] = {
      encode_lossless(test::sphere(1), q8), swingwrapper,
      cube.is_ok() ? encode_lossless(*cube, q10) : cube.status()};
  std::vector<PartPayload> parts;
  for (size_t i = 0; i < 3; ++i) {
    Result<IndexedMesh> decoded = files[i].is_ok() ? decode_swg(*files[i]) : files[i].status();
    Result<PartPayload> part = decoded.is_ok()
                                   ? part_from_file(*files[i], decoded->triangles.size(), i == 2)
                                   : decoded.status();
    if (!part.is_ok()) {
      std::fprintf(stderr, "sww_fuzz_corpus: %s: %s\n", name.c_str(),
                   part.status().message().c_str());
      return false;
    }
    parts.push_back(std::move(*part));
  }
  return add_file(out, name, wrap_parts(parts));
}

SizingOptions adaptive(SizingSignal signal = SizingSignal::kDerived, bool matched = false) {
  SizingOptions o;
  o.strength = 1;
  o.range = 3;
  o.signal = signal;
  o.match_angle_step = matched;
  return o;
}

IndexedMesh open_sphere() {
  IndexedMesh mesh = test::sphere(2);
  mesh.triangles.erase(mesh.triangles.begin() + 40);
  mesh.triangles.erase(mesh.triangles.begin() + 10);
  return mesh;
}

}  // namespace
}  // namespace sww

int main(int argc, char** argv) {
  using namespace sww;
  if (argc != 2) {
    std::fprintf(stderr, "usage: sww_fuzz_corpus OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  IndexedMesh triangle;
  triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  triangle.triangles = {{0, 1, 2}};
  bool ok = true;
  ok &= add_lossless(out, "triangle_q4.swg", triangle, 4);
  ok &= add_lossless(out, "tetrahedron_q12.swg", test::tetrahedron(), 12);
  ok &= add_lossless(out, "sphere1_q8.swg", test::sphere(1), 8);
  ok &= add_lossless(out, "torus_8x5_q10.swg", test::torus(8, 5), 10);
  ok &= add_lossless(out, "open_sphere2_q6.swg", open_sphere(), 6);
  ok &= add_lossless(out, "two_components_q5.swg",
                     test::merged(test::sphere(1), test::torus(6, 4), {3, 0, 0}), 5);
  ok &= add_swingwrapper(out, "sphere3_L04.swg", test::sphere(3), 0.4);
  ok &= add_swingwrapper(out, "torus_L03.swg", test::torus(30, 14), 0.3);
  SizingOptions derived;
  derived.strength = 1;
  ok &= add_swingwrapper(out, "sphere3_L04_adapt.swg", test::sphere(3), 0.4, derived);
  // The steps signal, and the derived field with matched angle steps.
  // ellipsoid_L02_combined_matched.swg, the same ellipsoid with the combined signal (rule
  // signal 2, retired), stays committed: a file the decoder refuses by its header.
  ok &= add_swingwrapper(out, "ellipsoid_L02_steps.swg", test::flattened_sphere(4, 0.3), 0.2,
                         adaptive(SizingSignal::kDerivedSteps));
  ok &= add_swingwrapper(out, "ellipsoid_L02_matched.swg", test::flattened_sphere(4, 0.3), 0.2,
                         adaptive(SizingSignal::kDerived, true));
  ok &= add_swingwrapper(out, "torus_L03_lift.swg", test::torus(30, 14), 0.3, {}, 80);
  // cube_L03_sharpen_denoise.swg, the same cube with face-split code 55, was written by format
  // version 2, whose sharpening byte was a threshold alone: the committed file stays, for the
  // version 2 path (in version 3, 55 names no plan).
  // Version 3: crease passes (two, then a face-split pass) and corners.
  ok &=
      add_swingwrapper(out, "cube_L03_creases_v3.swg", test::grid_cube(4), 0.3, {}, 20,
                       sharpen_code(56, SharpenPlan::kTwoCreasesThenFaces), denoise_code(5, 2, 1));
  // Version 4: parts of both modes, one of them simplified.
  ok &= add_parts(out, "parts_lossless_retiled_simplified.swg");
  // Version 4: a simplified lossless file with the compact grid.
  ok &= add_simplified(out, "torus_16x8_simplified_compact.swg", test::torus(16, 8), 160);
  return ok ? 0 : 1;
}
