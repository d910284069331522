#include "gltf_accessor.h"

#include <algorithm>
#include <cstring>

namespace shardkit::io::detail {
namespace {

template <class T>
T load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // glTF is little endian, as is every target here
  return v;
}

double component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return load<double>(p);
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return normalized ? std::max(load<std::int8_t>(p) / 127.0, -1.0) : load<std::int8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? load<std::uint8_t>(p) / 255.0 : load<std::uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return normalized ? std::max(load<std::int16_t>(p) / 32767.0, -1.0) : load<std::int16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return normalized ? load<std::uint16_t>(p) / 65535.0 : load<std::uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_INT: return load<std::int32_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load<std::uint32_t>(p);
  }
  return 0;
}

// Where `count` elements of `element_size` bytes start in a buffer view, checked
// against the view's bytes before anyone allocates for them: a count is only as
// good as the bytes behind it. The arithmetic cannot overflow.
bool locate(const tinygltf::Model& model, int view_index, std::size_t offset, std::size_t count,
            std::size_t element_size, std::size_t stride, const unsigned char*& data,
            std::size_t& step, std::string& error) {
  if (view_index < 0 || std::size_t(view_index) >= model.bufferViews.size()) {
    error = "bufferView " + std::to_string(view_index) + " does not exist";
    return false;
  }
  const tinygltf::BufferView& view = model.bufferViews[view_index];
  if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size()) {
    error = "buffer " + std::to_string(view.buffer) + " does not exist";
    return false;
  }
  const std::vector<unsigned char>& buffer = model.buffers[view.buffer].data;
  step = stride ? stride : element_size;
  if (step < element_size || view.byteLength > buffer.size() ||
      view.byteOffset > buffer.size() - view.byteLength) {
    error = "bufferView " + std::to_string(view_index) + " runs past the end of its buffer";
    return false;
  }
  const std::size_t room = view.byteLength;
  const bool fits = count == 0 || (offset <= room && element_size <= room - offset &&
                                   count - 1 <= (room - offset - element_size) / step);
  if (!fits) {
    error = "claims " + std::to_string(count) + " elements, more than bufferView " +
            std::to_string(view_index) + "'s " + std::to_string(room) + " bytes hold";
    return false;
  }
  data = buffer.data() + view.byteOffset + offset;
  return true;
}

// An accessor without a bufferView is zeros (then sparse values): no bytes back its
// count, so it may claim no more elements than the file's buffers hold bytes.
bool zero_count_fits(const tinygltf::Model& model, std::size_t count, std::string& error) {
  std::size_t bytes = 0;
  for (const tinygltf::Buffer& b : model.buffers) bytes += b.data.size();
  if (count <= bytes) return true;
  error = "claims " + std::to_string(count) + " elements without a bufferView, more than the " +
          std::to_string(bytes) + " buffer bytes";
  return false;
}

bool apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& a, int components,
                  std::size_t size, std::vector<double>& out, std::string& error) {
  std::size_t n = std::size_t(std::max(a.sparse.count, 0));
  const unsigned char* indices = nullptr;
  const unsigned char* values = nullptr;
  std::size_t index_step = 0, value_step = 0;
  int index_size = tinygltf::GetComponentSizeInBytes(a.sparse.indices.componentType);
  if (index_size <= 0 ||
      !locate(model, a.sparse.indices.bufferView, std::size_t(a.sparse.indices.byteOffset), n,
              std::size_t(index_size), 0, indices, index_step, error) ||
      !locate(model, a.sparse.values.bufferView, std::size_t(a.sparse.values.byteOffset), n,
              size * components, 0, values, value_step, error)) {
    if (error.empty()) error = "bad sparse index type";
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    double at = component(indices + i * index_step, a.sparse.indices.componentType, false);
    if (!(at >= 0 && at < double(a.count))) {
      error = "sparse index out of range";
      return false;
    }
    for (int c = 0; c < components; ++c) {
      out[std::size_t(at) * components + c] =
          component(values + i * value_step + c * size, a.componentType, a.normalized);
    }
  }
  return true;
}

}  // namespace

bool read_accessor(const tinygltf::Model& model, int index, int components,
                   std::vector<double>& out, std::string& error) {
  if (index < 0 || std::size_t(index) >= model.accessors.size()) {
    error = "accessor " + std::to_string(index) + " does not exist";
    return false;
  }
  const tinygltf::Accessor& a = model.accessors[index];
  int size = tinygltf::GetComponentSizeInBytes(a.componentType);
  if (size <= 0 || tinygltf::GetNumComponentsInType(a.type) != components) {
    error = "accessor " + std::to_string(index) + " has the wrong type";
    return false;
  }
  const unsigned char* data = nullptr;
  std::size_t step = 0;
  if (a.bufferView >= 0) {
    std::size_t stride = std::size_t(a.bufferView) < model.bufferViews.size()
                             ? std::size_t(model.bufferViews[a.bufferView].byteStride)
                             : 0;
    if (!locate(model, a.bufferView, a.byteOffset, a.count, std::size_t(size) * components,
                stride, data, step, error)) {
      error = "accessor " + std::to_string(index) + ": " + error;
      return false;
    }
  } else if (!zero_count_fits(model, a.count, error)) {
    error = "accessor " + std::to_string(index) + ": " + error;
    return false;
  }
  out.assign(a.count * components, 0.0);  // only now: the count is backed
  for (std::size_t i = 0; data && i < a.count; ++i) {
    for (int c = 0; c < components; ++c) {
      out[i * components + c] = component(data + i * step + c * size, a.componentType, a.normalized);
    }
  }
  if (a.sparse.isSparse && !apply_sparse(model, a, components, std::size_t(size), out, error)) {
    error = "accessor " + std::to_string(index) + ": " + error;
    return false;
  }
  return true;
}

bool read_indices(const tinygltf::Model& model, int index, std::vector<std::uint32_t>& out,
                  std::string& error) {
  std::vector<double> values;
  if (!read_accessor(model, index, 1, values, error)) return false;
  int type = model.accessors[index].componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    error = "index accessor " + std::to_string(index) + " is not unsigned integer";
    return false;
  }
  out.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = static_cast<std::uint32_t>(values[i]);
  return true;
}

}  // namespace shardkit::io::detail
