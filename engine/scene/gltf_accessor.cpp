// Bounds-checked accessor and buffer view reads; see gltf_accessor.h.
#include "scene/gltf_accessor.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <fmt/format.h>
#include <limits>
#include <type_traits>

namespace ls::gltf {

namespace {

constexpr size_t kMaxByteStride = 252; // glTF's maximum

constexpr int kFloatComponents[] = {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                    TINYGLTF_COMPONENT_TYPE_SHORT,
                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
constexpr int kIndexComponents[] = {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT};

const char* typeName(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
        return "VEC2";
    case TINYGLTF_TYPE_VEC3:
        return "VEC3";
    case TINYGLTF_TYPE_VEC4:
        return "VEC4";
    case TINYGLTF_TYPE_MAT2:
        return "MAT2";
    case TINYGLTF_TYPE_MAT3:
        return "MAT3";
    case TINYGLTF_TYPE_MAT4:
        return "MAT4";
    default:
        return "unknown";
    }
}

template <class T> T load(const uint8_t* p) {
    T value;
    std::memcpy(&value, p, sizeof value);
    return value;
}

// glTF's conversion of a (possibly normalized) integer component to float.
template <class T> float toFloat(const uint8_t* p, bool normalized) {
    const T value = load<T>(p);
    if (!normalized) {
        return static_cast<float>(value);
    }
    return std::max(static_cast<float>(value) / std::numeric_limits<T>::max(), -1.0f);
}

// An accessor whose every element has been checked to lie inside its buffer.
struct View {
    const uint8_t* data = nullptr;
    size_t count = 0;
    size_t stride = 0;
    size_t componentSize = 0;
    int componentType = 0;
    bool normalized = false;

    const uint8_t* element(size_t i) const { return data + i * stride; }

    float component(size_t i, int c) const {
        const uint8_t* p = element(i) + c * componentSize;
        switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return load<float>(p);
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return toFloat<int8_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return toFloat<uint8_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return toFloat<int16_t>(p, normalized);
        default:
            return toFloat<uint16_t>(p, normalized);
        }
    }

    uint32_t index(size_t i) const {
        switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return load<uint8_t>(element(i));
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return load<uint16_t>(element(i));
        default:
            return load<uint32_t>(element(i));
        }
    }
};

View viewAccessor(const tinygltf::Model& model, int index, int type,
                  std::span<const int> componentTypes, std::string_view attribute,
                  const Diagnostics& diag, std::string_view where) {
    if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
        diag.fail(fmt::format("{} refers to accessor {}, which does not exist", attribute, index),
                  where);
    }
    const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
    const std::string at =
        fmt::format("{} ({}), {}", describe("accessor", static_cast<size_t>(index), accessor.name),
                    attribute, where);
    if (accessor.sparse.isSparse) {
        diag.fail("sparse accessors are not supported", at);
    }
    if (accessor.type != type) {
        diag.fail(
            fmt::format("type {} where {} is needed", typeName(accessor.type), typeName(type)), at);
    }
    if (std::find(componentTypes.begin(), componentTypes.end(), accessor.componentType) ==
        componentTypes.end()) {
        diag.fail(fmt::format("component type {} is not allowed here", accessor.componentType), at);
    }
    if (accessor.count > kMaxAccessorCount) {
        diag.fail(fmt::format("{} elements, more than the limit of {}", accessor.count,
                              kMaxAccessorCount),
                  at);
    }
    if (accessor.bufferView < 0) {
        diag.fail("no bufferView (zero-filled accessors are not supported)", at);
    }
    const std::span<const uint8_t> bytes = bufferViewBytes(model, accessor.bufferView, diag, at);
    const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(accessor.bufferView)];

    View out;
    out.count = accessor.count;
    out.componentType = accessor.componentType;
    out.normalized = accessor.normalized;
    out.componentSize = static_cast<size_t>(
        tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(accessor.componentType)));
    const size_t elementSize =
        out.componentSize *
        static_cast<size_t>(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(type)));
    out.stride = view.byteStride == 0 ? elementSize : view.byteStride;
    if (out.stride < elementSize || out.stride > kMaxByteStride) {
        diag.fail(fmt::format("byteStride {} of bufferView {} does not fit elements of {} bytes",
                              view.byteStride, accessor.bufferView, elementSize),
                  at);
    }
    if (out.count == 0) {
        return out;
    }
    const uint64_t span = (out.count - 1) * uint64_t{out.stride} + elementSize;
    if (accessor.byteOffset > bytes.size() || span > bytes.size() - accessor.byteOffset) {
        diag.fail(fmt::format("{} elements from byteOffset {} need {} bytes, but bufferView {} "
                              "has only {}",
                              out.count, accessor.byteOffset, span, accessor.bufferView,
                              bytes.size()),
                  at);
    }
    out.data = bytes.data() + accessor.byteOffset;
    return out;
}

template <class T> T vectorAt(const View& view, size_t i) {
    if constexpr (std::is_same_v<T, std::array<float, 4>>) {
        return {view.component(i, 0), view.component(i, 1), view.component(i, 2),
                view.component(i, 3)};
    } else if constexpr (std::is_same_v<T, Vec3>) {
        return {view.component(i, 0), view.component(i, 1), view.component(i, 2)};
    } else {
        return {view.component(i, 0), view.component(i, 1)};
    }
}

template <class T>
std::vector<T> readVectors(const tinygltf::Model& model, int accessor, int type,
                           std::string_view attribute, const Diagnostics& diag,
                           std::string_view where) {
    const View view = viewAccessor(model, accessor, type, kFloatComponents, attribute, diag, where);
    std::vector<T> out(view.count);
    for (size_t i = 0; i < view.count; ++i) {
        out[i] = vectorAt<T>(view, i);
    }
    return out;
}

} // namespace

std::span<const uint8_t> bufferViewBytes(const tinygltf::Model& model, int view,
                                         const Diagnostics& diag, std::string_view where) {
    if (view < 0 || static_cast<size_t>(view) >= model.bufferViews.size()) {
        diag.fail(fmt::format("bufferView {} does not exist", view), where);
    }
    const tinygltf::BufferView& bufferView = model.bufferViews[static_cast<size_t>(view)];
    if (bufferView.buffer < 0 || static_cast<size_t>(bufferView.buffer) >= model.buffers.size()) {
        diag.fail(fmt::format("bufferView {} refers to buffer {}, which does not exist", view,
                              bufferView.buffer),
                  where);
    }
    const std::vector<unsigned char>& data =
        model.buffers[static_cast<size_t>(bufferView.buffer)].data;
    if (bufferView.byteOffset > data.size() ||
        bufferView.byteLength > data.size() - bufferView.byteOffset) {
        diag.fail(fmt::format("bufferView {} (byteOffset {}, byteLength {}) lies outside buffer "
                              "{} of {} bytes",
                              view, bufferView.byteOffset, bufferView.byteLength, bufferView.buffer,
                              data.size()),
                  where);
    }
    return {data.data() + bufferView.byteOffset, bufferView.byteLength};
}

std::vector<Vec3> readVec3Accessor(const tinygltf::Model& model, int accessor,
                                   std::string_view attribute, const Diagnostics& diag,
                                   std::string_view where) {
    return readVectors<Vec3>(model, accessor, TINYGLTF_TYPE_VEC3, attribute, diag, where);
}

std::vector<Vec2> readVec2Accessor(const tinygltf::Model& model, int accessor,
                                   std::string_view attribute, const Diagnostics& diag,
                                   std::string_view where) {
    return readVectors<Vec2>(model, accessor, TINYGLTF_TYPE_VEC2, attribute, diag, where);
}

std::vector<std::array<float, 4>> readVec4Accessor(const tinygltf::Model& model, int accessor,
                                                   std::string_view attribute,
                                                   const Diagnostics& diag,
                                                   std::string_view where) {
    return readVectors<std::array<float, 4>>(model, accessor, TINYGLTF_TYPE_VEC4, attribute, diag,
                                             where);
}

std::vector<uint32_t> readIndexAccessor(const tinygltf::Model& model, int accessor,
                                        const Diagnostics& diag, std::string_view where) {
    const View view = viewAccessor(model, accessor, TINYGLTF_TYPE_SCALAR, kIndexComponents,
                                   "indices", diag, where);
    std::vector<uint32_t> out(view.count);
    for (size_t i = 0; i < view.count; ++i) {
        out[i] = view.index(i);
    }
    return out;
}

} // namespace ls::gltf
