// OpenImageIO-backed image output; see image_io.h.
#include "image/image_io.h"

#include "core/units.h"
#include "image/display_mapping.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <stdexcept>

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

void writeImage(const std::string& path, const Image& image, const ToneMap& toneMap,
                const ImageMetadata& metadata) {
    const std::string ext = lowerExtension(path);
    const bool linear = ext == "exr" || ext == "hdr";
    OIIO::ImageSpec spec(image.width, image.height, 3,
                         linear ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    for (const auto& [key, value] : metadata) {
        spec.attribute(key, value);
    }
    const std::vector<float> pixels = linear ? image.data : displayEncode(image.data, toneMap);
    if (linear) {
        spec.attribute("lightscope:units", "W/(m^2 sr), linear Rec.709 RGB radiance");
        spec.attribute("oiio:ColorSpace", "Linear");
    } else {
        spec.attribute("lightscope:exposure_ev", toneMap.exposure);
        spec.attribute("oiio:ColorSpace", "sRGB");
    }
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        throw std::runtime_error(path + ": cannot write this image format (" + OIIO::geterror() +
                                 ")");
    }
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) ||
        !out->close()) {
        throw std::runtime_error(path + ": " + out->geterror());
    }
}

Image readImage(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        throw std::runtime_error(path + ": " + OIIO::geterror());
    }
    const OIIO::ImageSpec& spec = in->spec();
    Image image(spec.width, spec.height);
    std::vector<float> all(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data())) {
        throw std::runtime_error(path + ": " + in->geterror());
    }
    for (size_t i = 0; i < size_t(spec.width) * size_t(spec.height); ++i) {
        for (int c = 0; c < 3; ++c) {
            image.data[3 * i + size_t(c)] =
                all[i * size_t(spec.nchannels) + size_t(std::min(c, spec.nchannels - 1))];
        }
    }
    return image;
}

} // namespace ls
