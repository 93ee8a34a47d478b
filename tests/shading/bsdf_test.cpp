// BSDF lobes: Fresnel closed forms (thin-walled back side, KHR_materials_specular, clearcoat), the
// glTF lobe mixing order, energy of each lobe (mean sampling weight = directional albedo), the
// sampler against the evaluation (anisotropic GGX included), the radiance-mode 1/eta^2 of
// refraction and Veach's adjoint factor for shading normals.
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

Vec3 direction(float thetaRadians) {
    return {std::sin(thetaRadians), 0, std::cos(thetaRadians)};
}

constexpr float kDeg = kPi / 180.0f;

ShadingParams glass(bool thinWalled) {
    ShadingParams p;
    p.metallic = 0;
    p.roughness = 0;
    p.transmission = 1;
    p.thinWalled = thinWalled;
    return p;
}

// Probability of each lobe for `wo`, by stratified choices.
std::array<double, 5> lobeShares(const ShadingParams& p, const SurfaceInteraction& si, Vec3 wo) {
    constexpr int n = 100000;
    std::array<double, 5> shares{};
    for (int i = 0; i < n; ++i) {
        shares[size_t(chooseLobe(p, si, wo, (float(i) + 0.5f) / n).lobe)] += 1.0 / n;
    }
    return shares;
}

// Mean of choice + sample weights (stratified lobe choices, random directions): the directional
// albedo for `wo`.
Rgb meanWeight(const ShadingParams& p, const SurfaceInteraction& si, Vec3 wo, Transport transport,
               int n = 200000) {
    Rng rng(7, 11);
    double sum[3] = {};
    for (int i = 0; i < n; ++i) {
        const LobeChoice choice = chooseLobe(p, si, wo, (float(i) + 0.5f) / float(n));
        BsdfSample s;
        const float u1 = rng.uniform(), u2 = rng.uniform();
        if (sampleLobe(choice, p, si, wo, u1, u2, transport, s)) {
            for (int c = 0; c < 3; ++c) {
                sum[c] += s.weight[c];
            }
        }
    }
    return Rgb{float(sum[0] / n), float(sum[1] / n), float(sum[2] / n)};
}

double share(const std::array<double, 5>& shares, Lobe lobe) {
    return shares[size_t(lobe)];
}

TEST(Fresnel, NormalIncidenceAndTotalInternalReflection) {
    EXPECT_NEAR(fresnelDielectric(1.0f, 1.0f / 1.5f), 0.04f, 1e-5f);
    EXPECT_NEAR(fresnelDielectric(1.0f, 1.5f), 0.04f, 1e-5f);
    // Inside glass beyond the critical angle asin(1/1.5) = 41.8 degrees everything reflects.
    EXPECT_FLOAT_EQ(fresnelDielectric(std::cos(0.8f), 1.5f), 1.0f);
    EXPECT_LT(fresnelDielectric(std::cos(0.7f), 1.5f), 1.0f);
    // Air to glass at 60 degrees: (rs^2 + rp^2) / 2 = (0.17657 + 0.00180) / 2.
    EXPECT_NEAR(fresnelDielectric(0.5f, 1.0f / 1.5f), 0.08919f, 1e-4f);
}

TEST(Fresnel, SpecularExtensionScalesTheLayerBetweenF0AndF90) {
    // Without the extension the layer is the exact Fresnel curve.
    EXPECT_NEAR(fresnelSpecularLayer(0.5f, 1 / 1.5f, 1.5f, 1, {1, 1, 1}).y, 0.08919f, 1e-4f);
    // F0 = min(0.04 x specularColor, 1) x specular, F90 = specular.
    const Rgb f0 = fresnelSpecularLayer(1.0f, 1 / 1.5f, 1.5f, 0.5f, {2, 1, 0});
    EXPECT_NEAR(f0.x, 0.04f, 1e-5f);
    EXPECT_NEAR(f0.y, 0.02f, 1e-5f);
    EXPECT_NEAR(f0.z, 0.0f, 1e-6f);
    const Rgb f90 = fresnelSpecularLayer(0.0f, 1 / 1.5f, 1.5f, 0.5f, {2, 1, 0});
    EXPECT_NEAR(f90.x, 0.5f, 1e-5f);
    EXPECT_NEAR(f90.z, 0.5f, 1e-5f);
    EXPECT_EQ(maxComponent(fresnelSpecularLayer(0.7f, 1 / 1.5f, 1.5f, 0, {1, 1, 1})), 0.0f);
}

TEST(Bsdf, ThinWalledGlassSeesAirOnBothSides) {
    // Seen from the back at 60 degrees a thin sheet reflects Fresnel(60, 1/1.5) = 0.089, as from
    // the front; a solid seen from inside reflects everything beyond the critical angle.
    const Vec3 back = -direction(60 * kDeg);
    const auto thin = lobeShares(glass(true), flatSurface(), back);
    EXPECT_NEAR(fresnelDielectric(0.5f, 1 / 1.5f), 0.0892f, 1e-4f);
    EXPECT_NEAR(share(thin, Lobe::Specular), 0.0892, 1e-3);
    EXPECT_NEAR(share(thin, Lobe::Transmission), 1 - 0.0892, 1e-3);
    const auto front = lobeShares(glass(true), flatSurface(), direction(60 * kDeg));
    EXPECT_NEAR(share(front, Lobe::Specular), 0.0892, 1e-3);
    const auto solid = lobeShares(glass(false), flatSurface(), back);
    EXPECT_NEAR(share(solid, Lobe::Specular), 1.0, 1e-6);
    // A thin wall passes light from the back at 80 degrees, straight on.
    const Vec3 wo = -direction(80 * kDeg);
    BsdfSample s;
    ASSERT_TRUE(sampleLobe({Lobe::Transmission, 0.5f}, glass(true), flatSurface(), wo, 0, 0,
                           Transport::Importance, s));
    EXPECT_NEAR(dot(s.wi, -wo), 1.0f, 1e-6f);
    EXPECT_NEAR(s.weight.x, (1 - fresnelDielectric(-wo.z, 1 / 1.5f)) / 0.5f, 1e-5f)
        << "the weight is the transmitted share over the choice probability";
}

TEST(Bsdf, LobeMixingIsMetalFirstThenTransmission) {
    // glTF: mix(dielectric(mix(diffuse, btdf, transmission)), metal, metallic). With no
    // dielectric layer (specular 0): metal 0.5, transmission 0.5 x 0.25, diffuse the rest.
    ShadingParams p;
    p.transmission = 0.25f;
    p.metallic = 0.5f;
    p.roughness = 0.0f;
    p.specular = 0;
    const auto shares = lobeShares(p, flatSurface(), {0, 0, 1});
    EXPECT_NEAR(share(shares, Lobe::Metal), 0.5, 1e-4);
    EXPECT_NEAR(share(shares, Lobe::Transmission), 0.125, 1e-4);
    EXPECT_NEAR(share(shares, Lobe::Diffuse), 0.375, 1e-4);
    EXPECT_EQ(share(shares, Lobe::Specular), 0);
    // glTF's default metallicFactor is 1: transmission without a metallic factor is metal.
    p.metallic = 1;
    p.transmission = 1;
    EXPECT_NEAR(share(lobeShares(p, flatSurface(), {0, 0, 1}), Lobe::Metal), 1.0, 1e-6);
}

TEST(Bsdf, DielectricLayerReflectsFresnelOverTheDiffuseBase) {
    // A smooth plastic at normal incidence: the mirror layer takes F0 = 0.04, the diffuse base
    // the rest of what it does not reflect; with specular 0 it is pure Lambert.
    ShadingParams p;
    p.baseColor = {0.5f, 0.5f, 0.5f};
    p.metallic = 0;
    p.roughness = 0;
    const auto shares = lobeShares(p, flatSurface(), {0, 0, 1});
    EXPECT_NEAR(share(shares, Lobe::Specular), 0.04, 1e-4);
    EXPECT_NEAR(share(shares, Lobe::Diffuse), 0.96, 1e-4);
    BsdfSample s;
    ASSERT_TRUE(sampleLobe({Lobe::Specular, 0.04f}, p, flatSurface(), {0, 0, 1}, 0, 0,
                           Transport::Radiance, s));
    EXPECT_NEAR(s.weight.y, 1.0f, 1e-4f);
    EXPECT_EQ(s.event, Event::Specular);
    // The base sees the light through the layer in and out, renormalised for what the layer
    // sends back to it: the albedo is F(o) + (1 - F(o)) rho at every angle, and 1 for a white
    // base.
    for (const float theta : {0.0f, 45 * kDeg, 80 * kDeg}) {
        const float f = fresnelDielectric(std::cos(theta), 1 / 1.5f);
        p.baseColor = {0.5f, 0.5f, 0.5f};
        EXPECT_NEAR(meanWeight(p, flatSurface(), direction(theta), Transport::Radiance).y,
                    f + (1 - f) * 0.5f, 2e-3f)
            << theta;
        p.baseColor = {1, 1, 1};
        EXPECT_NEAR(meanWeight(p, flatSurface(), direction(theta), Transport::Radiance).y, 1.0f,
                    2e-3f)
            << theta;
    }
    p.baseColor = {0.5f, 0.5f, 0.5f};
    p.specular = 0;
    EXPECT_NEAR(share(lobeShares(p, flatSurface(), {0, 0, 1}), Lobe::Diffuse), 1.0, 1e-6);
    EXPECT_NEAR(meanWeight(p, flatSurface(), direction(1.2f), Transport::Radiance).y, 0.5f, 1e-5f);
    // specularColor tints the layer: F0 = (0.04, 0, 0).
    p.specular = 1;
    p.specularColor = {1, 0, 0};
    ASSERT_TRUE(sampleLobe(chooseLobe(p, flatSurface(), {0, 0, 1}, 0.01f), p, flatSurface(),
                           {0, 0, 1}, 0, 0, Transport::Radiance, s));
    EXPECT_NEAR(s.weight.x, 1.0f, 1e-4f);
    EXPECT_NEAR(s.weight.y, 0.0f, 1e-6f);
}

TEST(Bsdf, ClearcoatReflectsItsFresnelOverABlackBase) {
    ShadingParams p;
    p.baseColor = {0, 0, 0};
    p.metallic = 0;
    p.specular = 0;
    p.clearcoat = 1;
    p.clearcoatRoughness = 0;
    for (const float theta : {0.0f, 60 * kDeg}) {
        const Vec3 wo = direction(theta);
        EXPECT_NEAR(meanWeight(p, flatSurface(), wo, Transport::Radiance).y,
                    fresnelDielectric(wo.z, 1 / 1.5f), 1e-4f);
    }
    // A rough coat (GGX, roughness 0.3) keeps the energy of its Fresnel up to masking.
    p.clearcoatRoughness = 0.3f;
    const float coat = meanWeight(p, flatSurface(), {0, 0, 1}, Transport::Radiance).y;
    EXPECT_NEAR(coat, 0.04f, 0.004f);
}

TEST(Bsdf, GlassConservesEnergyAndRefractsBySnell) {
    const ShadingParams p = glass(false);
    const float theta = 0.6f;
    const Vec3 wo = direction(theta);
    BsdfSample s;
    const float f = fresnelDielectric(wo.z, 1 / 1.5f);
    ASSERT_TRUE(sampleLobe({Lobe::Transmission, 1 - f}, p, flatSurface(), wo, 0, 0,
                           Transport::Importance, s));
    EXPECT_EQ(s.event, Event::Transmission);
    EXPECT_NEAR(length(s.wi), 1.0f, 1e-5f);
    // Snell: sin(theta_t) = sin(theta) / 1.5, on the other side, mirrored in x.
    EXPECT_NEAR(-s.wi.x, std::sin(theta) / 1.5f, 1e-5f);
    EXPECT_LT(s.wi.z, 0);
    EXPECT_NEAR(s.weight.y, 1.0f, 1e-5f) << "photons keep their power";
    ASSERT_TRUE(
        sampleLobe({Lobe::Specular, f}, p, flatSurface(), wo, 0, 0, Transport::Importance, s));
    EXPECT_EQ(s.event, Event::Specular);
    EXPECT_NEAR(s.wi.x, -wo.x, 1e-6f);
    EXPECT_NEAR(s.wi.z, wo.z, 1e-6f);
    EXPECT_NEAR(meanWeight(p, flatSurface(), wo, Transport::Importance).y, 1.0f, 1e-5f);
}

TEST(Bsdf, RefractedRadianceScalesByOneOverEtaSquared) {
    // pbrt-v4's Radiance mode: a camera path entering glass carries L_glass (1 - F) / 1.5^2 out to
    // the camera; leaving glass, x 1.5^2. Thin walls have air on both sides: no factor.
    const ShadingParams p = glass(false);
    const Vec3 fromAir{0, 0, 1};
    const float t = 1 - fresnelDielectric(1, 1 / 1.5f);
    EXPECT_NEAR(meanWeight(p, flatSurface(), fromAir, Transport::Radiance).y, 0.04 + t / 2.25,
                1e-4);
    EXPECT_NEAR(meanWeight(p, flatSurface(), -fromAir, Transport::Radiance).y, 0.04 + t * 2.25,
                1e-4);
    EXPECT_NEAR(meanWeight(p, flatSurface(), fromAir, Transport::Importance).y, 1.0, 1e-5);
    EXPECT_NEAR(meanWeight(glass(true), flatSurface(), fromAir, Transport::Radiance).y, 1.0, 1e-5);
}

TEST(Bsdf, ShadingNormalsKeepDiffuseAlbedoAndAdjointFactor) {
    // Shading normal tilted 40 degrees from the geometric normal.
    SurfaceInteraction si = flatSurface();
    si.shadingNormal = direction(40 * kDeg);
    ShadingParams p;
    p.baseColor = {0.6f, 0.6f, 0.6f};
    p.metallic = 0;
    p.specular = 0;
    const Vec3 wo = normalize(Vec3{0.4f, 0.2f, 0.9f});
    // Camera paths: f |wi.ns| / pdf is the albedo for every sample; none is lost below the
    // geometric surface.
    Rng rng(3, 4);
    for (int i = 0; i < 1000; ++i) {
        BsdfSample s;
        ASSERT_TRUE(sampleLobe({Lobe::Diffuse, 1}, p, si, wo, rng.uniform(), rng.uniform(),
                               Transport::Radiance, s));
        EXPECT_GT(s.wi.z, 0);
        EXPECT_NEAR(s.weight.y, 0.6f, 1e-5f);
    }
    // Photons: Veach's |wo.ns| |wi.ng| / (|wo.ng| |wi.ns|) leaves |wo.ns| / |wo.ng|.
    const float adjoint = std::abs(dot(wo, si.shadingNormal)) / wo.z;
    EXPECT_NEAR(meanWeight(p, si, wo, Transport::Importance, 1000).y, 0.6f * adjoint, 1e-5f);
    // A mirror about the shading normal: |wi.ng| / |wo.ng|.
    p.metallic = 1;
    p.roughness = 0;
    p.baseColor = {1, 1, 1};
    BsdfSample s;
    ASSERT_TRUE(sampleLobe({Lobe::Metal, 1}, p, si, wo, 0, 0, Transport::Importance, s));
    EXPECT_NEAR(s.weight.y, std::abs(s.wi.z) / wo.z, 1e-5f);
}

// Mean weight of the GGX sampler against a Monte Carlo integral of f cos with uniform sampling.
TEST(Bsdf, GgxSamplerMatchesItsEvaluation) {
    for (const Lobe lobe : {Lobe::Metal, Lobe::Specular, Lobe::Diffuse}) {
        ShadingParams p;
        p.metallic = lobe == Lobe::Metal ? 1.0f : 0.0f;
        p.roughness = 0.5f;
        p.anisotropy = lobe == Lobe::Metal ? 0.7f : 0.0f;
        p.anisotropyDirection = normalize(Vec3{1, 1, 0});
        p.baseColor = {0.9f, 0.9f, 0.9f};
        const Vec3 wo = normalize(Vec3{0.5f, 0, 1});
        const LobeChoice choice{lobe, 0.5f};
        Rng rng(1, 2);
        constexpr int n = 400'000;
        double sampled = 0, integrated = 0;
        for (int i = 0; i < n; ++i) {
            BsdfSample s;
            if (sampleLobe(choice, p, flatSurface(), wo, rng.uniform(), rng.uniform(),
                           Transport::Radiance, s)) {
                sampled += s.weight.x;
            }
            const Vec3 wi = sampleCosineHemisphere(rng.uniform(), rng.uniform());
            integrated += evaluateLobe(choice, p, flatSurface(), wo, wi).x * kPi; // f cos / pdf
        }
        sampled /= n, integrated /= n;
        EXPECT_GT(sampled, 0.0) << int(lobe);
        EXPECT_NEAR(sampled / integrated, 1.0, 0.02) << int(lobe);
    }
}

TEST(Bsdf, WholeMaterialConservesEnergy) {
    // Rough plastic of white base under a coat reflects at most everything. It loses the GGX
    // layers' multiple scattering, and at grazing angles more: the base is attenuated by the
    // macro Fresnel F(o), which a rough layer does not reach (0.75 at 80 degrees).
    ShadingParams p;
    p.metallic = 0;
    p.roughness = 0.5f;
    p.clearcoat = 0.5f;
    p.clearcoatRoughness = 0.2f;
    for (const auto& [theta, least] :
         {std::pair{0.0f, 0.95f}, {45 * kDeg, 0.9f}, {80 * kDeg, 0.7f}}) {
        const float albedo = meanWeight(p, flatSurface(), direction(theta), Transport::Radiance).y;
        EXPECT_LT(albedo, 1.002f) << theta;
        EXPECT_GT(albedo, least) << theta;
    }
}

TEST(Bsdf, RoughTransmissionSpreadsAroundSnellsDirection) {
    ShadingParams p = glass(false);
    p.roughness = 0.3f;
    const Vec3 wo = direction(40 * kDeg);
    const float sinT = std::sin(40 * kDeg) / 1.5f;
    const Vec3 snell = normalize(Vec3{-sinT, 0, -std::sqrt(1 - sinT * sinT)});
    Rng rng(5, 6);
    Vec3 mean{};
    double weight = 0, spread = 0;
    constexpr int n = 100000;
    for (int i = 0; i < n; ++i) {
        const float f = fresnelDielectric(wo.z, 1 / 1.5f);
        BsdfSample s;
        if (sampleLobe({Lobe::Transmission, 1 - f}, p, flatSurface(), wo, rng.uniform(),
                       rng.uniform(), Transport::Importance, s)) {
            mean += s.wi;
            weight += s.weight.y * (1 - f);
            spread += dot(s.wi, snell) < std::cos(5 * kDeg);
        }
    }
    EXPECT_GT(dot(normalize(mean), snell), std::cos(3 * kDeg));
    EXPECT_GT(spread / n, 0.1) << "a roughness of 0.3 blurs the refraction";
    // Transmitted energy: 1 - F up to the masking and the microfacets that reflect instead.
    const float t = 1 - fresnelDielectric(wo.z, 1 / 1.5f);
    EXPECT_GT(weight / n, 0.85 * t);
    EXPECT_LT(weight / n, 1.0 * t);
}

TEST(Bsdf, AnisotropicGgxIsNormalisedAndStretchedAlongItsDirection) {
    // The projected area of the microfacets is the surface's: int D(h) h.z dh = 1.
    const GgxAlpha alpha = ggxAlpha(0.3f, 0.8f);
    EXPECT_NEAR(alpha.x, 0.09f + 0.91f * 0.64f, 1e-6f) << "mix(alpha, 1, strength^2)";
    EXPECT_NEAR(alpha.y, 0.09f, 1e-6f);
    Rng rng(9, 10);
    double area = 0;
    constexpr int n = 1'000'000;
    for (int i = 0; i < n; ++i) {
        const Vec3 h = sampleCosineHemisphere(rng.uniform(), rng.uniform());
        area += ggxD(h, alpha) * kPi; // D h.z / (h.z / pi)
    }
    EXPECT_NEAR(area / n, 1.0, 0.02);
    // Reflections off a brushed metal at normal incidence spread along the anisotropy direction.
    ShadingParams p;
    p.metallic = 1;
    p.roughness = 0.3f;
    p.anisotropy = 0.8f;
    for (const Vec3 along : {Vec3{1, 0, 0}, Vec3{0, 1, 0}}) {
        p.anisotropyDirection = along;
        double spreadAlong = 0, spreadAcross = 0;
        for (int i = 0; i < 10000; ++i) {
            BsdfSample s;
            if (sampleLobe({Lobe::Metal, 1}, p, flatSurface(), {0, 0, 1}, rng.uniform(),
                           rng.uniform(), Transport::Radiance, s)) {
                spreadAlong += std::pow(dot(s.wi, along), 2);
                spreadAcross += std::pow(dot(s.wi, cross(Vec3{0, 0, 1}, along)), 2);
            }
        }
        EXPECT_GT(spreadAlong, 4 * spreadAcross);
    }
}

} // namespace
} // namespace ls
