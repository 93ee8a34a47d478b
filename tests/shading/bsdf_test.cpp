// BSDF lobes: Fresnel closed forms, energy of each lobe (mean sampling weight = directional
// albedo), agreement of the GGX sampler with its evaluation, lobe choice probabilities.
#include "core/rng.h"
#include "core/sampling.h"
#include "core/units.h"
#include "shading/bsdf.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

SurfaceInteraction flatSurface() {
    SurfaceInteraction si;
    si.geometricNormal = {0, 0, 1};
    si.shadingNormal = {0, 0, 1};
    return si;
}

TEST(Fresnel, NormalIncidenceAndTotalInternalReflection) {
    EXPECT_NEAR(fresnelDielectric(1.0f, 1.0f / 1.5f), 0.04f, 1e-5f);
    EXPECT_NEAR(fresnelDielectric(1.0f, 1.5f), 0.04f, 1e-5f);
    // Inside glass beyond the critical angle asin(1/1.5) = 41.8 degrees everything reflects.
    EXPECT_FLOAT_EQ(fresnelDielectric(std::cos(0.8f), 1.5f), 1.0f);
    EXPECT_LT(fresnelDielectric(std::cos(0.7f), 1.5f), 1.0f);
}

TEST(Bsdf, DiffuseWeightIsTheAlbedo) {
    ShadingParams p;
    p.baseColor = {0.2f, 0.5f, 0.8f};
    BsdfSample s;
    const Vec3 wo = normalize(Vec3{0.3f, 0.1f, 1});
    ASSERT_TRUE(sampleLobe(Lobe::Diffuse, p, flatSurface(), wo, 0.3f, 0.6f, 0.5f, s));
    EXPECT_EQ(s.event, Event::Diffuse);
    EXPECT_FLOAT_EQ(s.weight.y, 0.5f);
    EXPECT_GT(s.wi.z, 0);
    EXPECT_NEAR(evaluateLobe(Lobe::Diffuse, p, flatSurface(), wo, s.wi).x, 0.2f / kPi, 1e-6f);
}

TEST(Bsdf, GlassConservesEnergyAndRefractsBySnell) {
    ShadingParams p;
    p.transmission = 1;
    p.ior = 1.5f;
    p.thinWalled = false;
    const float theta = 0.6f;
    const Vec3 wo{std::sin(theta), 0, std::cos(theta)};
    BsdfSample s;
    ASSERT_TRUE(sampleLobe(Lobe::Dielectric, p, flatSurface(), wo, 0, 0, 0.99f, s));
    EXPECT_EQ(s.event, Event::Transmission);
    EXPECT_NEAR(length(s.wi), 1.0f, 1e-5f);
    // Snell: sin(theta_t) = sin(theta) / 1.5, on the other side, mirrored in x.
    EXPECT_NEAR(-s.wi.x, std::sin(theta) / 1.5f, 1e-5f);
    EXPECT_LT(s.wi.z, 0);
    ASSERT_TRUE(sampleLobe(Lobe::Dielectric, p, flatSurface(), wo, 0, 0, 0.0f, s));
    EXPECT_EQ(s.event, Event::Specular);
    EXPECT_NEAR(s.wi.x, -wo.x, 1e-6f);
    EXPECT_NEAR(s.wi.z, wo.z, 1e-6f);
}

// Mean weight of the GGX sampler against a Monte Carlo integral of f cos with uniform sampling.
TEST(Bsdf, ThinWalledTransmissionDoesNotBend) {
    ShadingParams p;
    p.transmission = 1;
    p.thinWalled = true;
    const Vec3 wo = normalize(Vec3{0.6f, 0.2f, 0.7f});
    BsdfSample s;
    ASSERT_TRUE(sampleLobe(Lobe::Dielectric, p, flatSurface(), wo, 0, 0, 0.99f, s));
    EXPECT_EQ(s.event, Event::Transmission);
    EXPECT_NEAR(dot(s.wi, -wo), 1.0f, 1e-6f);
}

TEST(Bsdf, GgxSamplerMatchesItsEvaluation) {
    ShadingParams p;
    p.metallic = 1;
    p.roughness = 0.5f;
    p.baseColor = {0.9f, 0.9f, 0.9f};
    const Vec3 wo = normalize(Vec3{0.5f, 0, 1});
    Rng rng(1, 2);
    constexpr int n = 400'000;
    double sampled = 0, integrated = 0;
    for (int i = 0; i < n; ++i) {
        BsdfSample s;
        if (sampleLobe(Lobe::Glossy, p, flatSurface(), wo, rng.uniform(), rng.uniform(), 0, s)) {
            sampled += s.weight.x;
        }
        const Vec3 wi = sampleCosineHemisphere(rng.uniform(), rng.uniform());
        integrated += evaluateLobe(Lobe::Glossy, p, flatSurface(), wo, wi).x * kPi; // f cos / pdf
    }
    sampled /= n, integrated /= n;
    EXPECT_LE(sampled, 1.0);
    EXPECT_GT(sampled, 0.7);
    EXPECT_NEAR(sampled / integrated, 1.0, 0.02);
}

TEST(Bsdf, LobeChoiceFollowsTransmissionAndMetallic) {
    ShadingParams p;
    p.transmission = 0.25f;
    p.metallic = 0.5f;
    p.roughness = 0.0f;
    int counts[4] = {};
    for (int i = 0; i < 10000; ++i) {
        ++counts[static_cast<int>(chooseLobe(p, (float(i) + 0.5f) / 10000))];
    }
    EXPECT_NEAR(counts[int(Lobe::Dielectric)], 2500, 1);
    EXPECT_NEAR(counts[int(Lobe::Mirror)], 3750, 1);
    EXPECT_NEAR(counts[int(Lobe::Diffuse)], 3750, 1);
    EXPECT_EQ(counts[int(Lobe::Glossy)], 0);
}

} // namespace
} // namespace ls
