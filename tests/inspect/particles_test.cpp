// Particle flow on photon passes of the paper's 16,000 photons: particles follow a directional
// light, are drawn to a point light in attract mode, follow a mirror's reflected beam with the
// caustic selection, and end at surfaces unless they follow reflections.
#include "inspect/particles.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

constexpr uint64_t kFramePhotons = 16000;

GltfBuilder floorScene(const MaterialDesc& floorMaterial) {
    GltfBuilder b("particles");
    b.addMeshNode("floor", mesh::quad({-5, 0, 5}, {10, 0, 0}, {0, 0, -10}),
                  b.addMaterial(floorMaterial));
    return b;
}

// Runs `steps` frames (trace a pass, gather, step) and returns the mean unit velocity of the
// particles that moved in the last frame, and how many are alive.
std::pair<Vec3, size_t> run(test::TracedScene& traced, ParticleField& field, int steps) {
    SegmentBatch batch;
    Vec3 mean{};
    for (int s = 0; s < steps; ++s) {
        traced.tracer.trace(uint32_t(s), kFramePhotons, batch);
        field.consume(batch, traced.pool);
        field.step();
    }
    for (const Particle& p : field.particles()) {
        if (length(p.velocity) > 0) {
            mean += normalize(p.velocity);
        }
    }
    return {normalize(mean), field.particles().size()};
}

ParticleEmitter emitterAt(Vec3 centre) {
    ParticleEmitter e;
    e.centre = centre;
    e.radius = 0.2f;
    e.spawnPerStep = 50;
    e.speed = 0.01f;
    e.particleRadius = 0.15f;
    return e;
}

TEST(Particles, FollowADirectionalLight) {
    GltfBuilder b = floorScene(MaterialDesc::lambert("black", {0, 0, 0}));
    const Vec3 sun = normalize(Vec3{0.3f, -1, 0.2f});
    b.addDirectionalLight("sun", sun, 1000.0f);
    test::TracedScene traced(test::loadBuilt(b, "sun"), 2);
    ParticleField field(traced.accel, emitterAt({0, 2, 0}), Selection());
    const auto [mean, alive] = run(traced, field, 5);
    EXPECT_GT(alive, 100u);
    EXPECT_GT(dot(mean, sun), 0.999f);
    for (const Particle& p : field.particles()) {
        EXPECT_LE(int(p.trail.size()), 32);
    }
}

TEST(Particles, AttractModeMovesTowardsAPointLight) {
    GltfBuilder b = floorScene(MaterialDesc::lambert("black", {0, 0, 0}));
    const Vec3 lamp{0, 3, 0};
    b.addPointLight("lamp", lamp, 100.0f);
    test::TracedScene traced(test::loadBuilt(b, "lamp"), 2);
    ParticleEmitter e = emitterAt({1, 1, 0});
    e.attract = true;
    ParticleField field(traced.accel, e, Selection());
    const auto [mean, alive] = run(traced, field, 4);
    EXPECT_GT(alive, 50u);
    EXPECT_GT(dot(mean, normalize(lamp - Vec3{1, 1, 0})), 0.99f);
}

TEST(Particles, CausticSelectionFollowsTheMirrorsBeam) {
    const Vec3 lamp{0, 2, 0}, at{0.5f, 1, 0};
    GltfBuilder b = floorScene(MaterialDesc::mirror("mirror"));
    b.addPointLight("lamp", lamp, 100.0f);
    test::TracedScene traced(test::loadBuilt(b, "mirror floor"), 2);
    // The mirror's reflected light comes from the lamp's image below the floor.
    const Vec3 reflected = normalize(at - Vec3{0, -2, 0});
    ParticleField caustic(traced.accel, emitterAt(at), Selection::preset("caustic"));
    const auto [mean, alive] = run(traced, caustic, 3);
    EXPECT_GT(alive, 50u);
    EXPECT_GT(dot(mean, reflected), 0.99f) << "upwards along the reflected beam";
    ParticleField all(traced.accel, emitterAt(at), Selection());
    EXPECT_LT(run(traced, all, 3).first.y, 0.0f)
        << "the brighter direct light wins without selection";
}

TEST(Particles, EndAtSurfacesUnlessTheyFollowReflections) {
    GltfBuilder b = floorScene(MaterialDesc::lambert("black", {0, 0, 0}));
    b.addDirectionalLight("sun", {0, -1, 0}, 1000.0f);
    test::TracedScene traced(test::loadBuilt(b, "sun"), 2);
    ParticleEmitter e = emitterAt({0, 0.3f, 0});
    e.speed = 0.2f;
    e.spawnPerStep = 40;
    e.lifetime = 1000;
    ParticleField ending(traced.accel, e, Selection());
    e.followReflections = true;
    ParticleField bouncing(traced.accel, e, Selection());
    const uint32_t spawnedAfterFirst = ending.spawned();
    run(traced, ending, 4);
    run(traced, bouncing, 4);
    // Four steps of 0.2 m from at most 0.5 m up reach the floor: the first particles are gone
    // unless they bounce.
    size_t firstEnding = 0, firstBouncing = 0;
    for (const Particle& p : ending.particles()) {
        firstEnding += p.id < spawnedAfterFirst;
    }
    for (const Particle& p : bouncing.particles()) {
        firstBouncing += p.id < spawnedAfterFirst;
        EXPECT_GE(p.position.y, 0.0f);
    }
    EXPECT_EQ(firstEnding, 0u);
    EXPECT_GT(firstBouncing, 0u);
}

TEST(Particles, RejectsBadEmitters) {
    GltfBuilder b = floorScene(MaterialDesc::lambert("black", {0, 0, 0}));
    b.addDirectionalLight("sun", {0, -1, 0}, 1.0f);
    test::TracedScene traced(test::loadBuilt(b, "sun"), 1);
    ParticleEmitter e = emitterAt({0, 1, 0});
    e.speed = 0;
    EXPECT_THROW(ParticleField(traced.accel, e, Selection()), std::invalid_argument);
    e = emitterAt({0, NAN, 0});
    EXPECT_THROW(ParticleField(traced.accel, e, Selection()), std::invalid_argument);
}

} // namespace
} // namespace ls
