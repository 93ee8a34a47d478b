// Texture decoding; see gltf_image.h.
#include "scene/gltf_image.h"

#include "scene/gltf_accessor.h"

#include <array>
#include <climits>
#include <cmath>
#include <cstring>
#include <fmt/format.h>

namespace ls::gltf {

namespace {

struct ImageSize {
    uint32_t width = 0;
    uint32_t height = 0;
};

uint32_t bigEndian(std::span<const uint8_t> bytes, size_t offset, size_t count) {
    uint32_t value = 0;
    for (size_t i = 0; i < count; ++i) {
        value = value << 8 | bytes[offset + i];
    }
    return value;
}

// Width and height from a PNG (IHDR) or JPEG (start-of-frame segment) header; nothing for other
// formats or a broken header.
std::optional<ImageSize> headerSize(std::span<const uint8_t> bytes) {
    static constexpr uint8_t kPng[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    if (bytes.size() >= 24 && std::memcmp(bytes.data(), kPng, 8) == 0 &&
        std::memcmp(bytes.data() + 12, "IHDR", 4) == 0) {
        return ImageSize{bigEndian(bytes, 16, 4), bigEndian(bytes, 20, 4)};
    }
    if (bytes.size() < 2 || bytes[0] != 0xFF || bytes[1] != 0xD8) {
        return std::nullopt;
    }
    size_t pos = 2;
    while (pos + 4 <= bytes.size() && bytes[pos] == 0xFF) {
        const uint8_t marker = bytes[pos + 1];
        if (marker == 0xFF) { // fill byte
            ++pos;
            continue;
        }
        const bool startOfFrame =
            marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (startOfFrame) {
            if (pos + 9 > bytes.size()) {
                return std::nullopt;
            }
            return ImageSize{bigEndian(bytes, pos + 7, 2), bigEndian(bytes, pos + 5, 2)};
        }
        pos += 2 + bigEndian(bytes, pos + 2, 2);
    }
    return std::nullopt;
}

float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

TextureWrap wrapMode(int mode, const Diagnostics& diag, std::string_view where) {
    switch (mode) {
    case TINYGLTF_TEXTURE_WRAP_REPEAT:
        return TextureWrap::Repeat;
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
        return TextureWrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
        return TextureWrap::MirroredRepeat;
    default:
        diag.warn(fmt::format("unknown wrap mode {}; REPEAT used", mode), where);
        return TextureWrap::Repeat;
    }
}

// Decodes `encoded` into `texture` (RGBA floats); false (with a warning) when it cannot.
bool decodeImage(std::span<const uint8_t> encoded, Texture& texture, const Diagnostics& diag,
                 std::string_view where) {
    const std::optional<ImageSize> size = headerSize(encoded);
    if (!size) {
        diag.warn("image is not PNG or JPEG (or its header is broken); texture ignored", where);
        return false;
    }
    if (size->width == 0 || size->height == 0 || size->width > kMaxImageSide ||
        size->height > kMaxImageSide || uint64_t{size->width} * size->height > kMaxImageTexels) {
        diag.warn(
            fmt::format("image of {}x{} texels is empty or exceeds the limits ({} per side, {} "
                        "texels); texture ignored",
                        size->width, size->height, kMaxImageSide, kMaxImageTexels),
            where);
        return false;
    }
    tinygltf::Image image;
    std::string err;
    std::string warn;
    const bool decoded =
        encoded.size() <= INT_MAX &&
        tinygltf::LoadImageData(&image, 0, &err, &warn, static_cast<int>(size->width),
                                static_cast<int>(size->height), encoded.data(),
                                static_cast<int>(encoded.size()), nullptr);
    const size_t texels = size_t{size->width} * size->height;
    const size_t bytesPerChannel = image.bits == 16 ? 2 : 1;
    // LoadImageData expands every image to 4 channels of 8 or 16 bits.
    if (!decoded || image.component != 4 || (image.bits != 8 && image.bits != 16) ||
        image.image.size() != texels * 4 * bytesPerChannel) {
        diag.warn("image could not be decoded; texture ignored", where);
        return false;
    }
    texture.width = static_cast<int>(size->width);
    texture.height = static_cast<int>(size->height);
    texture.rgba.resize(texels * 4);
    std::array<float, 256> byteToFloat{};
    for (size_t v = 0; v < byteToFloat.size(); ++v) {
        byteToFloat[v] = static_cast<float>(v) / 255.0f;
    }
    for (size_t i = 0; i < texture.rgba.size(); ++i) {
        float value = 0;
        if (bytesPerChannel == 1) {
            value = byteToFloat[image.image[i]];
        } else {
            uint16_t raw = 0;
            std::memcpy(&raw, image.image.data() + 2 * i, 2);
            value = raw / 65535.0f;
        }
        const bool colour = i % 4 != 3;
        texture.rgba[i] = texture.srgb && colour ? srgbToLinear(value) : value;
    }
    return true;
}

} // namespace

std::optional<Texture> decodeTexture(const tinygltf::Model& model, int texture, bool srgb,
                                     const Diagnostics& diag, std::string_view where) {
    if (texture < 0 || static_cast<size_t>(texture) >= model.textures.size()) {
        diag.fail(fmt::format("texture {} does not exist", texture), where);
    }
    const tinygltf::Texture& gltfTexture = model.textures[static_cast<size_t>(texture)];
    const std::string at = fmt::format(
        "{}, {}", describe("texture", static_cast<size_t>(texture), gltfTexture.name), where);
    if (gltfTexture.sampler >= 0 &&
        static_cast<size_t>(gltfTexture.sampler) >= model.samplers.size()) {
        diag.fail(fmt::format("sampler {} does not exist", gltfTexture.sampler), at);
    }
    if (gltfTexture.source < 0) {
        diag.warn("texture without a PNG or JPEG source; ignored", at);
        return std::nullopt;
    }
    if (static_cast<size_t>(gltfTexture.source) >= model.images.size()) {
        diag.fail(fmt::format("image {} does not exist", gltfTexture.source), at);
    }
    const tinygltf::Image& image = model.images[static_cast<size_t>(gltfTexture.source)];
    const std::string imageAt = fmt::format(
        "{}, {}", describe("image", static_cast<size_t>(gltfTexture.source), image.name), at);
    const std::span<const uint8_t> encoded =
        image.bufferView >= 0 ? bufferViewBytes(model, image.bufferView, diag, imageAt)
                              : std::span<const uint8_t>(image.image);
    if (encoded.empty()) {
        diag.warn(fmt::format("image '{}' could not be loaded; texture ignored", image.uri),
                  imageAt);
        return std::nullopt;
    }

    Texture out;
    out.name = !gltfTexture.name.empty() ? gltfTexture.name
               : !image.name.empty()     ? image.name
                                         : fmt::format("texture {}", texture);
    out.srgb = srgb;
    if (gltfTexture.sampler >= 0) {
        const tinygltf::Sampler& sampler = model.samplers[static_cast<size_t>(gltfTexture.sampler)];
        out.wrapS = wrapMode(sampler.wrapS, diag, at);
        out.wrapT = wrapMode(sampler.wrapT, diag, at);
    }
    if (!decodeImage(encoded, out, diag, imageAt)) {
        return std::nullopt;
    }
    return out;
}

} // namespace ls::gltf
