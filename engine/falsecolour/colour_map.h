// Colour maps for false colour: the paper's four (rainbow, heated body, Levkowitz's linear optimal
// colour scale, hue) plus viridis and turbo, sampled as linear RGB, and their names for parsing.
#pragma once

#include "core/vec.h"

#include <span>
#include <string_view>

namespace ls {

enum class ColourMapId { Rainbow, HeatedBody, Locs, Hue, Viridis, Turbo };

// Every map, in declaration order (for listing and iteration).
std::span<const ColourMapId> allColourMaps();

// The colour of pixels without data (NaN scalars): a neutral mid grey (sRGB 0.5), which none of
// the maps contains.
Rgb noDataColour();

// The map's colour at t in [0, 1] (clamped; NaN gives noDataColour()) as linear RGB in [0, 1],
// ready for writeImage (which sRGB-encodes PNGs). The maps are defined as follows:
//   rainbow     HSV hue 240° (blue) down to 0° (red), full saturation and value, sRGB;
//   heatedBody  black - red - yellow - white, one sRGB channel ramping per third;
//   locs        a reconstruction of Levkowitz & Herman's linear optimal colour scale: the path
//               black - red - yellow - white through the linear RGB cube, parametrised so that
//               CIE L* rises linearly from 0 to 100 (the published table is not reproduced);
//   hue         HSV hue 0° (red) up to 300° (magenta), full saturation and value, sRGB;
//   viridis     matplotlib's viridis, Matt Zucker's degree-6 polynomial fit (sRGB, within
//               about 0.015 of the published table);
//   turbo       Google's turbo, Ruofei Du's published degree-5 polynomial fit (sRGB, clamped;
//               within about 0.13 of the published table at the ends, closer inside).
Rgb sampleColourMap(ColourMapId map, float t);

// Lower-case name used on command lines and in legends: "rainbow", "heated-body", "locs", "hue",
// "viridis", "turbo".
std::string_view colourMapName(ColourMapId map);

// The map with that name; throws std::invalid_argument listing the valid names otherwise.
ColourMapId parseColourMap(std::string_view name);

// sRGB transfer function: encoded value in [0, 1] to linear.
float srgbToLinear(float encoded);

} // namespace ls
