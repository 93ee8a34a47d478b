// False-colour images: a scalar field (luminance, illuminance, ...) through a colour map and a
// scale to an RGB image, with its legend as data (ticks, labels, band edges) and as an image.
#pragma once

#include "falsecolour/colour_map.h"
#include "falsecolour/scale.h"
#include "image/image.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ls {

// writeImage's PNG display mapping multiplies by kLumensPerWatt (core/units.h); this exposure
// (-log2 683) undoes it, so a false-colour image is written to PNG with exactly its map colours.
inline constexpr float kFalseColourPngExposure = -9.41574176829009f;

// How much a contour edge pixel keeps of its colour (linear RGB factor).
inline constexpr float kContourEdgeFactor = 0.25f;

// A value on the legend: where it sits on the colour bar and how it reads.
struct LegendMark {
    float value = 0.0f;
    float position = 0.0f; // scale.normalise(value), 0 at the bar's low end
    std::string label;     // the value and the unit, e.g. "200 lx"
};

struct Legend {
    ColourMapId colourMap = ColourMapId::Viridis;
    std::string colourMapName;
    std::string unit; // e.g. "lx", "cd/m^2"
    FalseColourScale scale;
    // Nice numbers within [min, max]: multiples of a 1-2-5 step (linear); decades, or 1-2-5
    // multiples of decades when fewer than two decades fall in the range, or failing those too
    // linear 1-2-5 steps (log).
    std::vector<LegendMark> ticks;
    // The contour-band boundaries inside the range (scale.contourBands - 1 of them, at positions
    // k / N); empty without bands.
    std::vector<LegendMark> bandEdges;
};

struct FalseColourImage {
    Image image;
    Legend legend;
};

// The scalar a false-colour image shows: illuminance at the visible surface point (lx, from the
// SPPM irradiance image), luminance of the pixel radiance (cd/m^2), or the equal-weight RGB mean
// of the radiance (cd/m^2 on each channel's scale).
enum class FalseColourQuantity : uint8_t { Illuminance, Luminance, RgbMean };

// "illuminance", "luminance", "mean" or "rgb_mean"; throws std::invalid_argument otherwise.
FalseColourQuantity parseFalseColourQuantity(std::string_view name);
const char* unitOf(FalseColourQuantity quantity); // "lx" or "cd/m^2"
// One photometric value per pixel (row-major, top row first) of `source`: the irradiance image
// (W/m^2) for Illuminance, the radiance image (W/(m^2 sr)) otherwise.
std::vector<float> falseColourValues(const Image& source, FalseColourQuantity quantity);

Legend makeLegend(ColourMapId map, const FalseColourScale& scale, std::string_view unit);

// Colours `scalar` (width * height values, row-major, top row first; NaN or infinite = no data)
// through `map` after scale.normalise. With N contour bands each pixel takes the map colour at
// its band's centre, (b + 0.5) / N, and a pixel whose left, right, upper or lower neighbour lies
// in a lower band is multiplied by kContourEdgeFactor: every band boundary becomes a line one
// pixel wide on its upper side. Throws std::invalid_argument on a size mismatch or a bad scale.
FalseColourImage applyFalseColour(std::span<const float> scalar, int width, int height,
                                  ColourMapId map, const FalseColourScale& scale,
                                  std::string_view unit = {});

// The legend as a colour bar of width x height pixels (both >= 8): horizontal (low end left)
// when width >= height, else vertical (low end at the bottom). The bar fills the first 3/4 across
// its axis and is coloured exactly as applyFalseColour colours the values it stands for (bands
// and edges included); the remaining quarter is black with a white one-pixel tick mark at each
// tick, at the pixel nearest its position. Labels are not drawn: they are in the Legend data.
Image renderLegend(const Legend& legend, int width, int height);

} // namespace ls
