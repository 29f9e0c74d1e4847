// The SwingWrapper payload header: its format byte, angle bits, sizing parameters and counts,
// written by the encoder and parsed (and checked against the payload size) by the decoder. The
// layout is in swingwrapper_codec.h.
#include <string>

#include "bitstream/byte_io.h"
#include "codec/swingwrapper_codec.h"
#include "common/checks.h"
#include "common/invalid_index.h"
#include "geometry/denoise.h"
#include "geometry/dihedral.h"

namespace sww {
namespace {

// An adaptive decision costs at least about 0.0032 bits, a symbol three of them.
constexpr uint64_t kMaxSymbolsPerPayloadByte = 1000;
constexpr size_t kFirstVertexBytes = 36;
// Bit 7 of the angle-bits byte: a lift strength byte follows the sizing parameters.
constexpr uint8_t kLiftFlag = 0x80;
// Bit 6 of the angle-bits byte: a sharpening threshold byte follows (after the lift's).
constexpr uint8_t kSharpenFlag = 0x40;
// Bit 5 of the angle-bits byte: a denoising code byte follows (after the sharpening's).
constexpr uint8_t kDenoiseFlag = 0x20;

Status corrupt(const std::string& message) {
  return Status(StatusCode::kCorruptData, "swingwrapper: " + message);
}

// The code byte a flag announces (0 when the flag is off); a flagged 0 is corrupt.
Result<uint8_t> flagged_code(ByteReader& reader, bool flagged, const char* what) {
  if (!flagged) return uint8_t{0};
  Result<uint8_t> b = reader.get_u8(what);
  if (!b.is_ok()) return b.status().with_context("swingwrapper header");
  if (*b == 0)
    return corrupt(std::string("header: the ") + what + " flag is set with a zero " + what);
  return *b;
}

// The five sizing bytes when the format byte flags them (strength 0, none, otherwise).
Result<SizingParams> read_sizing(ByteReader& reader, bool flagged) {
  SizingParams sizing;
  if (!flagged) return sizing;
  uint8_t* fields[5] = {&sizing.strength, &sizing.range, &sizing.reference, &sizing.grading,
                        &sizing.rule};
  for (uint8_t* field : fields) {
    Result<uint8_t> b = reader.get_u8("sizing parameters");
    if (!b.is_ok()) return b.status().with_context("swingwrapper header");
    *field = *b;
  }
  return sizing;
}

// The decoder's last steps that the angle-bits byte flags: lift, sharpening, denoising.
Status read_last_steps(ByteReader& reader, uint8_t bits, SwingWrapperHeader* h) {
  Result<uint8_t> lift = flagged_code(reader, (bits & kLiftFlag) != 0, "lift strength");
  if (!lift.is_ok()) return lift.status();
  Result<uint8_t> sharpen =
      flagged_code(reader, (bits & kSharpenFlag) != 0, "sharpening threshold");
  if (!sharpen.is_ok()) return sharpen.status();
  Result<uint8_t> denoise = flagged_code(reader, (bits & kDenoiseFlag) != 0, "denoising code");
  if (!denoise.is_ok()) return denoise.status();
  if (*denoise != 0 && !valid_denoise_code(*denoise)) {
    return corrupt("header: denoising code " + std::to_string(*denoise) + " has no strength");
  }
  h->lift = *lift;
  h->sharpen = *sharpen;
  h->denoise = *denoise;
  return Status::ok();
}

// The vertex, face and component counts of M'.
Status read_counts(ByteReader& reader, SwingWrapperHeader* h) {
  Result<uint64_t> counts[3] = {reader.get_varint("vertex count"), 0u, 0u};
  if (counts[0].is_ok()) counts[1] = reader.get_varint("face count");
  if (counts[0].is_ok() && counts[1].is_ok()) counts[2] = reader.get_varint("component count");
  for (const Result<uint64_t>& count : counts) {
    if (!count.is_ok()) return count.status().with_context("swingwrapper header");
  }
  h->vertices = *counts[0];
  h->faces = *counts[1];
  h->components = *counts[2];
  return Status::ok();
}

// The format byte's fields (hole flags, clers context, prediction) and the sizing field.
Status read_format(uint8_t format, const SizingParams& sizing, SwingWrapperHeader* h) {
  const uint8_t clers_context = format & 0x07;
  const auto prediction = static_cast<uint8_t>((format >> 4) & 0x03);
  h->has_holes = (format & 0x80) != 0;
  h->has_dummies = (format & 0x40) != 0;
  if (h->has_dummies && !h->has_holes) {
    return Status(StatusCode::kUnsupported,
                  "swingwrapper header: dummy-vertex holes without hole flags (format byte " +
                      std::to_string(format) + ")");
  }
  if (clers_context >= kNumSwClersContexts || prediction >= kNumSwAnglePredictions) {
    return Status(StatusCode::kUnsupported,
                  "swingwrapper header: unknown format byte " + std::to_string(format));
  }
  if ((format & 0x08) != 0 && sizing.strength == 0) {
    return corrupt("header: the adaptive edge length flag is set with strength 0");
  }
  SWW_RETURN_IF_ERROR(check_sizing_params(sizing).with_context("swingwrapper: header"));
  h->clers_context = static_cast<SwClersContext>(clers_context);
  h->angle_prediction = static_cast<SwAnglePrediction>(prediction);
  h->sizing = sizing;
  return Status::ok();
}

// The angle bits in range, and counts that the body's bytes can hold.
Status check_fit(const SwingWrapperHeader& h, size_t payload_size) {
  SWW_RETURN_IF_ERROR(check_in_range(h.angle_bits, kMinAngleBits, kMaxAngleBits, "angle bits",
                                     StatusCode::kCorruptData)
                          .with_context("swingwrapper: header"));
  const uint64_t body = payload_size > h.header_bytes ? payload_size - h.header_bytes : 0;
  if (h.components == 0 || h.components * kFirstVertexBytes > body) {
    return corrupt("header: " + std::to_string(h.components) + " components need " +
                   std::to_string(kFirstVertexBytes) + " bytes each, " + std::to_string(body) +
                   " body bytes remain");
  }
  if (h.faces < 4 * h.components || h.faces > (body + 16) * kMaxSymbolsPerPayloadByte ||
      h.faces >= kInvalidIndex / 3) {
    return corrupt("header: " + std::to_string(h.faces) + " faces cannot fit in " +
                   std::to_string(body) + " body bytes");
  }
  if (h.vertices < 4 * h.components || h.vertices > h.faces / 2 + 2 * h.components) {
    return corrupt("header: " + std::to_string(h.vertices) + " vertices do not fit " +
                   std::to_string(h.faces) + " faces");
  }
  return Status::ok();
}

}  // namespace

void write_swingwrapper_header(ByteWriter& w, const SwingWrapperHeader& h) {
  w.put_u8(static_cast<uint8_t>(
      static_cast<uint8_t>(h.clers_context) | (static_cast<uint8_t>(h.angle_prediction) << 4) |
      (h.sizing.enabled() ? 0x08 : 0) | (h.has_dummies ? 0x40 : 0) | (h.has_holes ? 0x80 : 0)));
  w.put_u8(static_cast<uint8_t>(h.angle_bits | (h.lift != 0 ? kLiftFlag : 0) |
                                (h.sharpen != 0 ? kSharpenFlag : 0) |
                                (h.denoise != 0 ? kDenoiseFlag : 0)));
  if (h.sizing.enabled()) {
    for (uint8_t b :
         {h.sizing.strength, h.sizing.range, h.sizing.reference, h.sizing.grading, h.sizing.rule})
      w.put_u8(b);
  }
  if (h.lift != 0) w.put_u8(h.lift);
  if (h.sharpen != 0) w.put_u8(h.sharpen);
  if (h.denoise != 0) w.put_u8(h.denoise);
  w.put_varint(h.vertices);
  w.put_varint(h.faces);
  w.put_varint(h.components);
}

Result<SwingWrapperHeader> parse_swingwrapper_header(const uint8_t* payload, size_t size,
                                                     size_t payload_size) {
  ByteReader reader(payload, size);
  // The format and angle-bits bytes.
  Result<uint8_t> format = reader.get_u8("format");
  if (!format.is_ok()) return format.status().with_context("swingwrapper header");
  Result<uint8_t> bits = reader.get_u8("angle bits");
  if (!bits.is_ok()) return bits.status().with_context("swingwrapper header");
  // The bytes they flag, then the counts.
  Result<SizingParams> sizing = read_sizing(reader, (*format & 0x08) != 0);
  if (!sizing.is_ok()) return sizing.status();
  SwingWrapperHeader h;
  SWW_RETURN_IF_ERROR(read_last_steps(reader, *bits, &h));
  SWW_RETURN_IF_ERROR(read_counts(reader, &h));
  // What they say, checked.
  SWW_RETURN_IF_ERROR(read_format(*format, *sizing, &h));
  h.angle_bits = *bits & ~(kLiftFlag | kSharpenFlag | kDenoiseFlag);
  h.header_bytes = reader.position();
  SWW_RETURN_IF_ERROR(check_fit(h, payload_size));
  return h;
}

}  // namespace sww
