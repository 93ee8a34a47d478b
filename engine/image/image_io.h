// Writing images: OpenEXR (linear, half or float, with metadata) and PNG (tone-mapped sRGB).
#pragma once

#include "image/image.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ls {

using ImageMetadata = std::vector<std::pair<std::string, std::string>>;

// Display mapping for 8-bit output: the radiometric radiance is converted to photometric units
// (x kLumensPerWatt, so values are in cd/m^2), scaled by 2^exposure, clamped to [0, 1] and
// sRGB-encoded. exposure = 0 maps 1 cd/m^2 to white.
struct ToneMap {
    float exposure = 0.0f; // EV
};

// Exposure (EV) that maps the 99th percentile of pixel luminance to 0.9 of white.
float automaticExposure(const Image& image);

// Writes by extension: .exr (linear radiance, W/(m^2 sr), float) or .png/.jpg (tone-mapped).
// Throws std::runtime_error naming the file on failure.
void writeImage(const std::string& path, const Image& image, const ToneMap& toneMap,
                const ImageMetadata& metadata = {});

// An image whose header gives more pixels than a reader allows (or none); what() says how many.
class ImageTooLarge : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Reads an image written by writeImage (any format OpenImageIO reads) as linear RGB floats.
// Throws ImageTooLarge, from the file's header, for more than maxPixels pixels, and
// std::runtime_error naming the file when it cannot be read.
Image readImage(const std::string& path, uint64_t maxPixels = UINT64_MAX);

} // namespace ls
