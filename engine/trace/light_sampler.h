// Photon emission: picks a light in proportion to its power and samples a photon from it. Point
// lights emit isotropically, spot lights within their outer cone with the glTF smooth falloff,
// directional lights as parallel rays from a disc covering the scene bounds, emissive triangles
// uniformly over their area (triangles picked by power) with cosine-distributed directions, the
// environment from a disc covering the scene's bounding sphere (environment_light.h).
#pragma once

#include "core/discrete_distribution.h"
#include "trace/environment_light.h"
#include "trace/photon_emission.h"

namespace ls {

class LightSampler {
public:
    explicit LightSampler(const Scene& scene);

    bool empty() const { return emitters_.empty(); }
    // Total emitted power of the scene (W, RGB).
    Rgb totalPower() const { return totalPower_; }
    // Emitted power of one light (W, RGB).
    Rgb lightPower(LightId light) const { return lightPower_[light]; }

    // u: six uniform numbers in [0, 1).
    PhotonEmission sample(const float u[6]) const;

private:
    struct Emitter {
        LightId light = kNoId;
        LightType type = LightType::Point;
        uint32_t shape = kNoId;    // emissive triangles only
        uint32_t triangle = kNoId; // emissive triangles only
        // Emissive triangles: corner, edges and unit front normal; what turns a radiance (nits)
        // emitted all over the triangle into its power (W): pi x sides x area / 683.
        Vec3 p0{}, e1{}, e2{}, normal{};
        float radianceToPower = 0;
        bool doubleSided = false;
    };

    PhotonEmission samplePunctual(const Light& light, const float u[6]) const;
    PhotonEmission sampleTriangle(const Emitter& e, const float u[6]) const;

    const Scene& scene_;
    EnvironmentEmitter environment_;
    std::vector<Emitter> emitters_;
    DiscreteDistribution distribution_;
    std::vector<Rgb> lightPower_;
    Rgb totalPower_{};
    Vec3 sceneCentre_{};
    float sceneRadius_ = 1.0f;
};

// Emitted power of a punctual light in W (glTF intensity converted at kLumensPerWatt).
Rgb punctualLightPower(const Light& light, float sceneRadius);

// The cosine of a cone angle (clamped to [0, pi/2]), and the width (in cos theta) of a spot's
// rim, where the glTF falloff rises from 0 to 1: at least 1e-3 (a hard-edged spot, inner =
// outer, gets a thin rim) but no wider than the cone. Shared by every tracer backend.
float spotCos(float angle);
float spotRimWidth(const Light& light);

} // namespace ls
