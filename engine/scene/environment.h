// The environment light: radiance arriving from infinitely far away, from a constant colour or an
// equirectangular (longitude-latitude) map. The map is piecewise constant: every direction sees
// the texel it falls in, so the image the camera sees and the photons emitted agree exactly.
// Map coordinates are those of Blender and three.js in glTF's Y-up frame: row 0 looks straight up
// (+Y), the bottom row down; column u in [0, 1) looks along azimuth phi = 2 pi (u - 1/2) measured
// from +X towards +Z, so the image centre looks along +X. A rotation turns the map about +Y.
#pragma once

#include "core/vec.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ls {

struct EnvironmentMap {
    int width = 1;
    int height = 1;
    std::vector<Rgb> radiance{Rgb{1, 1, 1}}; // nits, width x height, row 0 at the top (+Y)
};

struct Environment {
    std::shared_ptr<const EnvironmentMap> map; // nullptr: no environment
    float strength = 1.0f;                     // scales the map's values (nits per map unit)
    float rotation = 0.0f;                     // radians about +Y, right-handed (+X towards -Z)
    std::string source;                        // what it came from, for messages

    bool enabled() const { return map != nullptr && strength > 0; }
    // Radiance (nits) arriving from direction `towards` (unit, pointing away from the scene).
    Rgb radiance(Vec3 towards) const;
    // Index (row x width + column) of the texel seen along `towards`.
    size_t texel(Vec3 towards) const;
    // World direction of map position (column coordinate u, cos of the polar angle from +Y).
    Vec3 direction(float u, float cosTheta) const;
};

// A uniform environment of radiance `colour` (nits).
std::shared_ptr<const EnvironmentMap> constantEnvironmentMap(Rgb colour);

// How a scene gets its environment (CLI --environment, the API's session setting).
struct EnvironmentSetting {
    enum class Kind : uint8_t {
        Automatic, // a uniform white 1 cd/m^2 when the scene has no other light, else none
        None,
        Colour, // `colour` (nits) from every direction
        File,   // an equirectangular HDR/EXR image, `file`
    };
    Kind kind = Kind::Automatic;
    Rgb colour{1, 1, 1};
    std::string file;
    std::string fileName;  // what messages call the file (the server: as uploaded); empty = file
    float strength = 1.0f; // multiplies the colour or the image's values (nits)
    float rotationDegrees = 0.0f; // about +Y, right-handed
};

} // namespace ls
