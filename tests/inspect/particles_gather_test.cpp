// The particles' gather through their cell grid finds what a brute-force search of every segment
// against every particle finds: each particle's velocity follows the flux-weighted direction of
// the segments passing within its radius. It sums photon block by photon block, so the flow is
// the same bit for bit on any thread count.
#include "inspect/particles.h"
#include "scene/demo_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>
#include <map>

namespace ls {
namespace {

float distanceToSegment(Vec3 c, Vec3 a, Vec3 b) {
    const Vec3 ab = b - a;
    const float t = std::clamp(dot(c - a, ab) / dot(ab, ab), 0.0f, 1.0f);
    return length(a + ab * t - c);
}

TEST(ParticlesGather, VelocitiesFollowABruteForceGather) {
    test::TracedScene traced(test::loadBuilt(makeCornellBox(CornellLight::Area, 32, 16), "cornell"),
                             2);
    ParticleEmitter emitter;
    emitter.centre = {0, 1, 0};
    emitter.radius = 0.4f;
    emitter.spawnPerStep = 300;
    emitter.maxParticles = 300;
    emitter.particleRadius = 0.07f;
    emitter.speed = 0.001f;
    ParticleField field(traced.accel, emitter, Selection());
    std::map<uint32_t, Vec3> positions;
    for (const Particle& p : field.particles()) {
        positions[p.id] = p.position;
    }
    SegmentBatch batch;
    traced.tracer.trace(0, 16'000, batch);
    field.consume(batch, traced.pool);
    field.step();
    int checked = 0;
    for (const Particle& p : field.particles()) {
        if (!positions.count(p.id)) {
            continue; // spawned by the step
        }
        const Vec3 c = positions[p.id];
        Vec3 sum{};
        double nearest = INFINITY; // of the segments that count, how close to the radius
        batch.forEachSegment([&](const Segment& s) {
            const float d = distanceToSegment(c, s.start(), s.end());
            if (d <= emitter.particleRadius && length(s.end() - s.start()) > 0) {
                sum += normalize(s.end() - s.start()) * luminance(s.flux());
            }
            nearest = std::min(nearest, std::abs(double(d) - emitter.particleRadius));
        });
        if (nearest < 1e-5) {
            continue; // a segment grazes the sphere: rounding may count it either way
        }
        if (length(sum) == 0) {
            EXPECT_EQ(length(p.velocity), 0.0f) << "particle " << p.id << " reached by nothing";
            continue;
        }
        EXPECT_GT(dot(normalize(p.velocity), normalize(sum)), 1 - 1e-5f) << "particle " << p.id;
        EXPECT_NEAR(length(p.velocity), emitter.speed, 1e-6f);
        ++checked;
    }
    EXPECT_GT(checked, 250);
}

TEST(ParticlesGather, FlowIsTheSameOnAnyThreadCount) {
    const Scene scene = test::loadBuilt(makeCornellBox(CornellLight::Area, 32, 16), "cornell");
    ParticleEmitter emitter;
    emitter.centre = {0, 1, 0};
    emitter.radius = 0.4f;
    emitter.spawnPerStep = 100;
    emitter.particleRadius = 0.05f;
    emitter.speed = 0.02f;
    std::vector<std::vector<Particle>> flows;
    for (unsigned threads : {1u, 3u}) {
        test::TracedScene traced(scene, threads);
        ParticleField field(traced.accel, emitter, Selection());
        SegmentBatch batch;
        for (uint32_t step = 0; step < 4; ++step) {
            traced.tracer.trace(step, 16'000, batch);
            field.consume(batch, traced.pool);
            field.step();
        }
        flows.push_back(field.particles());
    }
    ASSERT_EQ(flows[0].size(), flows[1].size());
    ASSERT_GT(flows[0].size(), 200u);
    for (size_t i = 0; i < flows[0].size(); ++i) {
        const Particle &a = flows[0][i], &b = flows[1][i];
        ASSERT_EQ(a.id, b.id);
        ASSERT_TRUE(a.position.x == b.position.x && a.position.y == b.position.y &&
                    a.position.z == b.position.z)
            << "particle " << a.id;
    }
}

} // namespace
} // namespace ls
