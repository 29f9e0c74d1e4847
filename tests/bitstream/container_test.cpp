// .swg container: layout, round trip, and a clear Status for every truncation, bit flip and
// malformed header field.
#include "bitstream/container.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bitstream/crc32.h"

namespace sww {
namespace {

std::vector<uint8_t> sample_payload(size_t size) {
  std::vector<uint8_t> payload(size);
  for (size_t i = 0; i < size; ++i) payload[i] = static_cast<uint8_t>(i * 37 + 11);
  return payload;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Container, GoldenHeader) {
  const std::vector<uint8_t> file = wrap_container(ContainerMode::kSwingWrapper, {1, 2, 3});
  // The CRC field covers bytes 4..11 and the payload: crc32(03 01 00 00 03 00 00 00 01 02 03).
  const std::vector<uint8_t> expected = {'S', 'W', 'G',  0x1A, 3,    1,    0, 0, 3, 0,
                                         0,   0,   0x41, 0xFF, 0xB2, 0x86, 1, 2, 3};
  EXPECT_EQ(file, expected);
  EXPECT_EQ(crc32_update(crc32(file.data() + 4, 8), file.data() + 16, 3), 0x86B2FF41u);
}

TEST(Container, HeaderAndBodyWrapAsTheirConcatenation) {
  const std::vector<uint8_t> header = {9, 8, 7}, body = sample_payload(50);
  std::vector<uint8_t> payload = header;
  payload.insert(payload.end(), body.begin(), body.end());
  EXPECT_EQ(wrap_container(ContainerMode::kLossless, header, body),
            wrap_container(ContainerMode::kLossless, payload));
  EXPECT_EQ(wrap_container(ContainerMode::kSwingWrapper, {}, {1, 2, 3}),
            wrap_container(ContainerMode::kSwingWrapper, {1, 2, 3}));
}

TEST(Container, RoundTrip) {
  for (ContainerMode mode :
       {ContainerMode::kLossless, ContainerMode::kSwingWrapper, ContainerMode::kParts}) {
    for (size_t size : {size_t{0}, size_t{1}, size_t{1000}}) {
      const std::vector<uint8_t> payload = sample_payload(size);
      const std::vector<uint8_t> file = wrap_container(mode, payload);
      ASSERT_EQ(file.size(), kContainerHeaderSize + size);
      Result<ContainerView> view = parse_container(file.data(), file.size());
      ASSERT_TRUE(view.is_ok()) << view.status().message();
      EXPECT_EQ(view->mode(), mode);
      EXPECT_EQ(view->version(), container_version(mode));
      EXPECT_EQ(view->header.flags, 0);
      EXPECT_EQ(view->header.payload_size, size);
      ASSERT_EQ(view->payload_size, size);
      EXPECT_EQ(std::vector<uint8_t>(view->payload, view->payload + view->payload_size), payload);

      Result<ContainerHeader> header = parse_container_header(file.data(), kContainerHeaderSize);
      ASSERT_TRUE(header.is_ok());
      EXPECT_TRUE(check_container_payload(*header, file.data() + 16, size).is_ok());
    }
  }
}

TEST(Container, EveryTruncationFailsCleanly) {
  const std::vector<uint8_t> file = wrap_container(ContainerMode::kLossless, sample_payload(40));
  for (size_t n = 0; n < file.size(); ++n) {
    // A copy of exactly n bytes, so ASan sees any read past the prefix.
    const std::vector<uint8_t> prefix(file.begin(), file.begin() + static_cast<long>(n));
    Result<ContainerView> view = parse_container(prefix.data(), prefix.size());
    ASSERT_FALSE(view.is_ok()) << n;
    EXPECT_EQ(view.status().code(), StatusCode::kTruncated) << n << ": " << view.status().message();
  }
  const std::vector<uint8_t> prefix(file.begin(), file.begin() + 30);
  EXPECT_EQ(parse_container(prefix.data(), prefix.size()).status().message(),
            "payload needs 40 bytes, 14 remain");
  EXPECT_EQ(parse_container(nullptr, 0).status().code(), StatusCode::kTruncated);
}

// The CRC covers header bytes 4..11 as well as the payload, so every flip is caught, including
// bit 0 of the mode byte (which would turn one valid mode into the other).
TEST(Container, EverySingleBitFlipIsDetected) {
  const std::vector<uint8_t> file = wrap_container(ContainerMode::kLossless, sample_payload(24));
  for (size_t bit = 0; bit < file.size() * 8; ++bit) {
    std::vector<uint8_t> damaged = file;
    damaged[bit / 8] = static_cast<uint8_t>(damaged[bit / 8] ^ (1u << (bit % 8)));
    Result<ContainerView> view = parse_container(damaged.data(), damaged.size());
    ASSERT_FALSE(view.is_ok()) << "bit " << bit;
    EXPECT_FALSE(view.status().message().empty());
    EXPECT_NE(view.status().code(), StatusCode::kOk);
  }
}

// A streaming decoder CRCs the payload alone and compares with header.payload_crc; a changed
// header field must change that expected value.
TEST(Container, PayloadCrcFollowsFromTheStoredCrc) {
  for (size_t size : {size_t{0}, size_t{1}, size_t{7}, size_t{1000}, size_t{70000}}) {
    const std::vector<uint8_t> payload = sample_payload(size);
    std::vector<uint8_t> file = wrap_container(ContainerMode::kSwingWrapper, payload);
    Result<ContainerHeader> header = parse_container_header(file.data(), file.size());
    ASSERT_TRUE(header.is_ok());
    EXPECT_EQ(header->payload_crc, crc32(payload.data(), payload.size())) << size;
    EXPECT_EQ(header->stored_crc, crc32_update(crc32(file.data() + 4, 8), file.data() + 16, size))
        << size;
    file[5] = 0;  // mode flipped to lossless: a valid header, but the CRC no longer matches
    Result<ContainerHeader> flipped = parse_container_header(file.data(), file.size());
    ASSERT_TRUE(flipped.is_ok());
    EXPECT_NE(flipped->payload_crc, crc32(payload.data(), payload.size())) << size;
  }
}

TEST(Container, WrongMagic) {
  std::vector<uint8_t> file = wrap_container(ContainerMode::kLossless, sample_payload(4));
  file[0] = 'P';
  Result<ContainerView> view = parse_container(file.data(), file.size());
  EXPECT_EQ(view.status().code(), StatusCode::kUnsupported);
  EXPECT_EQ(view.status().message(), "not a .swg file (magic 50, expected 53 57 47 1a)");
  // The bytes up to the first that differs, however many have arrived.
  file[0] = 'S';
  file[2] = 'X';
  EXPECT_EQ(parse_container(file.data(), file.size()).status().message(),
            "not a .swg file (magic 53 57 58, expected 53 57 47 1a)");
  EXPECT_EQ(parse_container(file.data(), 3).status().message(),
            parse_container(file.data(), file.size()).status().message());
  // Two bytes of something else are already "not a .swg file", not "truncated".
  const uint8_t ply[2] = {'p', 'l'};
  EXPECT_EQ(parse_container(ply, 2).status().code(), StatusCode::kUnsupported);
}

TEST(Container, FutureAndZeroVersion) {
  std::vector<uint8_t> file = wrap_container(ContainerMode::kLossless, sample_payload(4));
  file[4] = 7;
  Result<ContainerView> view = parse_container(file.data(), file.size());
  EXPECT_EQ(view.status().code(), StatusCode::kUnsupported);
  EXPECT_EQ(view.status().message(), "format version 7 is newer than this decoder (4)");
  file[4] = 0;
  EXPECT_EQ(parse_container(file.data(), file.size()).status().code(), StatusCode::kUnsupported);
}

TEST(Container, UnknownModeAndNonzeroFlags) {
  std::vector<uint8_t> file = wrap_container(ContainerMode::kLossless, sample_payload(4));
  file[5] = 3;
  Result<ContainerView> mode = parse_container(file.data(), file.size());
  EXPECT_EQ(mode.status().code(), StatusCode::kUnsupported);
  EXPECT_TRUE(contains(mode.status().message(), "unknown mode 3"));
  file[5] = 0;
  file[7] = 0x80;
  Result<ContainerView> flags = parse_container(file.data(), file.size());
  EXPECT_EQ(flags.status().code(), StatusCode::kUnsupported);
  EXPECT_TRUE(contains(flags.status().message(), "flags 0x8000")) << flags.status().message();
}

TEST(Container, HugeDeclaredPayload) {
  std::vector<uint8_t> file = wrap_container(ContainerMode::kLossless, sample_payload(4));
  file[8] = file[9] = file[10] = file[11] = 0xFF;
  Result<ContainerView> view = parse_container(file.data(), file.size());
  EXPECT_EQ(view.status().code(), StatusCode::kTruncated);
  EXPECT_EQ(view.status().message(), "payload needs 4294967295 bytes, 4 remain");
  // The header alone still parses: a streaming decoder learns the size it must wait for.
  Result<ContainerHeader> header = parse_container_header(file.data(), file.size());
  ASSERT_TRUE(header.is_ok());
  EXPECT_EQ(header->payload_size, 0xFFFFFFFFu);
}

TEST(Container, TrailingBytesAndCrcMismatch) {
  std::vector<uint8_t> file = wrap_container(ContainerMode::kLossless, sample_payload(4));
  std::vector<uint8_t> longer = file;
  longer.push_back(0);
  Result<ContainerView> trailing = parse_container(longer.data(), longer.size());
  EXPECT_EQ(trailing.status().code(), StatusCode::kCorruptData);
  EXPECT_TRUE(contains(trailing.status().message(), "1 trailing bytes"));

  file.back() ^= 0x01;
  Result<ContainerView> crc = parse_container(file.data(), file.size());
  EXPECT_EQ(crc.status().code(), StatusCode::kCorruptData);
  EXPECT_TRUE(
      contains(crc.status().message(), "CRC mismatch in the header or the payload (stored 0x"))
      << crc.status().message();
}

}  // namespace
}  // namespace sww
