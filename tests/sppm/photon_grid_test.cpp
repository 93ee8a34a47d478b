// The photon hash grid finds exactly the deposits a brute-force search finds, each once, and
// ignores escaped photons.
#include "core/rng.h"
#include "sppm/photon_grid.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

SegmentBatch randomBatch(int photons, Rng& rng) {
    SegmentBatch batch;
    batch.photonCount = uint64_t(photons);
    PhotonBlock block;
    block.photonCount = uint32_t(photons);
    for (int i = 0; i < photons; ++i) {
        PathVertex start, end;
        start.position = {0, 5, 0};
        end.position = {rng.uniform() * 4 - 2, rng.uniform() * 4 - 2, rng.uniform() * 4 - 2};
        end.depth = 1;
        end.flux = {1, 1, 1};
        end.photon = uint32_t(i);
        end.end = i % 10 == 0 ? kPathEscaped : kPathAbsorbed;
        block.vertices.push_back(start);
        block.vertices.push_back(end);
    }
    batch.blocks.push_back(block);
    return batch;
}

TEST(PhotonGrid, MatchesBruteForceSearch) {
    Rng rng(3, 3);
    const SegmentBatch batch = randomBatch(20000, rng);
    const float radius = 0.15f;
    PhotonGrid grid;
    grid.build(batch, radius, Selection());
    EXPECT_EQ(grid.size(), 18000u) << "escaped photons are not deposits";
    for (int q = 0; q < 200; ++q) {
        const Vec3 p{rng.uniform() * 4 - 2, rng.uniform() * 4 - 2, rng.uniform() * 4 - 2};
        size_t expected = 0;
        batch.forEachSegment([&](const Segment& s) {
            const Vec3 d = s.end() - p;
            expected += s.pathEnd() != kPathEscaped && dot(d, d) <= radius * radius;
        });
        size_t found = 0;
        grid.forEachNear(p, [&](const PhotonDeposit& d) {
            const Vec3 v = d.position - p;
            ASSERT_LE(dot(v, v), radius * radius);
            ++found;
        });
        ASSERT_EQ(found, expected) << "query " << q;
    }
}

} // namespace
} // namespace ls
