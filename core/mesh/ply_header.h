// The header of a PLY file (internal to mesh/): its encoding, elements and properties, and
// the size of one binary record. Read by the pre-check and by our own PLY reader.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/status.h"
#include "mesh/file_scan.h"

namespace sww::scan {

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64, kBad };

inline PlyType ply_type(std::string_view name) {
  if (name == "char" || name == "int8") return PlyType::kInt8;
  if (name == "uchar" || name == "uint8") return PlyType::kUint8;
  if (name == "short" || name == "int16") return PlyType::kInt16;
  if (name == "ushort" || name == "uint16") return PlyType::kUint16;
  if (name == "int" || name == "int32") return PlyType::kInt32;
  if (name == "uint" || name == "uint32") return PlyType::kUint32;
  if (name == "float" || name == "float32") return PlyType::kFloat32;
  if (name == "double" || name == "float64") return PlyType::kFloat64;
  return PlyType::kBad;
}

inline size_t ply_size(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
    case PlyType::kBad:
      break;
  }
  return 0;
}

inline bool is_float(PlyType type) {
  return type == PlyType::kFloat32 || type == PlyType::kFloat64;
}

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::kBad;
  std::string count_type_name;  // as the header spells it ("uchar", "uint8", ...)
  PlyType type = PlyType::kBad;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  enum class Encoding { kAscii, kLittleEndian, kBigEndian } encoding = Encoding::kAscii;
  std::vector<PlyElement> elements;
  size_t body_offset = 0;
  size_t body_first_line = 0;
  // The header's lines end in a CR alone (as one CAD package writes them): OpenMesh's reader
  // cannot read such a file, read_ply() can.
  bool cr_line_ends = false;
};

inline std::string plural_name(const std::string& element) {
  if (element == "vertex") return "vertices";
  if (element == "face") return "faces";
  if (element == "tristrips") return "triangle strips";
  return "'" + element + "' records";
}

// Whether the index list `p` of a face or tristrips element holds vertex indices.
inline bool is_index_property(const PlyProperty& p) {
  return p.name == "vertex_indices" || p.name == "vertex_index";
}

// Whether `element` holds faces: polygons ("face") or triangle strips ("tristrips").
inline bool is_face_element(const PlyElement& element) {
  return element.name == "face" || element.name == "tristrips";
}

// The index of the last vertex, face or tristrips element (0 when there is none): no reader
// looks at the elements after it.
size_t last_mesh_element(const PlyHeader& header);

// Refuses, up to last_mesh_element(), what no reader can read: an element with records but no
// properties, vertex indices that are not a list (kUnsupported) or not integers, no vertex or
// no face or tristrips element (kParseError).
Status check_ply_elements(const PlyHeader& header);

// Parses the header lines up to end_header. kParseError naming the line for a malformed one,
// kUnsupported for an unknown format.
Result<PlyHeader> parse_ply_header(std::string_view text);

// Number of bytes of one record of `element` starting at `p`, or 0 when it runs past `end`.
inline size_t ply_record_size(const PlyElement& element, const uint8_t* p, const uint8_t* end,
                              bool big_endian) {
  size_t size = 0;
  for (const PlyProperty& property : element.properties) {
    const size_t left = static_cast<size_t>(end - p) - size;
    if (!property.is_list) {
      if (left < ply_size(property.type)) return 0;
      size += ply_size(property.type);
      continue;
    }
    const size_t count_size = ply_size(property.count_type);
    if (left < count_size) return 0;
    const uint64_t count = read_uint(p + size, count_size, big_endian);
    if ((left - count_size) / ply_size(property.type) < count) return 0;
    size += count_size + static_cast<size_t>(count) * ply_size(property.type);
  }
  return size;
}

}  // namespace sww::scan
