// Stream demo: bytes fed follow bandwidth x time, triangles grow, seeking and rewinding.
#include "stream_demo.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "codec/lossless_codec.h"
#include "codec/rate_control.h"
#include "support/synthetic_meshes.h"
#include "support/test_support.h"

namespace sww::viewer {
namespace {

std::shared_ptr<const std::vector<uint8_t>> encoded_torus(size_t* triangles) {
  const IndexedMesh mesh = test::torus(24, 12);
  *triangles = mesh.num_triangles();
  Result<std::vector<uint8_t>> swg = encode_lossless(mesh, {});
  EXPECT_TRUE(swg.is_ok()) << swg.status().message();
  return std::make_shared<const std::vector<uint8_t>>(std::move(*swg));
}

TEST(StreamDemo, FeedsBandwidthTimesTimeAndGrows) {
  size_t triangles = 0;
  auto file = encoded_torus(&triangles);
  StreamDemo demo;
  demo.reset(file);
  demo.set_bandwidth(100.0);
  EXPECT_EQ(demo.advance(1.0), 0u) << "paused: nothing is fed";
  demo.play();
  EXPECT_EQ(demo.advance(0.25), 25u);
  EXPECT_EQ(demo.advance(0.005), 0u);  // half a byte is carried over
  EXPECT_EQ(demo.advance(0.005), 1u);
  EXPECT_EQ(demo.bytes_received(), 26u);
  size_t last = 0;
  while (!demo.finished()) {
    demo.advance(0.1);
    ASSERT_TRUE(demo.status().is_ok()) << demo.status().message();
    EXPECT_GE(demo.decoder().triangles().size(), last);
    last = demo.decoder().triangles().size();
  }
  EXPECT_FALSE(demo.playing());
  EXPECT_TRUE(demo.decoder().done());
  EXPECT_EQ(demo.decoder().triangles().size(), triangles);
  EXPECT_NEAR(demo.elapsed_seconds(), demo.duration_seconds(), 0.11);
}

TEST(StreamDemo, SeekAndRewind) {
  size_t triangles = 0;
  auto file = encoded_torus(&triangles);
  StreamDemo demo;
  demo.reset(file);
  demo.set_bandwidth(1000.0);
  demo.seek_fraction(0.5);
  EXPECT_EQ(demo.bytes_received(), file->size() / 2);
  EXPECT_GT(demo.decoder().triangles().size(), 0u);
  EXPECT_LT(demo.decoder().triangles().size(), triangles);
  EXPECT_NEAR(demo.elapsed_seconds(), static_cast<double>(file->size() / 2) / 1000.0, 1e-9);
  demo.seek_fraction(1.0);
  EXPECT_TRUE(demo.finished());
  EXPECT_EQ(demo.decoder().triangles().size(), triangles);
  demo.rewind();
  EXPECT_EQ(demo.bytes_received(), 0u);
  EXPECT_TRUE(demo.decoder().triangles().empty());
}

TEST(StreamDemo, PlaysASwingWrapperFile) {
  const IndexedMesh mesh = test::torus(48, 24);
  TargetSizeOptions target;
  target.target_bytes = 800;
  Result<TargetSizeResult> coded = encode_to_size(mesh, SwingWrapperEncodeSettings{}, target);
  ASSERT_TRUE(coded.is_ok()) << coded.status().message();
  // The delivered mesh: M' without its hole faces, sharpened when the file says so.
  Result<IndexedMesh> delivered = decode_swg(coded->best.file);
  ASSERT_TRUE(delivered.is_ok()) << delivered.status().message();
  const size_t triangles = delivered->num_triangles();
  auto file = std::make_shared<const std::vector<uint8_t>>(coded->best.file);
  StreamDemo demo;
  demo.reset(file);
  demo.set_bandwidth(200.0);
  demo.play();
  size_t last = 0;
  while (!demo.finished()) {
    demo.advance(0.1);
    ASSERT_TRUE(demo.status().is_ok()) << demo.status().message();
    EXPECT_GE(demo.decoder().triangles().size(), last);
    last = demo.decoder().triangles().size();
  }
  EXPECT_EQ(demo.decoder().mode(), ContainerMode::kSwingWrapper);
  EXPECT_TRUE(demo.decoder().done());
  EXPECT_EQ(demo.decoder().triangles().size(), triangles);
}

TEST(StreamDemo, EndsSharpenedOrNotAsItsOptionsSay) {
  Result<IndexedMesh> mesh =
      load_mesh((test::assets_dir() / "cad/fan_cylinder.obj").string(), LoadOptions{}, nullptr);
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  TargetSizeOptions target;
  target.target_bytes = 1000;
  Result<TargetSizeResult> coded = encode_to_size(*mesh, SwingWrapperEncodeSettings{}, target);
  ASSERT_TRUE(coded.is_ok()) << coded.status().message();
  ASSERT_NE(coded->best.stats.sharpen, 0) << "the encoder did not flag the fan cylinder";
  auto file = std::make_shared<const std::vector<uint8_t>>(coded->best.file);
  for (SharpenMode mode : {SharpenMode::kAuto, SharpenMode::kOff}) {
    SCOPED_TRACE(static_cast<int>(mode));
    DecodeOptions options;
    options.sharpen = mode;
    Result<IndexedMesh> whole = decode_swg(*file, options);
    ASSERT_TRUE(whole.is_ok()) << whole.status().message();
    StreamDemo demo;
    demo.set_decode_options(options);
    demo.reset(file);
    EXPECT_EQ(demo.decode_options().sharpen, mode);
    demo.seek_fraction(0.5);
    demo.seek_fraction(1.0);
    ASSERT_TRUE(demo.decoder().done()) << demo.status().message();
    EXPECT_EQ(demo.decoder().triangles(), whole->triangles);
    EXPECT_EQ(demo.decoder().positions(), whole->positions);
    const std::vector<uint8_t>& labels = demo.decoder().labels();
    ASSERT_EQ(labels.size(), whole->num_triangles());
    const bool split = std::find(labels.begin(), labels.end(), kSplitFaceLabel) != labels.end();
    EXPECT_EQ(split, mode == SharpenMode::kAuto);
  }
}

TEST(StreamDemo, CorruptFileStopsWithAnError) {
  size_t triangles = 0;
  auto good = encoded_torus(&triangles);
  std::vector<uint8_t> bad = *good;
  bad[0] ^= 0xff;  // the magic
  StreamDemo demo;
  demo.reset(std::make_shared<const std::vector<uint8_t>>(bad));
  demo.set_bandwidth(1e6);
  demo.play();
  demo.advance(1.0);
  EXPECT_FALSE(demo.status().is_ok());
  EXPECT_FALSE(demo.playing());
}

}  // namespace
}  // namespace sww::viewer
