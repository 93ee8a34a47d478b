// Probe results as files: the cube map as one image laid out as a horizontal cross, and light
// paths as JSON with names and units, so other programs can read what a probe found.
#pragma once

#include "image/image.h"
#include "inspect/light_paths.h"

#include <string>
#include <vector>

namespace ls {

// 4N x 3N image, faces placed as a cross: row 0 +Y (column 1); row 1 -X, +Z, +X, -Z; row 2 -Y
// (column 1). Texel (i, j) of a face goes to pixel (column N + i, row N + j); empty cells are 0.
// `texels` holds one value per texel (e.g. Probe::radiance or filteredRadiance).
Image cubeMapCross(const CubeMapLayout& layout, const std::vector<Rgb>& texels);

// {"probe": {...}, "total_flux_W": [r,g,b], "paths": [{"share", "flux_W", "light", "points":
// [{"position_m", "event", "object"}], "segment_chroma"}]} with names resolved from the scene.
std::string lightPathsJson(const Probe& probe, const std::vector<LightPath>& paths,
                           const Scene& scene);

// "light → object (event) → ... → probe" with the share in per cent, e.g.
// "78 % lamp → mirror (S) → probe"; a path whose stored interactions do not reach back to its
// light still names it: "12 % lamp → … → shade (S) → shade (T) → probe".
std::string describeLightPath(const LightPath& path, const Scene& scene);

} // namespace ls
