// Light probes against closed forms: cube-map geometry, a point light's flux through a sphere,
// a disc on a diffuse floor (back / front = albedo; flush on it, the same), the paper's eviction
// (kept photons in proportion to the lights' flux), and standard errors with photons as the
// samples.
#include "core/units.h"
#include "inspect/probe.h"
#include "inspect/spherical_plot.h"
#include "scene/demo_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>
#include <set>

namespace ls {
namespace {

TEST(CubeMapLayout, DirectionsRoundTripAndSolidAnglesCoverTheSphere) {
    const CubeMapLayout layout(16);
    double total = 0;
    for (uint32_t t = 0; t < layout.texelCount(); ++t) {
        ASSERT_EQ(layout.texel(layout.direction(t)), t);
        total += layout.solidAngle(t);
    }
    EXPECT_NEAR(total, 4 * kPi, 1e-4);
    EXPECT_THROW(CubeMapLayout(4), std::invalid_argument);
    EXPECT_THROW(CubeMapLayout(513), std::invalid_argument);
}

GltfBuilder lampOverFloor(float albedo, const std::vector<std::pair<Vec3, float>>& lamps) {
    GltfBuilder b("lamp over floor");
    const int floor = b.addMaterial(MaterialDesc::lambert("floor", {albedo, albedo, albedo}));
    b.addMeshNode("floor", mesh::quad({-20, 0, 20}, {40, 0, 0}, {0, 0, -40}), floor);
    int i = 0;
    for (const auto& [position, intensity] : lamps) {
        b.addPointLight("lamp" + std::to_string(i++), position, intensity);
    }
    return b;
}

TEST(Probe, PointLightFluxThroughASphereIsIPiRSquaredOverDSquared) {
    constexpr float kIntensity = 10, kDistance = 2, kRadius = 0.2f;
    test::TracedScene traced(test::loadBuilt(lampOverFloor(0, {{{0, 3, 0}, kIntensity}}), "lamp"),
                             2);
    Probe probe(SphereProbe{{0, 3 - kDistance, 0}, kRadius}, Selection(), 32);
    SegmentBatch batch;
    for (uint32_t pass = 0; pass < 16; ++pass) {
        traced.tracer.trace(pass, 1'000'000, batch);
        probe.consume(batch, traced.pool);
    }
    // Exact: the sphere subtends 2 pi (1 - sqrt(1 - r^2/d^2)) sr from the light.
    const double intensity = kIntensity / kLumensPerWatt;
    const double ratio2 = double(kRadius * kRadius) / (kDistance * kDistance);
    const double exact = intensity * 2 * kPi * (1 - std::sqrt(1 - ratio2));
    const double closedForm = intensity * kPi * ratio2; // r << d
    const uint32_t below = probe.layout().texel({0, -1, 0});
    uint64_t all = 0;
    for (uint32_t t = 0; t < probe.layout().texelCount(); ++t) {
        all += probe.texelCount(t);
    }
    ASSERT_GT(all, 30000u) << "too few photons for a 2 % tolerance (standard error 1/sqrt(n))";
    EXPECT_EQ(probe.texelCount(below), all) << "a point light maps to one texel";
    EXPECT_NEAR(probe.totalFlux().x / exact, 1.0, 0.02);
    EXPECT_NEAR(probe.totalFlux().x / closedForm, 1.0, 0.02);
    const double radiance = exact / (kPi * kRadius * kRadius * probe.layout().solidAngle(below));
    EXPECT_NEAR(probe.radiance(below).x / radiance, 1.0, 0.02);
    EXPECT_GT(probe.radianceStandardError(below), 0.0f);
    EXPECT_LT(probe.radianceStandardError(below), 0.01f * probe.radiance(below).x);
    EXPECT_TRUE(probe.kept(below).valid);
    EXPECT_EQ(probe.kept(below).history.toString(), "L");
}

TEST(Probe, DiscOnADiffuseFloorSeesTheAlbedoBetweenBackAndFront) {
    constexpr float kAlbedo = 0.6f;
    test::TracedScene traced(test::loadBuilt(lampOverFloor(kAlbedo, {{{0, 2, 0}, 10.0f}}), "lamp"),
                             2);
    // The same discs 1 mm above the floor and flush on it: [height][side].
    const float heights[2] = {0.001f, 0.0f};
    const DiscSide sides[3] = {DiscSide::Front, DiscSide::Back, DiscSide::Both};
    std::vector<std::vector<Probe>> discs(2);
    for (int h = 0; h < 2; ++h) {
        for (const DiscSide side : sides) {
            discs[h].emplace_back(DiscProbe{{0, heights[h], 0}, {0, 1, 0}, 0.3f, side}, Selection(),
                                  16);
        }
    }
    SegmentBatch batch;
    for (uint32_t pass = 0; pass < 4; ++pass) {
        traced.tracer.trace(pass, 1'000'000, batch);
        for (auto& row : discs) {
            for (Probe& disc : row) {
                disc.consume(batch, traced.pool);
            }
        }
    }
    const Probe &front = discs[0][0], &back = discs[0][1];
    EXPECT_NEAR(back.totalFlux().x / front.totalFlux().x, kAlbedo, 0.03 * kAlbedo);
    // Front irradiance: the disc mean of I h / (h^2 + rho^2)^(3/2) (within the statistics).
    const double h = 2 - 0.001, r2 = 0.09, intensity = 10 / kLumensPerWatt;
    const double mean = 2 * intensity * h * (1 / h - 1 / std::sqrt(h * h + r2)) / r2;
    EXPECT_NEAR(front.irradiance().x / mean, 1.0, 0.03);
    // Flush on the floor, rounding of the hit points must neither lose photons nor count one
    // twice: the same photons as 1 mm above (to well within the statistics), and both = front
    // + back.
    for (int side = 0; side < 3; ++side) {
        EXPECT_NEAR(discs[1][side].totalFlux().x / discs[0][side].totalFlux().x, 1.0, 0.01)
            << "side " << side;
    }
    for (int row = 0; row < 2; ++row) {
        const float sum = discs[row][0].totalFlux().x + discs[row][1].totalFlux().x;
        EXPECT_NEAR(discs[row][2].totalFlux().x / sum, 1.0, 1e-4) << "height " << heights[row];
    }
}

TEST(Probe, EvictionKeepsPhotonsInProportionToTheLightsFlux) {
    // Two lamps in one place, 3 cd and 1 cd: every texel of a probe that sees the floor gets
    // their light in the ratio 3:1, so each texel's last photon is from the brighter lamp with
    // probability 3/4.
    test::TracedScene traced(
        test::loadBuilt(lampOverFloor(0.8f, {{{0, 2, 0}, 3.0f}, {{0, 2, 0}, 1.0f}}), "two lamps"),
        2);
    // Facing down, the front gathers only light that comes up from the floor.
    Probe probe(DiscProbe{{0, 0.5f, 0}, {0, -1, 0}, 0.3f, DiscSide::Front}, Selection(), 32);
    SegmentBatch batch;
    for (uint32_t pass = 0; pass < 4; ++pass) {
        traced.tracer.trace(pass, 500'000, batch);
        probe.consume(batch, traced.pool);
    }
    int kept = 0, bright = 0;
    for (uint32_t t = 0; t < probe.layout().texelCount(); ++t) {
        if (probe.kept(t).valid) {
            ++kept;
            bright += probe.kept(t).light == 0;
        }
    }
    ASSERT_GT(kept, 1500) << "too few texels for the stated tolerance";
    const double share = double(bright) / kept;
    const double standardError = std::sqrt(0.75 * 0.25 / kept);
    EXPECT_NEAR(share, 0.75, 4 * standardError) << kept << " texels";
}

TEST(SphericalPlot, LongestVertexPointsAtTheLightAndDisplacementIsLinearInTheScale) {
    const Vec3 lamp{1.5f, 3, 0}, centre{0, 1, 0};
    test::TracedScene traced(test::loadBuilt(lampOverFloor(0, {{lamp, 10.0f}}), "lamp"), 2);
    Probe probe(SphereProbe{centre, 0.2f}, Selection(), 32);
    SegmentBatch batch;
    for (uint32_t pass = 0; pass < 2; ++pass) {
        traced.tracer.trace(pass, 500'000, batch);
        probe.consume(batch, traced.pool);
    }
    const SphericalPlot plot = makeSphericalPlot(probe, {3, 1.0f});
    ASSERT_EQ(plot.indices.size(), 3u * 20 * 64);
    size_t longest = 0;
    for (size_t v = 0; v < plot.positions.size(); ++v) {
        if (length(plot.positions[v] - centre) > length(plot.positions[longest] - centre)) {
            longest = v;
        }
    }
    const Vec3 towardsLamp = normalize(lamp - centre);
    // Level 3 vertices are about 7 degrees apart.
    EXPECT_GT(dot(plot.directions[longest], towardsLamp), std::cos(8.0f * kPi / 180));
    EXPECT_GT(length(plot.positions[longest] - centre), 0.0f);
    const SphericalPlot doubled = makeSphericalPlot(probe, {3, 2.0f});
    for (size_t v = 0; v < plot.positions.size(); ++v) {
        const Vec3 a = plot.positions[v] - centre, b = doubled.positions[v] - centre;
        ASSERT_NEAR(length(b), 2 * length(a), 1e-6f + 1e-5f * length(a));
    }
    EXPECT_THROW(makeSphericalPlot(probe, {8, 1.0f}), std::invalid_argument);
    EXPECT_THROW(makeSphericalPlot(probe, {3, 0.0f}), std::invalid_argument);
}

// The demo's glass sphere focuses the ceiling light on the floor near (0.53, 0, 0.40)
// (demo_scenes.h): a probe there gathers mostly caustic light, and with the `caustic` selection
// only photons whose last interaction is S or T. With `direct`, no kept photon has interacted.
TEST(ProbeSelection, CausticAndDirectInTheDemoBox) {
    test::TracedScene traced(test::loadBuilt(makeCornellBox(CornellLight::Area), "cornell"), 2);
    const SphereProbe spot{{0.53f, 0.03f, 0.40f}, 0.03f};
    Probe all(spot, Selection(), 16);
    Probe caustic(spot, Selection::preset("caustic"), 16);
    Probe direct(SphereProbe{{0, 1, 0}, 0.2f}, Selection::preset("direct"), 16);
    Probe lpe(SphereProbe{{0, 1, 0}, 0.2f}, Selection::expression("L D", traced.scene), 16);
    Probe diffuseOnce(SphereProbe{{0, 1, 0}, 0.2f}, Selection::preset("diffuse"), 16);
    SegmentBatch batch;
    for (uint32_t pass = 0; pass < 8; ++pass) {
        traced.tracer.trace(pass, 250'000, batch);
        for (Probe* p : {&all, &caustic, &direct, &lpe, &diffuseOnce}) {
            p->consume(batch, traced.pool);
        }
    }
    EXPECT_GT(caustic.totalFlux().y / all.totalFlux().y, 0.5)
        << "most of the light there is caustic";
    int keptCaustic = 0;
    for (uint32_t t = 0; t < caustic.layout().texelCount(); ++t) {
        if (caustic.kept(t).valid) {
            ++keptCaustic;
            const Event last = caustic.kept(t).history.back();
            ASSERT_TRUE(last == Event::Specular || last == Event::Transmission);
        }
        if (direct.kept(t).valid) {
            ASSERT_EQ(direct.kept(t).history.toString(), "L");
        }
        if (lpe.kept(t).valid) {
            ASSERT_EQ(lpe.kept(t).history.toString(), "LD");
        }
    }
    EXPECT_GT(keptCaustic, 0);
    // `L D` is the one-bounce part of `diffuse`: never more, and a good part of it.
    EXPECT_LE(lpe.totalFlux().y, diffuseOnce.totalFlux().y * (1 + 1e-6f));
    EXPECT_GT(lpe.totalFlux().y, 0.3f * diffuseOnce.totalFlux().y);
    EXPECT_GT(direct.totalFlux().y, 0.0f);
}

// A hand-made pass of two photons: the first crosses a sphere probe at the origin along +z, is
// sent back along -z, and crosses again along +z (into the same texel); the second misses.
SegmentBatch twoCrossingsAndAMiss(float flux) {
    const auto vertex = [flux](Vec3 p, uint32_t photon, uint8_t depth) {
        PathVertex v;
        v.position = p;
        v.flux = {flux, flux, flux};
        v.photon = photon;
        v.depth = depth;
        return v;
    };
    SegmentBatch batch;
    batch.photonCount = 2;
    PhotonBlock& block = batch.blocks.emplace_back();
    block.photonCount = 2;
    block.vertices = {vertex({0, 0, -3}, 0, 0),     vertex({0, 0, 3}, 0, 1),
                      vertex({0, 0.01f, -3}, 0, 2), vertex({0, 0, 3}, 0, 3),
                      vertex({5, 0, -3}, 1, 0),     vertex({5, 0, 3}, 1, 1)};
    return batch;
}

TEST(Probe, StandardErrorTakesPhotonsAsTheSamples) {
    ThreadPool pool(1);
    Probe probe(SphereProbe{{0, 0, 0}, 0.5f}, Selection(), 16);
    const float f = 2;
    probe.consume(twoCrossingsAndAMiss(f), pool);
    const uint32_t t = probe.layout().texel({0, 0, 1});
    ASSERT_EQ(probe.texelCount(t), 2u);
    // Photon samples X = {2f, 0}: Var(sum) = 4f^2 - (2f)^2 / 2 = 2f^2, so SE = sqrt(2) f (over
    // area x solid angle). Per segment it would be 2f^2 - 4f^2 / 2 = 0.
    const float norm = probe.crossSection() * probe.layout().solidAngle(t);
    EXPECT_NEAR(probe.radianceStandardError(t), std::sqrt(2.0f) * f / norm, 1e-4f * f / norm);
}

TEST(Probe, RejectsBadShapes) {
    EXPECT_THROW(Probe(SphereProbe{{0, 0, 0}, -1}, Selection()), std::invalid_argument);
    EXPECT_THROW(Probe(SphereProbe{{0, 0, 0}, NAN}, Selection()), std::invalid_argument);
    EXPECT_THROW(Probe(DiscProbe{{0, 0, 0}, {0, 0, 0}, 1}, Selection()), std::invalid_argument);
    EXPECT_THROW(Probe(SphereProbe{{0, 0, 0}, 1}, Selection(), 2), std::invalid_argument);
}

} // namespace
} // namespace ls
