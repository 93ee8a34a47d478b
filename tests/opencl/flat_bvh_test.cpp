// The flat BVH against Embree: the same closest hits for random rays through a room of spheres,
// and a tree whose every node bounds its subtree.
#include "accel/flat_bvh.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

class FlatBvhTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        scene_ = new Scene(test::loadBuilt(test::largeTriangleScene(20000), "room"));
    }
    static void TearDownTestSuite() { delete scene_; }
    static Scene* scene_;
};
Scene* FlatBvhTest::scene_ = nullptr;

TEST_F(FlatBvhTest, HoldsEveryTriangleOnceAndNodesBoundTheirTriangles) {
    const FlatBvh bvh(*scene_);
    ASSERT_EQ(bvh.triangles().size(), scene_->triangleCount());
    std::vector<int> seen(scene_->triangleCount());
    std::vector<size_t> first(scene_->shapes.size() + 1);
    for (size_t s = 0; s < scene_->shapes.size(); ++s) {
        first[s + 1] = first[s] + scene_->shapes[s].triangleCount();
    }
    for (const FlatTriangle& t : bvh.triangles()) {
        ++seen[first[t.shape] + t.triangle];
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(seen.size()));
    for (const FlatBvhNode& node : bvh.nodes()) {
        if (node.count == 0) {
            continue;
        }
        for (uint32_t i = node.link; i < node.link + node.count; ++i) {
            const FlatTriangle& t = bvh.triangles()[i];
            for (int a = 0; a < 3; ++a) {
                for (const float p : {t.v0[a], t.v0[a] + t.e1[a], t.v0[a] + t.e2[a]}) {
                    EXPECT_GE(p, node.lo[a] - 1e-4f);
                    EXPECT_LE(p, node.hi[a] + 1e-4f);
                }
            }
        }
    }
    EXPECT_LE(bvh.depth(), FlatBvh::kMaxDepth);
}

TEST_F(FlatBvhTest, AgreesWithEmbreeOnRandomRays) {
    const Accel accel(*scene_);
    const FlatBvh bvh(*scene_);
    Rng rng(7, 1);
    constexpr int kRays = 20000;
    int sameTriangle = 0, bothMiss = 0, disagree = 0;
    for (int i = 0; i < kRays; ++i) {
        // Origins inside the room and beyond its walls, directions uniform on the sphere.
        const Vec3 o{rng.uniform() * 24 - 12, rng.uniform() * 7 - 1, rng.uniform() * 24 - 12};
        const Ray ray{o, sampleUniformSphere(rng.uniform(), rng.uniform()), 1e-4f, INFINITY};
        Hit embree, flat;
        const bool a = accel.intersect(ray, embree);
        const bool b = bvh.intersect(ray, flat);
        if (!a && !b) {
            ++bothMiss;
        } else if (a && b && embree.shape == flat.shape && embree.triangle == flat.triangle) {
            ++sameTriangle;
            EXPECT_NEAR(flat.t, embree.t, 1e-4f * std::max(1.0f, embree.t));
            EXPECT_NEAR(flat.u, embree.u, 1e-3f);
            EXPECT_NEAR(flat.v, embree.v, 1e-3f);
            EXPECT_GT(dot(normalize(flat.ng), normalize(embree.ng)), 0.9999f);
        } else if (a && b) {
            // A ray through a shared edge may take either triangle: same distance.
            EXPECT_NEAR(flat.t, embree.t, 1e-4f * std::max(1.0f, embree.t));
            ++disagree;
        } else {
            ++disagree;
            ADD_FAILURE() << "one BVH hit and the other missed, ray " << i;
        }
    }
    EXPECT_GT(sameTriangle, kRays / 2) << "most rays hit something in the closed room";
    EXPECT_LE(disagree, kRays / 1000) << "edge cases only";
    EXPECT_EQ(sameTriangle + bothMiss + disagree, kRays);
}

} // namespace
} // namespace ls
