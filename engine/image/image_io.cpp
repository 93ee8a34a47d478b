// Image files through the OpenImageIO module, loaded on first use; see image_io.h.
#include "image/image_io.h"

#include "core/loadable_module.h"
#include "core/units.h"
#include "image/display_mapping.h"
#include "image/image_files_module.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ls {

namespace {

std::string lowerExtension(const std::string& path) {
    const auto dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

float srgbEncode(float linear) {
    linear = std::clamp(linear, 0.0f, 1.0f);
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

} // namespace

std::vector<float> displayEncode(std::span<const float> linear, const ToneMap& toneMap) {
    const float scale = kLumensPerWatt * std::exp2(toneMap.exposure);
    std::vector<float> out(linear.size());
    for (size_t i = 0; i < linear.size(); ++i) {
        out[i] = srgbEncode(linear[i] * scale);
    }
    return out;
}

Image displayEncode(const Image& linear, const ToneMap& toneMap) {
    Image display;
    display.width = linear.width;
    display.height = linear.height;
    display.data = displayEncode(linear.data, toneMap);
    return display;
}

float automaticExposure(const Image& image) {
    std::vector<float> lum;
    lum.reserve(size_t(image.width) * size_t(image.height));
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            lum.push_back(luminance(image.at(x, y)) * kLumensPerWatt);
        }
    }
    if (lum.empty()) {
        return 0;
    }
    const size_t k = std::min(lum.size() - 1, size_t(0.99 * double(lum.size())));
    std::nth_element(lum.begin(), lum.begin() + std::ptrdiff_t(k), lum.end());
    return lum[k] > 0 ? std::log2(0.9f / lum[k]) : 0.0f;
}

const ImageFilesModule& imageFiles() {
    static const ImageFilesModule& module = loadModule<ImageFilesModule>(
        LIGHTSCOPE_IMAGE_FILES_MODULE, kImageFilesEntry, kImageFilesAbi);
    return module;
}

void writeImage(const std::string& path, const Image& image, const ToneMap& toneMap,
                const ImageMetadata& metadata) {
    const std::string ext = lowerExtension(path);
    const bool linear = ext == "exr" || ext == "hdr";
    ImageMetadata attributes = metadata;
    if (linear) {
        attributes.emplace_back("lightscope:units", "W/(m^2 sr), linear Rec.709 RGB radiance");
        attributes.emplace_back("oiio:ColorSpace", "Linear");
        imageFiles().write(path, image, false, attributes);
        return;
    }
    attributes.emplace_back("lightscope:exposure_ev", std::to_string(toneMap.exposure));
    attributes.emplace_back("oiio:ColorSpace", "sRGB");
    imageFiles().write(path, displayEncode(image, toneMap), true, attributes);
}

Image readImage(const std::string& path, uint64_t maxPixels) {
    return imageFiles().read(path, maxPixels);
}

} // namespace ls
