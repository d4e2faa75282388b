#include "core/gltf_accessor.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/byte_order.h"

namespace hexcut {
namespace {

// Bytes of one component, 0 for a type glTF 2.0 does not have.
int component_bytes(int component_type) {
  switch (component_type) {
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

// One component; normalised integers map to [0, 1] or [-1, 1] as the glTF spec says.
double component_value(const unsigned char* p, int component_type, bool normalized) {
  const uint64_t bits =
      load_bytes(reinterpret_cast<const char*>(p), component_bytes(component_type), false);
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = static_cast<int8_t>(bits);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? bits / 255.0 : bits;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = static_cast<int16_t>(bits);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return normalized ? bits / 65535.0 : bits;
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return bits_float(static_cast<uint32_t>(bits));
    default:  // unsigned int: never normalised (checked)
      return static_cast<double>(bits);
  }
}

// Where `count` elements of `element_bytes` each start, `stride` apart (0: the view's
// byteStride, or packed), from `offset` in buffer view `view`, all inside view and buffer.
struct Elements {
  const unsigned char* first = nullptr;
  size_t stride = 0;
};

Result<Elements> view_elements(const GltfDocument& doc, int view, uint64_t offset, uint64_t count,
                               uint64_t element_bytes, bool use_view_stride,
                               const std::string& what) {
  const tinygltf::Model& model = doc.model;
  if (view < 0 || static_cast<size_t>(view) >= model.bufferViews.size()) {
    return Status::error(what + ": buffer view " + std::to_string(view) + " does not exist");
  }
  const tinygltf::BufferView& bv = model.bufferViews[view];
  const std::string bv_label = "buffer view " + std::to_string(view);
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size()) {
    return Status::error(bv_label + ": buffer " + std::to_string(bv.buffer) + " does not exist");
  }
  const GltfViewSizes& bv_size = doc.views[view];
  const uint64_t buffer_size = model.buffers[bv.buffer].data.size();
  if (bv_size.byte_length > buffer_size ||
      bv_size.byte_offset > buffer_size - bv_size.byte_length) {
    return Status::error(bv_label + " (" + std::to_string(bv_size.byte_length) + " bytes from " +
                         std::to_string(bv_size.byte_offset) + ") exceeds buffer " +
                         std::to_string(bv.buffer) + " (" + std::to_string(buffer_size) +
                         " bytes)");
  }
  Elements e;
  // A view's stride is at most 252 (checked with the document), an element at most 64 bytes.
  e.stride = static_cast<size_t>(use_view_stride && bv_size.byte_stride != 0 ? bv_size.byte_stride
                                                                             : element_bytes);
  // Inside the buffer (checked), so within what a size_t counts.
  e.first = model.buffers[bv.buffer].data.data() + bv_size.byte_offset +
            std::min(offset, bv_size.byte_length);
  if (count == 0) return e;
  // The last element must end inside the view; written so that nothing can overflow.
  const uint64_t room = bv_size.byte_length;
  if (offset > room || element_bytes > room - offset ||
      (count - 1) > (room - offset - element_bytes) / e.stride) {
    return Status::error(what + ": " + std::to_string(count) + " elements of " +
                         std::to_string(element_bytes) + " bytes from offset " +
                         std::to_string(offset) + " exceed " + bv_label + " (" +
                         std::to_string(room) + " bytes)");
  }
  return e;
}

Status apply_sparse(const GltfDocument& doc, const tinygltf::Accessor& a, uint64_t count,
                    size_t width, const std::string& what, std::vector<double>* values) {
  const auto& sparse = a.sparse;
  if (sparse.count < 1 || static_cast<uint64_t>(sparse.count) > count) {
    return Status::error(what + ": sparse count " + std::to_string(sparse.count) + " outside 1.." +
                         std::to_string(count));
  }
  const size_t n = static_cast<size_t>(sparse.count);
  const int index_type = sparse.indices.componentType;
  if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    return Status::error(what + ": sparse indices are not unsigned integers");
  }
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) {
    return Status::error(what + ": negative sparse byteOffset");
  }
  const int bytes = component_bytes(a.componentType);
  Result<Elements> indices =
      view_elements(doc, sparse.indices.bufferView, sparse.indices.byteOffset, n,
                    component_bytes(index_type), false, what + " sparse indices");
  if (!indices) return indices.status();
  Result<Elements> data = view_elements(doc, sparse.values.bufferView, sparse.values.byteOffset, n,
                                        width * bytes, false, what + " sparse values");
  if (!data) return data.status();
  for (size_t i = 0; i < n; ++i) {
    const double target = component_value(indices->first + i * indices->stride, index_type, false);
    if (target >= static_cast<double>(count)) {
      return Status::error(what + ": sparse index " +
                           std::to_string(static_cast<uint64_t>(target)) + " out of range (" +
                           std::to_string(count) + " elements)");
    }
    const size_t row = static_cast<size_t>(target);
    for (size_t k = 0; k < width; ++k) {
      (*values)[row * width + k] = component_value(data->first + i * data->stride + k * bytes,
                                                   a.componentType, a.normalized);
    }
  }
  return Status();
}

// count x width zeros. A length past what a size_t counts (32 bits in WebAssembly) throws
// std::length_error, as std::vector does for a length it cannot hold, instead of wrapping.
std::vector<double> zeros(uint64_t count, size_t width) {
  std::vector<double> values;
  if (count > values.max_size() / width) throw std::length_error("glTF accessor values");
  values.resize(static_cast<size_t>(count) * width, 0.0);
  return values;
}

}  // namespace

Result<std::vector<double>> read_accessor(const GltfDocument& doc, int index, int type) {
  const tinygltf::Model& model = doc.model;
  const std::string what = "accessor " + std::to_string(index);
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    return Status::error(what + " does not exist");
  }
  const tinygltf::Accessor& a = model.accessors[index];
  const uint64_t count = doc.accessors[index].count;
  if (a.type != type) {
    return Status::error(what + ": type " + std::to_string(a.type) + ", expected " +
                         std::to_string(type));
  }
  const int bytes = component_bytes(a.componentType);
  if (bytes == 0) {
    return Status::error(what + ": unknown componentType " + std::to_string(a.componentType));
  }
  if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                       a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
    return Status::error(what + ": a normalised float or unsigned int is not glTF");
  }
  const size_t width = static_cast<size_t>(tinygltf::GetNumComponentsInType(type));
  const size_t element_bytes = width * bytes;

  Elements e;
  if (a.bufferView >= 0) {
    Result<Elements> view = view_elements(doc, a.bufferView, doc.accessors[index].byte_offset,
                                          count, element_bytes, true, what);
    if (!view) return view.status();
    e = view.value();
  } else {
    // Zeros backed by no data: bounded by the bytes the file holds, so no huge allocation.
    uint64_t held = 0;
    for (const tinygltf::Buffer& b : model.buffers) held += b.data.size();
    if (count > held) {
      return Status::error(what + ": " + std::to_string(count) +
                           " elements with no buffer view, more than the file's " +
                           std::to_string(held) + " buffer bytes");
    }
  }

  std::vector<double> values = zeros(count, width);
  if (e.first) {
    for (size_t i = 0; i < values.size() / width; ++i) {
      for (size_t k = 0; k < width; ++k) {
        values[i * width + k] =
            component_value(e.first + i * e.stride + k * bytes, a.componentType, a.normalized);
      }
    }
  }
  if (a.sparse.isSparse) {
    if (Status s = apply_sparse(doc, a, count, width, what, &values); !s) return s;
  }
  return values;
}

}  // namespace hexcut
