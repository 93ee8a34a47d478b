// The vectorised gather: a cell's neighbourhood in the photon grid holds every photon within the
// radius of any point of the cell, each once, and the image and irradiance repeat bit for bit over
// thread counts, on diffuse and glossy surfaces.
#include "core/rng.h"
#include "sppm/photon_grid.h"
#include "sppm/render_job.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(SppmGather, NeighbourhoodHoldsEveryPhotonWithinTheRadiusOnce) {
    Rng rng(7, 7);
    SegmentBatch batch;
    batch.photonCount = 30000;
    PhotonBlock block;
    block.photonCount = 30000;
    for (uint32_t i = 0; i < block.photonCount; ++i) {
        PathVertex start, end;
        start.position = {0, 5, 0};
        // Clustered near the origin, so that buckets and rows collide in the hash table.
        const float spread = i % 2 == 0 ? 0.3f : 3.0f;
        end.position = {(rng.uniform() - 0.5f) * spread, (rng.uniform() - 0.5f) * spread,
                        (rng.uniform() - 0.5f) * spread};
        end.depth = 1;
        end.flux = {1, 1, 1};
        end.photon = i;
        end.end = kPathAbsorbed;
        block.vertices.push_back(start);
        block.vertices.push_back(end);
    }
    batch.blocks.push_back(block);
    const float radius = 0.05f;
    PhotonGrid grid;
    grid.build(batch, radius, Selection());
    const PhotonColumns& d = grid.deposits();
    for (int q = 0; q < 300; ++q) {
        const Vec3 p{(rng.uniform() - 0.5f) * 0.4f, (rng.uniform() - 0.5f) * 0.4f,
                     (rng.uniform() - 0.5f) * 0.4f};
        PhotonGrid::Neighbourhood hood;
        grid.neighbourhood(p, hood);
        std::vector<int> seen(grid.size(), 0);
        for (int k = 0; k < hood.runCount; ++k) {
            ASSERT_LE(hood.runs[k].end, grid.size());
            for (uint32_t i = hood.runs[k].begin; i < hood.runs[k].end; ++i) {
                ++seen[i];
            }
        }
        for (size_t i = 0; i < grid.size(); ++i) {
            const Vec3 v = Vec3{d.x[i], d.y[i], d.z[i]} - p;
            ASSERT_LE(seen[i], 1) << "deposit " << i << " twice, query " << q;
            if (dot(v, v) <= radius * radius) {
                ASSERT_EQ(seen[i], 1) << "deposit " << i << " missing, query " << q;
            }
        }
    }
}

TEST(SppmGather, ImagesRepeatBitForBitOverThreadCounts) {
    GltfBuilder b = test::pointLightOverFloor(20, 2, 5, {0.6f, 0.6f, 0.6f});
    MaterialDesc glossy{.name = "glossy", .baseColor = {0.9f, 0.7f, 0.5f}, .roughness = 0.4f};
    b.addMeshNode("glossy", mesh::quad({0.3f, 0.01f, 1.5f}, {1.5f, 0, 0}, {0, 0, -3}),
                  b.addMaterial(glossy));
    const Scene scene = test::loadBuilt(b, "glossy and diffuse floor");
    std::vector<Image> images, irradiances;
    for (unsigned threads : {1u, 3u}) {
        ThreadPool pool(threads);
        RenderJob job(scene, test::smallRenderSettings(48, 50'000), pool);
        for (int i = 0; i < 3; ++i) {
            job.iterate();
        }
        images.push_back(job.image());
        irradiances.push_back(job.renderer().irradiance());
    }
    double sum = 0;
    for (size_t i = 0; i < images[0].data.size(); ++i) {
        ASSERT_EQ(images[0].data[i], images[1].data[i]) << "image value " << i;
        ASSERT_EQ(irradiances[0].data[i], irradiances[1].data[i]) << "irradiance value " << i;
        sum += images[0].data[i];
    }
    EXPECT_GT(sum, 0.0);
}

} // namespace
} // namespace ls
