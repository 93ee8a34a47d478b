// The ray-marched volume preview: one segment deposited along a column of voxels seen end-on
// gives radiance x chord length in the pixel looking down the column and exactly nothing in its
// neighbours; oblique rays through a rotated box match an independent fine-step integration;
// the image does not depend on the thread count.
#include "core/thread_pool.h"
#include "core/units.h"
#include "inspect/volume_preview.h"
#include "sppm/camera_rays.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

// A pass holding one photon path of one segment a -> b carrying `flux`.
SegmentBatch oneSegment(Vec3 a, Vec3 b, Rgb flux) {
    SegmentBatch batch;
    batch.photonCount = 1;
    PhotonBlock block;
    block.photonCount = 1;
    PathVertex start, end;
    start.position = a, start.flux = flux, start.depth = 0;
    start.history.push(Event::Emission);
    end.position = b, end.flux = flux, end.depth = 1, end.end = kPathEscaped;
    end.history = start.history;
    block.vertices = {start, end};
    batch.blocks.push_back(block);
    return batch;
}

Camera lookingDown(Vec3 position, float yfov) {
    Camera camera;
    camera.position = position;
    camera.forward = {0, 0, -1};
    camera.up = {0, 1, 0};
    camera.yfov = yfov;
    return camera;
}

TEST(VolumePreview, PixelDownAColumnSeesRadianceTimesChordLengthAndItsNeighboursNothing) {
    constexpr int n = 32;
    constexpr float density = 2.0f, voxel = 2.0f / n; // unit box: 1/16 m voxels
    const VolumeBox box;                              // centre 0, half extents 1
    Volume volume(box, {n, density}, Selection());
    const Vec3 column = volume.voxelCentre(20, 12, 0);
    const Rgb flux{1.0f, 0.5f, 0.25f};
    ThreadPool pool(2);
    volume.consume(oneSegment({column.x, column.y, -3}, {column.x, column.y, 3}, flux), pool);

    // 33 x 33 pixels, one ray each: the centre pixel's ray runs exactly down the column.
    const Image image = renderVolumePreview(volume, box, lookingDown({column.x, column.y, 5}, 0.3f),
                                            {33, 33, 1}, pool);
    // Each voxel of the column holds flux x density x voxel, i.e. radiance
    // flux x density / (4 pi voxel^2); the ray spends 2 m in the box.
    const Rgb expected = flux * (density * 2.0f / (4.0f * kPi * voxel * voxel));
    const Rgb centre = image.at(16, 16);
    EXPECT_NEAR(centre.x / expected.x, 1.0f, 1e-4f);
    EXPECT_NEAR(centre.y / expected.y, 1.0f, 1e-4f);
    EXPECT_NEAR(centre.z / expected.z, 1.0f, 1e-4f);
    for (int y = 0; y < 33; ++y) {
        for (int x = 0; x < 33; ++x) {
            if (x != 16 || y != 16) {
                ASSERT_EQ(image.at(x, y).x, 0.0f) << "pixel " << x << "," << y << " misses it";
            }
        }
    }
}

// Radiance along a ray by fine steps, with the voxel of each sample found from the box axes.
Rgb integrateByFineSteps(const Volume& volume, const VolumeBox& box, const Ray& ray, float far) {
    constexpr int kSteps = 200000; // 0.04 mm
    const int n = volume.resolution();
    const float step = far / kSteps;
    Rgb sum;
    for (int i = 0; i < kSteps; ++i) {
        const Vec3 d = ray.origin + ray.direction * ((float(i) + 0.5f) * step) - box.centre;
        int c[3];
        bool inside = true;
        for (int a = 0; a < 3; ++a) {
            const float u = (dot(d, box.axes[a]) + box.halfExtent[a]) / (2 * box.halfExtent[a]);
            inside = inside && u >= 0 && u < 1;
            c[a] = int(u * float(n));
        }
        if (inside) {
            sum += volume.radiance(volume.index(c[0], c[1], c[2])) * step;
        }
    }
    return sum;
}

TEST(VolumePreview, ObliqueRaysThroughARotatedBoxMatchAFineStepIntegral) {
    const float c = std::cos(0.6f), s = std::sin(0.6f);
    VolumeBox box;
    box.centre = {0.2f, -0.1f, 0};
    box.halfExtent = {0.9f, 0.6f, 0.8f};
    box.axes[0] = {c, 0, -s}, box.axes[1] = {0, 1, 0}, box.axes[2] = {s, 0, c};
    Volume volume(box, {32, 1.0f}, Selection());
    ThreadPool pool(2);
    // A lattice of slanted segments across the box, one pass.
    SegmentBatch batch;
    for (int i = 0; i < 16; ++i) {
        for (int j = 0; j < 16; ++j) {
            const float u = float(i) / 15.0f, v = float(j) / 15.0f;
            const SegmentBatch one =
                oneSegment({-2, -0.8f + 1.6f * u, -0.9f + 1.7f * v},
                           {2, -0.6f + 1.3f * v, 0.9f - 1.8f * u}, {1 + u, 1, 2 - v});
            batch.blocks.push_back(one.blocks.front());
        }
    }
    volume.consume(batch, pool);

    const Camera camera = lookingDown({0.3f, 0.1f, 4}, 0.45f);
    const Image image = renderVolumePreview(volume, box, camera, {24, 18, 1}, pool);
    const CameraRays rays(camera, 24, 18);
    double peak = 0;
    int lit = 0;
    for (int y = 0; y < 18; ++y) {
        for (int x = 0; x < 24; ++x) {
            const Rgb reference =
                integrateByFineSteps(volume, box, rays.ray(float(x) + 0.5f, float(y) + 0.5f), 8);
            const Rgb marched = image.at(x, y);
            peak = std::max(peak, double(reference.y));
            lit += reference.y > 0 ? 1 : 0;
            // The fine steps misplace up to half a step at each voxel boundary, which matters
            // where a ray only grazes a lit voxel: 0.3 % at worst here, 2 % with 5x coarser steps.
            EXPECT_NEAR(marched.x, reference.x, 0.01f * reference.x + 1e-3f) << x << "," << y;
            EXPECT_NEAR(marched.z, reference.z, 0.01f * reference.z + 1e-3f) << x << "," << y;
        }
    }
    EXPECT_GT(lit, 150) << "of 432 pixels";
    EXPECT_GT(peak, 1.0);
}

TEST(VolumePreview, SameImageForAnyThreadCountAndSubSamplesAverage) {
    const VolumeBox box;
    Volume volume(box, {32, 1.0f}, Selection());
    ThreadPool one(1), two(2);
    volume.consume(oneSegment({-2, -0.3f, 0.2f}, {2, 0.4f, -0.1f}, {1, 1, 1}), one);
    const Camera camera = lookingDown({0, 0, 4}, 0.7f);
    const Image a = renderVolumePreview(volume, box, camera, {40, 30, 2}, one);
    const Image b = renderVolumePreview(volume, box, camera, {40, 30, 2}, two);
    EXPECT_EQ(a.data, b.data);
    double sum = 0;
    for (float v : a.data) {
        ASSERT_GE(v, 0.0f);
        sum += v;
    }
    EXPECT_GT(sum, 0.0);
    EXPECT_THROW(renderVolumePreview(volume, box, camera, {0, 30, 2}, one), std::invalid_argument);
}

} // namespace
} // namespace ls
