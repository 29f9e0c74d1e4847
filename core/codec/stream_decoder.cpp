// Container-level decoding, whole-file and streaming (see stream_decoder.h).
#include "codec/stream_decoder.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "bitstream/crc32.h"
#include "codec/lossless_codec.h"
#include "codec/parts_codec.h"
#include "codec/swingwrapper_codec.h"
#include "common/invalid_index.h"

namespace sww {
namespace {

std::string hex32(uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%08x", value);
  return text;
}

}  // namespace

StreamDecoder::StreamDecoder(const DecodeOptions& options) : options_(options) {}
StreamDecoder::~StreamDecoder() = default;
StreamDecoder::StreamDecoder(StreamDecoder&&) noexcept = default;
StreamDecoder& StreamDecoder::operator=(StreamDecoder&&) noexcept = default;

Status StreamDecoder::fail(Status status) {
  error_ = std::move(status);
  return error_;
}

Status StreamDecoder::feed(const uint8_t* data, size_t size) {
  if (!error_.is_ok()) return error_;
  if (done_) {
    return size == 0 ? Status::ok()
                     : fail(Status(StatusCode::kCorruptData, "bytes after the end of the file"));
  }
  received_ += size;
  // Header.
  if (!have_header_) {
    const size_t take = std::min(size, kContainerHeaderSize - header_bytes_.size());
    header_bytes_.insert(header_bytes_.end(), data, data + take);
    data += take;
    size -= take;
    Result<ContainerHeader> header =
        parse_container_header(header_bytes_.data(), header_bytes_.size());
    if (!header.is_ok()) {
      if (header.status().code() == StatusCode::kTruncated) return Status::ok();
      return fail(header.status());
    }
    header_ = *header;
    have_header_ = true;
    if (header_.mode == ContainerMode::kLossless) {
      if (header_.version < kFirstLosslessVersion) {
        return fail(Status(StatusCode::kUnsupported,
                           "a lossless file of format version " + std::to_string(header_.version) +
                               " (its geometry coded before version " +
                               std::to_string(kFirstLosslessVersion) +
                               "): re-encode it from its mesh with this version"));
      }
      payload_ = std::make_unique<LosslessPayloadDecoder>(header_.payload_size, header_.version);
    } else if (header_.mode == ContainerMode::kSwingWrapper) {
      payload_ = std::make_unique<SwingWrapperPayloadDecoder>(header_.payload_size, options_,
                                                              header_.version);
    } else if (header_.mode == ContainerMode::kParts) {
      payload_ =
          std::make_unique<PartsPayloadDecoder>(header_.payload_size, options_, header_.version);
    } else {
      return fail(Status(StatusCode::kUnsupported, std::string("mode ") +
                                                       container_mode_name(header_.mode) +
                                                       " is not supported by this decoder"));
    }
  }
  // Payload.
  if (size > 0) {
    crc_ = crc32_update(crc_, data, size);
    Status status = payload_->feed(data, size);
    if (!status.is_ok()) return fail(status);
  }
  if (received_ == kContainerHeaderSize + header_.payload_size) {
    if (crc_ != header_.payload_crc) {
      return fail(Status(StatusCode::kCorruptData, "payload CRC mismatch (stored " +
                                                       hex32(header_.payload_crc) + ", computed " +
                                                       hex32(crc_) + ")"));
    }
    if (!payload_->done()) return fail(Status(StatusCode::kInternal, "payload not finished"));
    done_ = true;
  }
  return Status::ok();
}

size_t StreamDecoder::total_bytes() const {
  return have_header_ ? kContainerHeaderSize + header_.payload_size : 0;
}

size_t StreamDecoder::expected_triangles() const {
  return payload_ ? payload_->expected_triangles() : 0;
}

size_t StreamDecoder::announced_triangles() const {
  return payload_ ? payload_->announced_triangles() : 0;
}

const std::vector<glm::dvec3>& StreamDecoder::positions() const {
  return payload_ ? payload_->positions() : kNoPositions;
}

const std::vector<Triangle>& StreamDecoder::triangles() const {
  return payload_ ? payload_->triangles() : kNoTriangles;
}

const std::vector<uint8_t>& StreamDecoder::labels() const {
  return payload_ ? payload_->labels() : kNoLabels;
}

IndexedMesh StreamDecoder::mesh() const {
  // Vertices that only faces closing holes used are not part of the delivered mesh.
  const std::vector<glm::dvec3>& all = positions();
  std::vector<uint32_t> index(all.size(), kInvalidIndex);
  for (const Triangle& t : triangles()) {
    for (uint32_t v : t) index[v] = 0;
  }
  IndexedMesh out;
  for (size_t v = 0; v < all.size(); ++v) {
    if (index[v] == kInvalidIndex) continue;
    index[v] = static_cast<uint32_t>(out.positions.size());
    out.positions.push_back(all[v]);
  }
  out.triangles = triangles();
  for (Triangle& t : out.triangles) {
    for (uint32_t& v : t) v = index[v];
  }
  return out;
}

Result<IndexedMesh> decode_swg(const uint8_t* data, size_t size, const DecodeOptions& options) {
  Result<ContainerView> view = parse_container(data, size);
  if (!view.is_ok()) return view.status();
  StreamDecoder decoder(options);
  SWW_RETURN_IF_ERROR(decoder.feed(data, size));
  if (!decoder.done()) return Status(StatusCode::kTruncated, "the file ends early");
  return decoder.mesh();
}

}  // namespace sww
