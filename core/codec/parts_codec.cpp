// Files of several parts: the table, and the decoder that hands each part's bytes to the
// decoder of its mode (see parts_codec.h).
#include "codec/parts_codec.h"

#include <algorithm>
#include <string>

#include "bitstream/byte_io.h"
#include "codec/lossless_codec.h"
#include "codec/swingwrapper_codec.h"
#include "common/assert.h"

namespace sww {
namespace {

constexpr uint8_t kKindModeMask = 0x0F;
constexpr uint8_t kKindKnownBits = kKindModeMask | kPartSimplified;
// The longest table: the count, then a kind byte and two varints per part.
constexpr size_t kMaxTableBytes = kMaxVarintBytes + kMaxParts * (1 + 2 * kMaxVarintBytes);

Status corrupt(const std::string& message) {
  return Status(StatusCode::kCorruptData, "parts table: " + message);
}

Result<PartEntry> read_entry(ByteReader& reader, size_t index) {
  const std::string name = "part " + std::to_string(index + 1);
  Result<uint8_t> kind_read = reader.get_u8("part kind");
  if (!kind_read.is_ok()) return kind_read.status();
  const uint8_t kind = *kind_read;
  const uint8_t mode = kind & kKindModeMask;
  if ((kind & ~kKindKnownBits) != 0 ||
      (mode != static_cast<uint8_t>(ContainerMode::kLossless) &&
       mode != static_cast<uint8_t>(ContainerMode::kSwingWrapper))) {
    return corrupt(name + " has kind " + std::to_string(kind) +
                   " (mode 0 lossless or 1 swingwrapper, flag 16 simplified)");
  }
  PartEntry entry;
  entry.mode = static_cast<ContainerMode>(mode);
  entry.simplified = (kind & kPartSimplified) != 0;
  Result<uint64_t> size = reader.get_varint("part size");
  if (!size.is_ok()) return size.status();
  Result<uint64_t> triangles = reader.get_varint("part triangles");
  if (!triangles.is_ok()) return triangles.status();
  if (*size == 0) return corrupt(name + " has no bytes");
  entry.payload_size = static_cast<size_t>(*size);
  entry.triangles = static_cast<size_t>(*triangles);
  return entry;
}

}  // namespace

Result<PartPayload> part_from_file(const std::vector<uint8_t>& file, size_t triangles,
                                   bool simplified) {
  Result<ContainerView> parsed = parse_container(file.data(), file.size());
  if (!parsed.is_ok()) return parsed.status();
  const ContainerView& view = *parsed;
  if (view.mode() == ContainerMode::kParts) {
    return Status(StatusCode::kInvalidArgument, "a file of parts cannot be a part");
  }
  PartPayload part;
  part.mode = view.mode();
  part.simplified = simplified;
  part.triangles = triangles;
  part.payload.assign(view.payload, view.payload + view.payload_size);
  return part;
}

std::vector<uint8_t> wrap_parts(const std::vector<PartPayload>& parts) {
  SWW_ASSERT(!parts.empty() && parts.size() <= kMaxParts);
  ByteWriter w;
  w.put_varint(parts.size());
  for (const PartPayload& part : parts) {
    SWW_ASSERT(!part.payload.empty());
    w.put_u8(static_cast<uint8_t>(static_cast<uint8_t>(part.mode) |
                                  (part.simplified ? kPartSimplified : 0)));
    w.put_varint(part.payload.size());
    w.put_varint(part.triangles);
  }
  for (const PartPayload& part : parts) w.put_bytes(part.payload);
  return wrap_container(ContainerMode::kParts, w.take());
}

Result<std::vector<PartEntry>> read_parts_table(const uint8_t* payload, size_t size,
                                                size_t payload_size) {
  ByteReader reader(payload, std::min(size, payload_size));
  Result<uint64_t> count_read = reader.get_varint("parts");
  if (!count_read.is_ok()) return count_read.status();
  const uint64_t count = *count_read;
  if (count == 0 || count > kMaxParts) {
    return corrupt(std::to_string(count) + " parts (1 to " + std::to_string(kMaxParts) + ")");
  }
  std::vector<PartEntry> parts;
  parts.reserve(static_cast<size_t>(count));
  for (size_t i = 0; i < count; ++i) {
    Result<PartEntry> entry = read_entry(reader, i);
    if (!entry.is_ok()) return entry.status();
    parts.push_back(*entry);
  }
  // The sizes must add up to the payload exactly; each is below it, so the sum cannot wrap.
  size_t offset = reader.position();
  for (PartEntry& part : parts) {
    if (part.payload_size > payload_size - offset) {
      return corrupt("the parts' sizes add up to more than the payload's " +
                     std::to_string(payload_size) + " bytes");
    }
    part.payload_offset = offset;
    offset += part.payload_size;
  }
  if (offset != payload_size) {
    return corrupt("the parts end at byte " + std::to_string(offset) + " of a payload of " +
                   std::to_string(payload_size));
  }
  return parts;
}

struct PartsPayloadDecoder::State {
  size_t payload_size = 0;
  DecodeOptions options;
  uint8_t version = kFormatVersion;

  std::vector<uint8_t> table_bytes;  // until the table is in
  std::vector<PartEntry> parts;
  size_t received = 0;  // payload bytes fed
  size_t current = 0;   // the part under way
  std::unique_ptr<PayloadDecoder> decoder;
  size_t fed = 0;  // bytes of the current part fed
  Status error;
  bool done = false;

  // The parts decoded so far, then the part under way from where it starts.
  std::vector<glm::dvec3> positions;
  std::vector<Triangle> triangles;
  std::vector<uint8_t> labels;
  std::vector<size_t> first_triangles;
  size_t vertex_base = 0;    // the current part's first vertex
  size_t triangle_base = 0;  // and first triangle

  Status fail(Status status) {
    error = std::move(status);
    return error;
  }
  Status fail_part(const Status& status) {
    return fail(Status(status.code(), "part " + std::to_string(current + 1) + " of " +
                                          std::to_string(parts.size()) + " (" +
                                          container_mode_name(parts[current].mode) +
                                          "): " + status.message()));
  }

  Status read_table(const uint8_t*& data, size_t& size);
  void start_part();
  // Brings positions, triangles and labels up to the current part's decoder: appends what it
  // added, or, once it is done (its last steps may rewrite both), copies its lists anew.
  void sync_part();
  Status feed_parts(const uint8_t* data, size_t size);
};

Status PartsPayloadDecoder::State::read_table(const uint8_t*& data, size_t& size) {
  const size_t take = std::min(size, kMaxTableBytes - table_bytes.size());
  table_bytes.insert(table_bytes.end(), data, data + take);
  Result<std::vector<PartEntry>> table =
      read_parts_table(table_bytes.data(), table_bytes.size(), payload_size);
  if (!table.is_ok()) {
    if (table.status().code() == StatusCode::kTruncated &&
        table_bytes.size() < std::min(payload_size, kMaxTableBytes)) {
      data += take;
      size -= take;
      return Status::ok();
    }
    return fail(table.status());
  }
  parts = std::move(*table);
  // The bytes of this feed past the table belong to the first part.
  const size_t table_size = parts.front().payload_offset;
  const size_t used = take - (table_bytes.size() - table_size);
  data += used;
  size -= used;
  table_bytes.clear();
  table_bytes.shrink_to_fit();
  start_part();
  return Status::ok();
}

void PartsPayloadDecoder::State::start_part() {
  const PartEntry& part = parts[current];
  if (part.mode == ContainerMode::kLossless) {
    decoder = std::make_unique<LosslessPayloadDecoder>(part.payload_size, version);
  } else {
    decoder = std::make_unique<SwingWrapperPayloadDecoder>(part.payload_size, options, version);
  }
  fed = 0;
  vertex_base = positions.size();
  triangle_base = triangles.size();
  first_triangles.push_back(triangle_base);
}

void PartsPayloadDecoder::State::sync_part() {
  const std::vector<glm::dvec3>& p = decoder->positions();
  const std::vector<Triangle>& t = decoder->triangles();
  const std::vector<uint8_t>& l = decoder->labels();
  size_t from_vertex = positions.size() - vertex_base;
  size_t from_triangle = triangles.size() - triangle_base;
  if (decoder->done() || from_vertex > p.size() || from_triangle > t.size()) {
    positions.resize(vertex_base);
    triangles.resize(triangle_base);
    labels.resize(triangle_base);
    from_vertex = from_triangle = 0;
  }
  positions.insert(positions.end(), p.begin() + static_cast<std::ptrdiff_t>(from_vertex), p.end());
  const uint32_t base = static_cast<uint32_t>(vertex_base);
  for (size_t i = from_triangle; i < t.size(); ++i) {
    triangles.push_back({t[i][0] + base, t[i][1] + base, t[i][2] + base});
    labels.push_back(i < l.size() ? l[i] : kLosslessFaceLabel);
  }
}

Status PartsPayloadDecoder::State::feed_parts(const uint8_t* data, size_t size) {
  while (size > 0) {
    const PartEntry& part = parts[current];
    const size_t take = std::min(size, part.payload_size - fed);
    const Status status = decoder->feed(data, take);
    if (!status.is_ok()) return fail_part(status);
    data += take;
    size -= take;
    fed += take;
    sync_part();
    if (fed < part.payload_size) break;
    if (!decoder->done()) {
      return fail_part(Status(StatusCode::kTruncated, "its payload ends before its mesh"));
    }
    // The table counts the triangles of the default decode: a sharpening forced on or off
    // changes a retiled part's.
    const bool counted =
        part.mode == ContainerMode::kLossless || options.sharpen == SharpenMode::kAuto;
    if (counted && decoder->triangles().size() != part.triangles) {
      return fail_part(
          Status(StatusCode::kCorruptData, std::to_string(decoder->triangles().size()) +
                                               " triangles decoded, the table says " +
                                               std::to_string(part.triangles)));
    }
    if (current + 1 == parts.size()) {
      done = true;
      decoder.reset();
      return Status::ok();
    }
    ++current;
    start_part();
  }
  return Status::ok();
}

PartsPayloadDecoder::PartsPayloadDecoder(size_t payload_size, const DecodeOptions& options,
                                         uint8_t version)
    : state_(std::make_unique<State>()) {
  state_->payload_size = payload_size;
  state_->options = options;
  state_->version = version;
}
PartsPayloadDecoder::~PartsPayloadDecoder() = default;
PartsPayloadDecoder::PartsPayloadDecoder(PartsPayloadDecoder&&) noexcept = default;
PartsPayloadDecoder& PartsPayloadDecoder::operator=(PartsPayloadDecoder&&) noexcept = default;

Status PartsPayloadDecoder::feed(const uint8_t* data, size_t size) {
  State& s = *state_;
  if (!s.error.is_ok()) return s.error;
  if (size > s.payload_size - s.received || (s.done && size > 0)) {
    return s.fail(Status(StatusCode::kCorruptData, "bytes after the parts payload"));
  }
  s.received += size;
  if (s.parts.empty()) {
    SWW_RETURN_IF_ERROR(s.read_table(data, size));
    if (s.parts.empty()) return Status::ok();
  }
  if (s.done) return Status::ok();
  return s.feed_parts(data, size);
}

bool PartsPayloadDecoder::done() const {
  return state_->done;
}
const std::vector<glm::dvec3>& PartsPayloadDecoder::positions() const {
  return state_->positions;
}
const std::vector<Triangle>& PartsPayloadDecoder::triangles() const {
  return state_->triangles;
}
size_t PartsPayloadDecoder::expected_triangles() const {
  const State& s = *state_;
  if (s.done) return s.triangles.size();
  size_t sum = 0;
  for (const PartEntry& part : s.parts) {
    // A forced sharpening makes a retiled part's count known only at the end.
    if (part.mode == ContainerMode::kSwingWrapper && s.options.sharpen != SharpenMode::kAuto) {
      return 0;
    }
    sum += part.triangles;
  }
  return sum;
}
size_t PartsPayloadDecoder::announced_triangles() const {
  if (state_->done) return state_->triangles.size();
  size_t sum = 0;
  for (const PartEntry& part : state_->parts) sum += part.triangles;
  return sum;
}
const std::vector<uint8_t>& PartsPayloadDecoder::labels() const {
  return state_->labels;
}
const std::vector<PartEntry>& PartsPayloadDecoder::parts() const {
  return state_->parts;
}
const std::vector<size_t>& PartsPayloadDecoder::part_first_triangles() const {
  return state_->first_triangles;
}

}  // namespace sww
