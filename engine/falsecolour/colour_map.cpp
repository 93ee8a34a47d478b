// Colour-map definitions (see colour_map.h for each map's source) and their names.
#include "falsecolour/colour_map.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ls {
namespace {

constexpr std::array kMaps = {ColourMapId::Rainbow, ColourMapId::HeatedBody, ColourMapId::Locs,
                              ColourMapId::Hue,     ColourMapId::Viridis,    ColourMapId::Turbo};

Rgb linearFromSrgb(Rgb encoded) {
    return {srgbToLinear(encoded.x), srgbToLinear(encoded.y), srgbToLinear(encoded.z)};
}

float saturate(float x) {
    return std::clamp(x, 0.0f, 1.0f);
}

// Fully saturated, full-value HSV colour (sRGB encoded) of a hue in degrees, [0, 360).
Rgb hueToSrgb(float degrees) {
    const float h = degrees / 60.0f;
    return {saturate(std::abs(h - 3.0f) - 1.0f), saturate(2.0f - std::abs(h - 2.0f)),
            saturate(2.0f - std::abs(h - 4.0f))};
}

Rgb heatedBodySrgb(float t) {
    const float s = 3.0f * t;
    return {saturate(s), saturate(s - 1.0f), saturate(s - 2.0f)};
}

// Black - red - yellow - white in linear RGB with CIE L* = 100 t.
Rgb locsLinear(float t) {
    constexpr float kappa = 24389.0f / 27.0f;
    const float lightness = 100.0f * t;
    const float y =
        lightness > 8.0f ? std::pow((lightness + 16.0f) / 116.0f, 3.0f) : lightness / kappa;
    constexpr Rgb w{0.2126f, 0.7152f, 0.0722f}; // Rec. 709 luminance weights (core/vec.h)
    if (y <= w.x)
        return {y / w.x, 0.0f, 0.0f};
    if (y <= w.x + w.y)
        return {1.0f, (y - w.x) / w.y, 0.0f};
    return {1.0f, 1.0f, saturate((y - w.x - w.y) / w.z)};
}

Rgb polynomial(std::span<const Rgb> coefficients, float t) {
    Rgb c{};
    for (size_t i = coefficients.size(); i-- > 0;)
        c = c * t + coefficients[i];
    return {saturate(c.x), saturate(c.y), saturate(c.z)};
}

// Matt Zucker's fit of matplotlib's viridis (sRGB), lowest degree first.
constexpr std::array<Rgb, 7> kViridis = {{
    {0.2777273272234177f, 0.005407344544966578f, 0.3340998053353061f},
    {0.1050930431085774f, 1.404613529898575f, 1.384590162594685f},
    {-0.3308618287255563f, 0.214847559468213f, 0.09509516302823659f},
    {-4.634230498983486f, -5.799100973351585f, -19.33244095627987f},
    {6.228269936347081f, 14.17993336680509f, 56.69055260068105f},
    {4.776384997670288f, -13.74514537774601f, -65.35303263337234f},
    {-5.435455855934631f, 4.645852612178535f, 26.3124352495832f},
}};

// Ruofei Du's fit of Anton Mikhailov's turbo (sRGB), lowest degree first.
constexpr std::array<Rgb, 6> kTurbo = {{
    {0.13572138f, 0.09140261f, 0.10667330f},
    {4.61539260f, 2.19418839f, 12.64194608f},
    {-42.66032258f, 4.84296658f, -60.58204836f},
    {132.13108234f, -14.18503333f, 110.36276771f},
    {-152.94239396f, 4.27729857f, -89.90310912f},
    {59.28637943f, 2.82956604f, 27.34824973f},
}};

} // namespace

std::span<const ColourMapId> allColourMaps() {
    return kMaps;
}

float srgbToLinear(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

Rgb noDataColour() {
    return linearFromSrgb({0.5f, 0.5f, 0.5f});
}

Rgb sampleColourMap(ColourMapId map, float t) {
    if (std::isnan(t))
        return noDataColour();
    t = saturate(t);
    switch (map) {
    case ColourMapId::Rainbow:
        return linearFromSrgb(hueToSrgb(240.0f * (1.0f - t)));
    case ColourMapId::HeatedBody:
        return linearFromSrgb(heatedBodySrgb(t));
    case ColourMapId::Locs:
        return locsLinear(t);
    case ColourMapId::Hue:
        return linearFromSrgb(hueToSrgb(300.0f * t));
    case ColourMapId::Viridis:
        return linearFromSrgb(polynomial(kViridis, t));
    case ColourMapId::Turbo:
        return linearFromSrgb(polynomial(kTurbo, t));
    }
    throw std::invalid_argument("unknown colour map id");
}

std::string_view colourMapName(ColourMapId map) {
    switch (map) {
    case ColourMapId::Rainbow:
        return "rainbow";
    case ColourMapId::HeatedBody:
        return "heated-body";
    case ColourMapId::Locs:
        return "locs";
    case ColourMapId::Hue:
        return "hue";
    case ColourMapId::Viridis:
        return "viridis";
    case ColourMapId::Turbo:
        return "turbo";
    }
    throw std::invalid_argument("unknown colour map id");
}

ColourMapId parseColourMap(std::string_view name) {
    std::string valid;
    for (const ColourMapId map : kMaps) {
        if (colourMapName(map) == name)
            return map;
        valid.append(valid.empty() ? "" : ", ").append(colourMapName(map));
    }
    throw std::invalid_argument("unknown colour map '" + std::string(name) + "' (valid: " + valid +
                                ")");
}

} // namespace ls
