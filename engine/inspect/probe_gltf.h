// Probe results as glTF for DCC tools and the browser: the spherical plot as a vertex-coloured
// mesh, and light paths as arrows (one per path segment, coloured by the flux chroma, thicker
// for a larger share of the probe's flux).
#pragma once

#include "inspect/light_paths.h"
#include "inspect/spherical_plot.h"
#include "scene/gltf_builder.h"

namespace ls {

GltfBuilder sphericalPlotGltf(const SphericalPlot& plot);

// Arrow radius = maxRadius x sqrt(share) (m); an arrow's head takes the last 15 % of it.
GltfBuilder lightPathArrowsGltf(const std::vector<LightPath>& paths, float maxRadius);

// One arrow from `from` to `to`: an 8-sided shaft and a cone, with flat per-face normals.
MeshData arrowMesh(Vec3 from, Vec3 to, float radius, Rgb colour);

} // namespace ls
