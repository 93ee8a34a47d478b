// False-colour output of a render: the per-pixel scalar (luminance in cd/m^2, RGB mean in
// cd/m^2, or illuminance in lx), the colour-mapped image, and its legend as an image and as JSON,
// so every client shows the same palette and numbers as the exported image.
#pragma once

#include "sppm/sppm_renderer.h"

#include <string>

namespace ls::cli {

struct FalseColourOptions {
    std::string scalar; // "" = beauty render; "luminance", "mean" or "illuminance"
    std::string map = "viridis";
    std::string range = "auto"; // "auto" (1st-99th percentile) or "MIN,MAX"
    bool logarithmic = false;
    int bands = 0;               // contour bands (isolux lines), 0 = none
    std::string legend = "file"; // "file": OUTPUT-legend.png only; "beside": also in the image
};

// Writes the false-colour image to `output` (PNG/JPEG: the map colours; EXR: the same colours,
// linear) and the legend to OUTPUT-legend.png (the bar with its values and unit) and
// OUTPUT-legend.json (without the extension); with legend "beside" the image has it at its right.
// Returns a one-line summary (range and unit).
std::string writeFalseColour(const SppmRenderer& renderer, const FalseColourOptions& options,
                             const std::string& output);

} // namespace ls::cli
