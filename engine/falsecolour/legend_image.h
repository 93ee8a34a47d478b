// The legend as an image to read on its own: the colour bar with its ticks (renderLegend), each
// tick's value written at it and a caption naming the quantity and its unit, drawn with
// OpenImageIO's text rendering (the image module) in a font from Debian's fonts-dejavu-core; and
// a false-colour image with that legend composited beside it, as Radiance's falsecolor does.
#pragma once

#include "falsecolour/false_colour.h"

#include <string>

namespace ls {

inline constexpr const char* kLegendFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Rows of the horizontal labelled legend: the bar (ticks in its last quarter), the values, the
// caption. Total height kLegendHeight.
inline constexpr int kLegendBarRows = 40;
inline constexpr int kLegendValueBaseline = 58; // values: 14 px text
inline constexpr int kLegendCaptionBaseline = 86;
inline constexpr int kLegendHeight = 96;
// Width of the vertical legend drawn beside an image, and the least image height it fits.
inline constexpr int kBesideLegendWidth = 120;
inline constexpr int kBesideLegendMinHeight = 64;

// width x kLegendHeight: the bar (low end left) over the values at its ticks and the caption
// (e.g. "illuminance (lx)"). Throws std::runtime_error if the font is missing.
Image labelledLegend(const Legend& legend, const std::string& caption, int width);

// `image` with a vertical legend kBesideLegendWidth wide to its right: the caption on top, the
// bar (low end at the bottom) and the value of each tick beside it. Throws std::runtime_error if
// the font is missing or the image is lower than kBesideLegendMinHeight.
Image withLegendBeside(const Image& image, const Legend& legend, const std::string& caption);

// A tick's label without the unit ("200 lx" -> "200").
std::string tickValueText(const LegendMark& tick, const std::string& unit);

} // namespace ls
