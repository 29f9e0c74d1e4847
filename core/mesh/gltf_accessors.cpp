// glTF accessors read as numbers (Khronos, "glTF 2.0 Specification", 3.6 buffers, views and
// accessors, 3.6.2.3 sparse accessors, 3.11 normalized integers; KHR_mesh_quantization's
// integer positions; EXT_meshopt_compression's buffer views through meshoptimizer's decoders).
#include <meshoptimizer.h>

#include <algorithm>
#include <cstring>

#include "mesh/file_scan.h"
#include "mesh/gltf_internal.h"

namespace sww::gltf {
namespace {

using scan::parse_error;
using scan::str;
using scan::unsupported;

std::string num(int n) {
  return std::to_string(n);
}

size_t component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// One little-endian component at `p` as a double (glTF 3.11 for the normalized ones).
double component_value(const unsigned char* p, int type, bool normalized) {
  const auto bits = static_cast<uint32_t>(scan::read_uint(p, component_size(type), false));
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<int8_t>(static_cast<uint8_t>(bits));
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? bits / 255.0 : bits;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const auto v = static_cast<int16_t>(static_cast<uint16_t>(bits));
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return normalized ? bits / 65535.0 : bits;
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float value = 0.0f;
      std::memcpy(&value, &bits, sizeof(value));
      return value;
    }
    default:
      return bits;
  }
}

int int_member(const tinygltf::Value& object, const char* key, int fallback) {
  if (!object.Has(key) || !object.Get(key).IsNumber()) return fallback;
  return object.Get(key).GetNumberAsInt();
}

std::string string_member(const tinygltf::Value& object, const char* key, const char* fallback) {
  if (!object.Has(key) || !object.Get(key).IsString()) return fallback;
  return object.Get(key).Get<std::string>();
}

// Reads `count` elements of `element_size` bytes at `stride` from `offset` of `bytes` into
// `out` (components of `type`), after checking that they lie inside.
Status read_elements(const BufferViews::Bytes& bytes, size_t offset, size_t count, size_t stride,
                     int type, bool normalized, int components, const std::string& name,
                     std::vector<double>& out) {
  const size_t size = component_size(type);
  const size_t element_size = size * static_cast<size_t>(components);
  if (stride < element_size) {
    return parse_error(name + " has a byteStride of " + str(stride) + ", less than the " +
                       str(element_size) + " bytes of an element");
  }
  const size_t avail = offset <= bytes.size ? bytes.size - offset : 0;
  if (count > 0 && (avail < element_size || (count - 1) > (avail - element_size) / stride)) {
    return parse_error(name + " (" + str(count) + " elements of " + str(element_size) +
                       " bytes from byte " + str(offset) + ") runs past the " + str(bytes.size) +
                       " bytes of its bufferView");
  }
  out.resize(count * static_cast<size_t>(components));
  for (size_t i = 0; i < count; ++i) {
    const unsigned char* p = bytes.data + offset + i * stride;
    for (int k = 0; k < components; ++k) {
      out[i * static_cast<size_t>(components) + static_cast<size_t>(k)] =
          component_value(p + static_cast<size_t>(k) * size, type, normalized);
    }
  }
  return Status::ok();
}

// Applies a sparse accessor's substitutions (3.6.2.3) to `values`.
Status apply_sparse(const tinygltf::Accessor& a, BufferViews& views, int components,
                    const std::string& name, std::vector<double>& values) {
  const auto count = static_cast<size_t>(std::max(a.sparse.count, 0));
  Result<BufferViews::Bytes> index_view = views.get(a.sparse.indices.bufferView);
  if (!index_view) return index_view.status().with_context(name + " sparse indices");
  std::vector<double> indices;
  const int index_type = a.sparse.indices.componentType;
  if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    return parse_error(name + " has sparse indices of component type " + num(index_type));
  }
  SWW_RETURN_IF_ERROR(read_elements(*index_view, static_cast<size_t>(a.sparse.indices.byteOffset),
                                    count, component_size(index_type), index_type, false, 1,
                                    name + " sparse indices", indices));
  Result<BufferViews::Bytes> value_view = views.get(a.sparse.values.bufferView);
  if (!value_view) return value_view.status().with_context(name + " sparse values");
  std::vector<double> substitutes;
  const size_t element = component_size(a.componentType) * static_cast<size_t>(components);
  SWW_RETURN_IF_ERROR(read_elements(*value_view, static_cast<size_t>(a.sparse.values.byteOffset),
                                    count, element, a.componentType, a.normalized, components,
                                    name + " sparse values", substitutes));
  const size_t n = static_cast<size_t>(components);
  for (size_t i = 0; i < count; ++i) {
    const double at = indices[i];
    if (at >= static_cast<double>(a.count)) {
      return parse_error(name + " sparse index " + str(i) + " is " +
                         str(static_cast<uint64_t>(at)) + ", beyond its " + str(a.count) +
                         " elements");
    }
    std::copy_n(substitutes.begin() + static_cast<std::ptrdiff_t>(i * n), n,
                values.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(at) * n));
  }
  return Status::ok();
}

size_t total_buffer_bytes(const tinygltf::Model& model) {
  size_t bytes = 0;
  for (const tinygltf::Buffer& b : model.buffers) bytes += b.data.size();
  return bytes;
}

}  // namespace

Result<BufferViews::Bytes> BufferViews::get(int index) {
  if (index < 0 || static_cast<size_t>(index) >= model_.bufferViews.size()) {
    return parse_error("bufferView " + num(index) + " does not exist (the file has " +
                       str(model_.bufferViews.size()) + ")");
  }
  const tinygltf::BufferView& view = model_.bufferViews[static_cast<size_t>(index)];
  const auto meshopt = view.extensions.find("EXT_meshopt_compression");
  if (meshopt != view.extensions.end()) return decode_meshopt(index, meshopt->second);
  const std::string name = "bufferView " + num(index);
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model_.buffers.size()) {
    return parse_error(name + " refers to buffer " + num(view.buffer) + " of " +
                       str(model_.buffers.size()));
  }
  const std::vector<unsigned char>& buffer = model_.buffers[static_cast<size_t>(view.buffer)].data;
  if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset) {
    return parse_error(name + " (bytes " + str(view.byteOffset) + " + " + str(view.byteLength) +
                       ") runs past the " + str(buffer.size()) + " bytes of buffer " +
                       num(view.buffer));
  }
  return Bytes{buffer.data() + view.byteOffset, view.byteLength, view.byteStride};
}

// EXT_meshopt_compression: the view's bytes are `count` elements of `byteStride` bytes that
// meshoptimizer decodes from [byteOffset, byteOffset + byteLength) of `buffer`, then filters.
Result<BufferViews::Bytes> BufferViews::decode_meshopt(int index, const tinygltf::Value& ext) {
  const std::string name = "bufferView " + num(index) + " (EXT_meshopt_compression)";
  const auto cached = decoded_.find(index);
  const size_t own_stride = model_.bufferViews[static_cast<size_t>(index)].byteStride;
  if (cached != decoded_.end())
    return Bytes{cached->second.data(), cached->second.size(), own_stride};
  const int buffer = int_member(ext, "buffer", -1);
  const int offset = int_member(ext, "byteOffset", 0), length = int_member(ext, "byteLength", -1);
  const int stride = int_member(ext, "byteStride", 0), count = int_member(ext, "count", -1);
  if (buffer < 0 || static_cast<size_t>(buffer) >= model_.buffers.size() || offset < 0 ||
      length < 0 || stride <= 0 || count < 0) {
    return parse_error(name + " lacks a valid buffer, byteLength, byteStride or count");
  }
  const std::vector<unsigned char>& data = model_.buffers[static_cast<size_t>(buffer)].data;
  const auto begin = static_cast<size_t>(offset), size = static_cast<size_t>(length);
  if (begin > data.size() || size > data.size() - begin) {
    return parse_error(name + " (bytes " + str(begin) + " + " + str(size) + ") runs past the " +
                       str(data.size()) + " bytes of buffer " + num(buffer));
  }
  // meshoptimizer's codecs shrink data at most about 64 times (two header bits per 16 bytes of
  // zeros): a claim beyond 256 times the stream is refused before allocating.
  const auto n = static_cast<size_t>(count), element = static_cast<size_t>(stride);
  if (n * element > 256 * (size + 16)) {
    return parse_error(name + " claims " + str(n) + " elements of " + str(element) +
                       " bytes from " + str(size) + " compressed bytes");
  }
  std::vector<unsigned char> out(n * element);
  const std::string mode = string_member(ext, "mode", "ATTRIBUTES");
  const std::string filter = string_member(ext, "filter", "NONE");
  int rc = -1;
  if (mode == "ATTRIBUTES") {
    rc = meshopt_decodeVertexBuffer(out.data(), n, element, data.data() + begin, size);
  } else if (mode == "TRIANGLES" && (element == 2 || element == 4)) {
    rc = meshopt_decodeIndexBuffer(out.data(), n, element, data.data() + begin, size);
  } else if (mode == "INDICES" && (element == 2 || element == 4)) {
    rc = meshopt_decodeIndexSequence(out.data(), n, element, data.data() + begin, size);
  } else {
    return unsupported(name + " has mode '" + mode + "' with byteStride " + str(element));
  }
  if (rc != 0) return parse_error(name + ": meshoptimizer cannot decode it (" + num(rc) + ")");
  if (filter == "OCTAHEDRAL" && (element == 4 || element == 8)) {
    meshopt_decodeFilterOct(out.data(), n, element);
  } else if (filter == "QUATERNION" && element == 8) {
    meshopt_decodeFilterQuat(out.data(), n, element);
  } else if (filter == "EXPONENTIAL" && element % 4 == 0) {
    meshopt_decodeFilterExp(out.data(), n, element);
  } else if (filter != "NONE") {
    return unsupported(name + " has filter '" + filter + "' with byteStride " + str(element));
  }
  const std::vector<unsigned char>& kept = decoded_[index] = std::move(out);
  return Bytes{kept.data(), kept.size(), own_stride};
}

Result<std::vector<double>> read_accessor(const tinygltf::Model& model, BufferViews& views,
                                          int index, int components, const std::string& what) {
  const std::string name = what + " accessor " + num(index);
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    return parse_error(name + " does not exist (the file has " + str(model.accessors.size()) + ")");
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
  if (component_size(a.componentType) == 0) {
    return unsupported(name + " has component type " + num(a.componentType));
  }
  if (a.count == 0) return parse_error(name + " has no elements");
  std::vector<double> values;
  if (a.bufferView >= 0) {
    Result<BufferViews::Bytes> bytes = views.get(a.bufferView);
    if (!bytes) return bytes.status().with_context(name);
    const size_t element = component_size(a.componentType) * static_cast<size_t>(components);
    const size_t stride = bytes->stride != 0 ? bytes->stride : element;
    SWW_RETURN_IF_ERROR(read_elements(*bytes, a.byteOffset, a.count, stride, a.componentType,
                                      a.normalized, components, name, values));
  } else {
    // Zeros (3.6.2.3), which only sparse substitution makes worth storing: bounded by the file.
    if (a.count > total_buffer_bytes(model)) {
      return parse_error(name + " claims " + str(a.count) +
                         " elements without a bufferView, more than the file's " +
                         str(total_buffer_bytes(model)) + " buffer bytes");
    }
    values.assign(a.count * static_cast<size_t>(components), 0.0);
  }
  if (a.sparse.isSparse) SWW_RETURN_IF_ERROR(apply_sparse(a, views, components, name, values));
  return values;
}

}  // namespace sww::gltf
