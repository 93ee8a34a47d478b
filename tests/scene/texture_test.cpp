// Tests of Texture::sample (bilinear, glTF wrap modes; engine/scene/scene.h).
#include "scene/scene.h"

#include <cmath>
#include <gtest/gtest.h>

namespace ls {
namespace {

// A one-row texture whose red channel holds `values` (green = 1 - red, blue 0, alpha 1).
Texture row(std::vector<float> values, TextureWrap wrap) {
    Texture t;
    t.width = static_cast<int>(values.size());
    t.height = 1;
    t.wrapS = wrap;
    t.wrapT = wrap;
    for (const float v : values) {
        t.rgba.insert(t.rgba.end(), {v, 1 - v, 0, 1});
    }
    return t;
}

TEST(Texture, SampleIsBilinearBetweenTexelCentres) {
    Texture t;
    t.width = 2;
    t.height = 2;
    t.rgba = {0, 0, 0, 1, 1, 0, 0, 1,  // top row: black, red
              0, 1, 0, 1, 1, 1, 0, 1}; // bottom row: green, yellow
    const Texture::Sample centre = t.sample({0.5f, 0.5f});
    EXPECT_FLOAT_EQ(centre.r, 0.5f);
    EXPECT_FLOAT_EQ(centre.g, 0.5f);
    EXPECT_FLOAT_EQ(centre.b, 0.0f);
    EXPECT_FLOAT_EQ(centre.a, 1.0f);
    const Texture::Sample topLeft = t.sample({0.25f, 0.25f}); // exactly texel (0, 0)
    EXPECT_FLOAT_EQ(topLeft.r, 0.0f);
    EXPECT_FLOAT_EQ(topLeft.g, 0.0f);
    const Texture::Sample bottomRight = t.sample({0.75f, 0.75f});
    EXPECT_FLOAT_EQ(bottomRight.r, 1.0f);
    EXPECT_FLOAT_EQ(bottomRight.g, 1.0f);
}

TEST(Texture, WrapModes) {
    // Texel centres at u = 0.125, 0.375, 0.625, 0.875.
    const std::vector<float> values = {0.0f, 0.25f, 0.5f, 1.0f};
    const Texture repeat = row(values, TextureWrap::Repeat);
    EXPECT_FLOAT_EQ(repeat.sample({1.125f, 0.5f}).r, 0.0f);
    EXPECT_FLOAT_EQ(repeat.sample({-0.125f, 0.5f}).r, 1.0f);
    EXPECT_FLOAT_EQ(repeat.sample({0.0f, 0.5f}).r, 0.5f); // halfway between last and first

    const Texture clamp = row(values, TextureWrap::ClampToEdge);
    EXPECT_FLOAT_EQ(clamp.sample({-3.0f, 0.5f}).r, 0.0f);
    EXPECT_FLOAT_EQ(clamp.sample({0.0f, 0.5f}).r, 0.0f);
    EXPECT_FLOAT_EQ(clamp.sample({7.0f, 0.5f}).r, 1.0f);

    const Texture mirror = row(values, TextureWrap::MirroredRepeat);
    EXPECT_FLOAT_EQ(mirror.sample({1.125f, 0.5f}).r, 1.0f); // mirrored: last texel first
    EXPECT_FLOAT_EQ(mirror.sample({1.875f, 0.5f}).r, 0.0f);
    EXPECT_FLOAT_EQ(mirror.sample({-0.125f, 0.5f}).r, 0.0f);
    EXPECT_FLOAT_EQ(mirror.sample({2.125f, 0.5f}).r, 0.0f);
}

TEST(Texture, SampleSurvivesNonFiniteAndHugeCoordinates) {
    const Texture t = row({0.0f, 1.0f}, TextureWrap::Repeat);
    for (const float u : {NAN, INFINITY, -INFINITY, 1e30f, -1e30f}) {
        const Texture::Sample s = t.sample({u, u});
        EXPECT_TRUE(std::isfinite(s.r)) << u;
        EXPECT_GE(s.r, 0.0f);
        EXPECT_LE(s.r, 1.0f);
    }
    const Texture empty;
    EXPECT_EQ(empty.sample({0.5f, 0.5f}).a, 0.0f);
}

} // namespace
} // namespace ls
