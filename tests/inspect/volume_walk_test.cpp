// The volume's four-lane walk, cut into slabs of z layers where the threads' shares of the work
// meet: consume() over 1, 2 and 3 threads holds what one deposit() per selected segment holds
// (counts exactly, deposits to the rounding of their order), and is bit for bit the same on every
// run with the same thread count.
#include "inspect/volume.h"
#include "scene/demo_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

constexpr int kResolution = 32;
constexpr size_t kVoxels = size_t(kResolution) * kResolution * kResolution;

VolumeBox boxAround(const Scene& scene) {
    VolumeBox box;
    box.centre = scene.bounds.centre();
    box.halfExtent = scene.bounds.extent() * 0.4f; // some segments end outside, some miss it
    return box;
}

TEST(VolumeWalk, ConsumeOnAnyThreadCountMatchesOneDepositPerSegment) {
    const Scene scene = test::loadBuilt(makeCornellBox(CornellLight::Area, 32, 16), "cornell");
    const VolumeBox box = boxAround(scene);
    SegmentBatch batch;
    test::TracedScene(scene, 2).tracer.trace(0, 20'000, batch);
    Volume reference(box, {kResolution, 2.0f}, Selection());
    batch.forEachSegment(
        [&](const Segment& s) { reference.deposit(s.start(), s.end(), s.flux()); });
    for (unsigned threads : {1u, 2u, 3u}) {
        test::TracedScene traced(scene, threads);
        Volume volume(box, {kResolution, 2.0f}, Selection());
        volume.consume(batch, traced.pool);
        uint64_t photons = 0;
        for (size_t v = 0; v < kVoxels; ++v) {
            ASSERT_EQ(volume.count(v), reference.count(v)) << threads << " threads, voxel " << v;
            photons += volume.count(v);
            const Rgb expected = reference.deposited(v), actual = volume.deposited(v);
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(actual[c], expected[c], 1e-5f * expected[c] + 1e-12f)
                    << threads << " threads, voxel " << v;
            }
        }
        EXPECT_GT(photons, 100'000u);
    }
}

TEST(VolumeWalk, RepeatsBitForBitOnTheSameThreadCount) {
    const Scene scene = test::loadBuilt(makeCornellBox(CornellLight::Area, 32, 16), "cornell");
    test::TracedScene traced(scene, 2);
    Volume first(boxAround(scene), {kResolution, 1.0f}, Selection()),
        second(boxAround(scene), {kResolution, 1.0f}, Selection());
    SegmentBatch batch;
    for (uint32_t pass = 0; pass < 3; ++pass) {
        traced.tracer.trace(pass, 10'000, batch);
        first.consume(batch, traced.pool);
        second.consume(batch, traced.pool);
    }
    for (size_t v = 0; v < kVoxels; ++v) {
        ASSERT_EQ(first.count(v), second.count(v));
        const Rgb a = first.deposited(v), b = second.deposited(v);
        ASSERT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z) << "voxel " << v;
    }
}

} // namespace
} // namespace ls
