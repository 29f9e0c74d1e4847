// PayloadDecoder: what StreamDecoder asks of the incremental decoder of a container mode's
// payload (LosslessPayloadDecoder, SwingWrapperPayloadDecoder), so that it holds one of either.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/status.h"
#include "mesh/indexed_mesh.h"

namespace sww {

// Empty lists, for a decoder that has none yet.
inline const std::vector<glm::dvec3> kNoPositions;
inline const std::vector<Triangle> kNoTriangles;
inline const std::vector<uint8_t> kNoLabels;

// Face labels beyond the Clers symbols 0..5 (edgebreaker/clers.h): a component's first face,
// and a part of a face that the sharpener split off and appended.
constexpr uint8_t kFirstFaceLabel = 6;
constexpr uint8_t kSplitFaceLabel = 7;

// Whether the decoder sharpens a SwingWrapper mesh (sharpen/sharpen.h) at its end: as the
// header says (kAuto), always (kOn: the header's threshold, else kDefaultSharpenCode), never.
enum class SharpenMode : uint8_t { kAuto = 0, kOn = 1, kOff = 2 };

struct DecodeOptions {
  SharpenMode sharpen = SharpenMode::kAuto;
};

class PayloadDecoder {
 public:
  virtual ~PayloadDecoder() = default;

  // Appends payload bytes (not the container header) and decodes as far as they allow. Errors
  // are sticky: every later call returns the same Status.
  virtual Status feed(const uint8_t* data, size_t size) = 0;
  // True once the whole payload is decoded.
  virtual bool done() const = 0;
  // The decoded vertices, and the faces whose three vertices are decoded, in traversal order;
  // their number never decreases. A sharpened SwingWrapper mesh is the one exception: once
  // done(), its split faces are rewritten in place and their other parts appended, so the
  // final triangles extend a partial list only in number, not as a prefix.
  virtual const std::vector<glm::dvec3>& positions() const = 0;
  virtual const std::vector<Triangle>& triangles() const = 0;
  // The number of triangles of the finished mesh, triangles().size() once done; 0 until it is
  // known (lossless: after the holes section; SwingWrapper: see its decoder).
  virtual size_t expected_triangles() const = 0;
  // What the header announces before the count is known, for progress displays: the exact
  // count where expected_triangles() has it, else an estimate (SwingWrapper: the header's face
  // count, hole faces included); 0 before the header.
  virtual size_t announced_triangles() const { return expected_triangles(); }
  // What made each of triangles(), where the mode keeps it (SwingWrapper; empty otherwise): the
  // Clers symbol of the face as a number (Clers::kC = 0 ... kM = 5), kFirstFaceLabel or
  // kSplitFaceLabel.
  virtual const std::vector<uint8_t>& labels() const { return kNoLabels; }

 protected:
  PayloadDecoder() = default;
  PayloadDecoder(PayloadDecoder&&) noexcept = default;
  PayloadDecoder& operator=(PayloadDecoder&&) noexcept = default;
};

}  // namespace sww
