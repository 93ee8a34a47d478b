// Spherical plot (paper §4.2): a geodesic sphere around a probe whose vertices are pushed out by
// the radiance arriving from their direction, so the shape shows where light comes from and how
// much. Each vertex averages the probe's low-pass filtered cube map over its footprint (the
// adjacent triangles, sampled and projected into the cube map) and is displaced radially by
// luminance x scale. Computed in the engine so every client draws the same mesh.
#pragma once

#include "inspect/probe.h"

#include <vector>

namespace ls {

struct SphericalPlotSettings {
    int subdivisions = 4; // geodesic level: 20 x 4^subdivisions triangles, in [0, 7]
    float scale = 1.0f;   // metres of displacement per W/(m^2 sr) of luminance, > 0
};

struct SphericalPlot {
    std::vector<Vec3> positions;   // world space: centre + direction x luminance x scale
    std::vector<Vec3> directions;  // unit: the direction light arrives from at each vertex
    std::vector<Rgb> radiance;     // footprint-averaged radiance arriving from that direction
    std::vector<Rgb> colours;      // radiance chroma (radiance / its largest component)
    std::vector<uint32_t> indices; // three per triangle, counter-clockwise seen from outside
};

// Throws std::invalid_argument for settings out of range.
SphericalPlot makeSphericalPlot(const Probe& probe, const SphericalPlotSettings& settings);

// Metres per W/(m^2 sr) that make the plot's longest spike ten probe radii long (1 for a dark
// probe), so a plot is readable at any light level.
float automaticPlotScale(const Probe& probe, int subdivisions);

} // namespace ls
