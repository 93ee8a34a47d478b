// Photon emission from the environment light. A direction is drawn in proportion to the map's
// luminance times texel solid angle (a row, then a column within it, then uniformly over the
// texel's solid angle), and an origin uniformly on the disc perpendicular to it that covers the
// scene's bounding sphere, so every ray from the environment that can reach the scene is a
// possible photon. Power and photon fluxes are exact for the piecewise-constant map: a photon
// carries pi R^2 L / pdf, and the power is pi R^2 times the map integrated over the sphere.
#pragma once

#include "core/discrete_distribution.h"
#include "trace/photon_emission.h"

#include <vector>

namespace ls {

class EnvironmentEmitter {
public:
    EnvironmentEmitter() = default;
    // The bounding sphere (centre, radius) the photons must cover.
    EnvironmentEmitter(const Environment& environment, Vec3 centre, float radius);

    // Emitted power (W, RGB) into the bounding sphere.
    Rgb power() const { return power_; }
    // u: six uniform numbers in [0, 1); u[1] to u[4] are used. Leaves `light` unset.
    PhotonEmission sample(const float u[6]) const;

private:
    // Solid angle of one texel of row `row` (all texels of a row have the same).
    double texelSolidAngle(int row) const;

    Environment environment_;
    DiscreteDistribution rows_;                 // weight: the row's luminance x solid angle
    std::vector<DiscreteDistribution> columns_; // per row, weight: the texel's luminance
    Vec3 centre_{};
    float radius_ = 1.0f;
    Rgb power_{};
};

} // namespace ls
