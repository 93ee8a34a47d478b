// The display mapping of 8-bit output, shared by file writing and in-memory encoding: linear
// radiance (W/(m^2 sr)) -> cd/m^2 -> x 2^exposure -> clamped -> sRGB-encoded, as floats in [0, 1].
#pragma once

#include "image/image_io.h"

#include <span>
#include <vector>

namespace ls {

std::vector<float> displayEncode(std::span<const float> linear, const ToneMap& toneMap);
Image displayEncode(const Image& linear, const ToneMap& toneMap); // the same, as an image

} // namespace ls
