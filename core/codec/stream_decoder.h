// Decoding .swg files: whole files, or byte by byte as they stream in.
//
// StreamDecoder reads the container header from the first 16 bytes, then hands the payload to
// the decoder of its mode (lossless or SwingWrapper) as it arrives. After every feed() the
// triangles whose three vertices are known are available, in traversal order, and their number
// never decreases; the CRC is checked once the last byte is in. decode_swg() checks the CRC first,
// so that a damaged file is reported as such rather than as the first impossible symbol.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "bitstream/container.h"
#include "codec/payload_decoder.h"
#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww {

class StreamDecoder {
 public:
  explicit StreamDecoder(const DecodeOptions& options = {});
  ~StreamDecoder();
  StreamDecoder(StreamDecoder&&) noexcept;
  StreamDecoder& operator=(StreamDecoder&&) noexcept;

  // Appends bytes; errors are sticky (every later call returns the same Status).
  Status feed(const uint8_t* data, size_t size);

  // True once the whole file has been decoded and its CRC checked.
  bool done() const { return done_; }
  size_t bytes_received() const { return received_; }
  // The file size from its header, 0 until the header is in.
  size_t total_bytes() const;
  ContainerMode mode() const { return header_.mode; }
  // The number of triangles of the finished mesh, triangles().size() once done; 0 until it is
  // known. A lossless file knows it after its holes section; a SwingWrapper file from its
  // payload header when it has no holes and is not sharpened, otherwise (faces that close holes
  // are flagged one by one, the sharpener adds faces at the end) once done.
  size_t expected_triangles() const;
  // The exact count where known, else the header's estimate (PayloadDecoder::
  // announced_triangles()), for progress displays.
  size_t announced_triangles() const;

  const std::vector<glm::dvec3>& positions() const;
  const std::vector<Triangle>& triangles() const;
  // What made each of triangles() (SwingWrapper files; empty for lossless ones): see
  // PayloadDecoder::labels().
  const std::vector<uint8_t>& labels() const;
  // The mesh decoded so far (a copy).
  IndexedMesh mesh() const;

 private:
  Status fail(Status status);

  std::vector<uint8_t> header_bytes_;
  ContainerHeader header_;
  bool have_header_ = false;
  bool done_ = false;
  size_t received_ = 0;
  uint32_t crc_ = 0;
  Status error_;
  std::unique_ptr<PayloadDecoder> payload_;  // the decoder of the header's mode
  DecodeOptions options_;
};

// Decodes a complete .swg file (options: whether to sharpen, see DecodeOptions).
Result<IndexedMesh> decode_swg(const uint8_t* data, size_t size, const DecodeOptions& options = {});
inline Result<IndexedMesh> decode_swg(const std::vector<uint8_t>& file,
                                      const DecodeOptions& options = {}) {
  return decode_swg(file.data(), file.size(), options);
}

}  // namespace sww
