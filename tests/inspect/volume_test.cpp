// The voxel volume: exact deposition of one known segment (flux x density x length, only in the
// voxels it crosses), a spot light's cone of light and nothing outside it, selections.
#include "core/units.h"
#include "inspect/volume.h"
#include "scene/demo_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

VolumeBox rotatedBox() {
    const float c = std::cos(0.5f), s = std::sin(0.5f); // 0.5 rad about +Z
    VolumeBox box;
    box.centre = {0.1f, -0.2f, 0.05f};
    box.halfExtent = {1.0f, 0.8f, 0.6f};
    box.axes[0] = {c, s, 0};
    box.axes[1] = {-s, c, 0};
    box.axes[2] = {0, 0, 1};
    return box;
}

bool insideBox(const VolumeBox& box, Vec3 p) {
    const Vec3 d = p - box.centre;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(dot(d, box.axes[a])) > box.halfExtent[a]) {
            return false;
        }
    }
    return true;
}

TEST(Volume, OneSegmentDepositsFluxTimesDensityTimesLengthInTheVoxelsItCrosses) {
    const VolumeBox box = rotatedBox();
    Volume volume(box, {32, 2.5f}, Selection());
    const Vec3 a{-3, 0.2f, 0.1f}, b{3, -0.5f, 0.3f};
    const Rgb flux{1.0f, 0.5f, 0.25f};
    volume.deposit(a, b, flux);

    // Length inside the box by dense sampling (the DDA must match it up to the sampling step).
    constexpr int kSamples = 200000;
    int inside = 0;
    std::vector<char> crossed(size_t(32 * 32 * 32), 0);
    for (int i = 0; i < kSamples; ++i) {
        const Vec3 p = a + (b - a) * ((float(i) + 0.5f) / kSamples);
        if (!insideBox(box, p)) {
            continue;
        }
        ++inside;
        const Vec3 d = p - box.centre;
        int c[3];
        for (int k = 0; k < 3; ++k) {
            c[k] = std::clamp(
                int((dot(d, box.axes[k]) + box.halfExtent[k]) / (box.halfExtent[k] / 16)), 0, 31);
        }
        crossed[volume.index(c[0], c[1], c[2])] = 1;
    }
    const double length = double(inside) / kSamples * double(ls::length(b - a));
    double sum[3] = {};
    for (size_t v = 0; v < crossed.size(); ++v) {
        const Rgb d = volume.deposited(v);
        sum[0] += d.x, sum[1] += d.y, sum[2] += d.z;
        if (crossed[v]) {
            EXPECT_GT(d.x, 0.0f) << "voxel " << v << " is crossed";
        } else {
            // A voxel the samples missed may only be grazed (a sliver shorter than the step).
            EXPECT_LT(d.x, 2.5 * 6.0 / kSamples * 2) << "voxel " << v << " is not crossed";
        }
    }
    const double step = ls::length(b - a) / kSamples;
    EXPECT_NEAR(sum[0], 1.0 * 2.5 * length, 2.5 * 2 * step);
    // And exactly, against the slab-clipped length computed in double precision.
    double t0 = 0, t1 = 1;
    for (int k = 0; k < 3; ++k) {
        const double pa = dot(a - box.centre, box.axes[k]), pb = dot(b - box.centre, box.axes[k]);
        double lo = (-box.halfExtent[k] - pa) / (pb - pa),
               hi = (box.halfExtent[k] - pa) / (pb - pa);
        if (lo > hi) {
            std::swap(lo, hi);
        }
        t0 = std::max(t0, lo), t1 = std::min(t1, hi);
    }
    const double exact = 2.5 * (t1 - t0) * double(ls::length(b - a));
    EXPECT_NEAR(sum[0] / exact, 1.0, 1e-5) << "flux x density x length, up to float rounding";
    EXPECT_NEAR(sum[1] / sum[0], 0.5, 1e-5);
    EXPECT_NEAR(sum[2] / sum[0], 0.25, 1e-5);
}

TEST(Volume, SegmentsMissingTheBoxDepositNothing) {
    Volume volume(rotatedBox(), {32, 1.0f}, Selection());
    volume.deposit({5, 5, 5}, {6, 5, 5}, {1, 1, 1});
    volume.deposit({-5, 3, 0}, {5, 3, 0}, {1, 1, 1});
    for (size_t v = 0; v < size_t(32 * 32 * 32); ++v) {
        ASSERT_EQ(volume.count(v), 0u);
    }
}

TEST(Volume, SpotLightFillsItsConeAndNothingElse) {
    constexpr float kInner = 0.2f, kOuter = 0.25f;
    GltfBuilder b("spot");
    const int black = b.addMaterial(MaterialDesc::lambert("black", {0, 0, 0}));
    b.addMeshNode("floor", mesh::quad({-5, 0, 5}, {10, 0, 0}, {0, 0, -10}), black);
    const Vec3 lamp{0, 2, 0};
    b.addSpotLight("spot", lamp, {0, -1, 0}, 50.0f, kInner, kOuter);
    test::TracedScene traced(test::loadBuilt(b, "spot"), 2);
    VolumeBox box;
    box.centre = {0, 1, 0};
    Volume volume(box, {32, 1.0f}, Selection());
    SegmentBatch batch;
    for (uint32_t pass = 0; pass < 2; ++pass) {
        traced.tracer.trace(pass, 200'000, batch);
        volume.consume(batch, traced.pool);
    }
    const float halfDiagonal = std::sqrt(3.0f) * (1.0f / 32);
    int lit = 0, dark = 0;
    for (int z = 0; z < 32; ++z) {
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 32; ++x) {
                const Vec3 c = volume.voxelCentre(x, y, z);
                const Vec3 d = c - lamp;
                const float distance = length(d);
                if (distance < 0.3f) {
                    continue;
                }
                const float angle = std::acos(std::clamp(-d.y / distance, -1.0f, 1.0f));
                const float margin = std::asin(std::min(1.0f, halfDiagonal / distance));
                const size_t v = volume.index(x, y, z);
                if (angle > kOuter + margin) {
                    ASSERT_EQ(volume.count(v), 0u)
                        << "outside the cone at " << c.x << "," << c.y << "," << c.z;
                    ++dark;
                } else if (angle < kInner - margin) {
                    ASSERT_GT(volume.count(v), 0u)
                        << "inside the cone at " << c.x << "," << c.y << "," << c.z;
                    ++lit;
                }
            }
        }
    }
    EXPECT_GT(lit, 100);
    EXPECT_GT(dark, 10000);
}

TEST(Volume, CausticSelectionHoldsOnlyPartOfTheLight) {
    test::TracedScene traced(test::loadBuilt(makeCornellBox(CornellLight::Area, 64, 32), "cornell"),
                             2);
    VolumeBox box;
    box.centre = {0, 1, 0};
    Volume all(box, {32, 1.0f}, Selection()),
        caustic(box, {32, 1.0f}, Selection::preset("caustic"));
    SegmentBatch batch;
    traced.tracer.trace(0, 100'000, batch);
    all.consume(batch, traced.pool);
    caustic.consume(batch, traced.pool);
    double a = 0, c = 0;
    for (size_t v = 0; v < size_t(32 * 32 * 32); ++v) {
        a += all.deposited(v).y;
        c += caustic.deposited(v).y;
        ASSERT_LE(caustic.count(v), all.count(v));
    }
    EXPECT_GT(c, 0.0);
    EXPECT_LT(c, 0.5 * a);
}

TEST(Volume, RejectsBadSettings) {
    VolumeBox box;
    EXPECT_THROW(Volume(box, {16, 1.0f}, Selection()), std::invalid_argument);
    EXPECT_THROW(Volume(box, {64, 0.0f}, Selection()), std::invalid_argument);
    box.halfExtent = {1, 0, 1};
    EXPECT_THROW(Volume(box, {64, 1.0f}, Selection()), std::invalid_argument);
    box.halfExtent = {1, 1, 1};
    box.axes[1] = {1, 0, 0};
    EXPECT_THROW(Volume(box, {64, 1.0f}, Selection()), std::invalid_argument);
}

} // namespace
} // namespace ls
