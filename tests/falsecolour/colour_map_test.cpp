// Colour maps: published endpoints, monotonic CIE L* where the map promises it, names.
#include "falsecolour/colour_map.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace ls {
namespace {

float linearToSrgb(float c) {
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

// CIE L* of linear sRGB (D65): Y is the middle row of the sRGB -> XYZ matrix.
float lightness(Rgb c) {
    const float y = 0.2126729f * c.x + 0.7151522f * c.y + 0.0721750f * c.z;
    constexpr float epsilon = 216.0f / 24389.0f, kappa = 24389.0f / 27.0f;
    return y > epsilon ? 116.0f * std::cbrt(y) - 16.0f : kappa * y;
}

struct Endpoints {
    ColourMapId map;
    Rgb low, high; // published sRGB colours at t = 0 and t = 1
    float tolerance;
};

TEST(ColourMap, EndpointsMatchPublishedValues) {
    const Endpoints cases[] = {
        {ColourMapId::Rainbow, {0, 0, 1}, {1, 0, 0}, 1e-5f},
        {ColourMapId::HeatedBody, {0, 0, 0}, {1, 1, 1}, 1e-5f},
        {ColourMapId::Locs, {0, 0, 0}, {1, 1, 1}, 1e-5f},
        {ColourMapId::Hue, {1, 0, 0}, {1, 0, 1}, 1e-5f},
        // matplotlib's table; the polynomial fit is within 0.015.
        {ColourMapId::Viridis,
         {0.267004f, 0.004874f, 0.329415f},
         {0.993248f, 0.906157f, 0.143936f},
         0.015f},
        // Google's table; the published polynomial fit is off by up to 0.13 at the ends.
        {ColourMapId::Turbo, {0.18995f, 0.07176f, 0.23217f}, {0.47960f, 0.01583f, 0.01055f}, 0.13f},
    };
    for (const Endpoints& e : cases) {
        SCOPED_TRACE(std::string(colourMapName(e.map)));
        for (const auto& [t, expected] : {std::pair{0.0f, e.low}, std::pair{1.0f, e.high}}) {
            const Rgb c = sampleColourMap(e.map, t);
            for (int i = 0; i < 3; ++i)
                EXPECT_NEAR(linearToSrgb(c[i]), expected[i], e.tolerance) << "t=" << t;
        }
    }
}

TEST(ColourMap, LightnessRisesMonotonically) {
    for (const ColourMapId map :
         {ColourMapId::Locs, ColourMapId::HeatedBody, ColourMapId::Viridis}) {
        SCOPED_TRACE(std::string(colourMapName(map)));
        float previous = -1.0f;
        for (int i = 0; i < 256; ++i) {
            const float l = lightness(sampleColourMap(map, float(i) / 255.0f));
            EXPECT_GT(l, previous) << "sample " << i;
            previous = l;
        }
    }
}

TEST(ColourMap, LocsLightnessIsLinear) {
    for (int i = 0; i < 256; ++i) {
        const float t = float(i) / 255.0f;
        EXPECT_NEAR(lightness(sampleColourMap(ColourMapId::Locs, t)), 100.0f * t, 0.05f);
    }
}

TEST(ColourMap, HueMapsHaveDistinctEndpoints) {
    for (const ColourMapId map : {ColourMapId::Turbo, ColourMapId::Rainbow, ColourMapId::Hue}) {
        const Rgb d = sampleColourMap(map, 0.0f) - sampleColourMap(map, 1.0f);
        EXPECT_GT(std::sqrt(dot(d, d)), 0.2f) << colourMapName(map);
    }
}

TEST(ColourMap, ClampsInRangeAndMarksNoData) {
    for (const ColourMapId map : allColourMaps()) {
        SCOPED_TRACE(std::string(colourMapName(map)));
        for (int i = 0; i <= 256; ++i) {
            const Rgb c = sampleColourMap(map, float(i) / 256.0f);
            EXPECT_GE(std::min({c.x, c.y, c.z}), 0.0f);
            EXPECT_LE(maxComponent(c), 1.0f);
        }
        const Rgb low = sampleColourMap(map, 0.0f), high = sampleColourMap(map, 1.0f);
        EXPECT_EQ(length(sampleColourMap(map, -3.0f) - low), 0.0f);
        EXPECT_EQ(length(sampleColourMap(map, 7.0f) - high), 0.0f);
        EXPECT_EQ(length(sampleColourMap(map, NAN) - noDataColour()), 0.0f);
    }
    EXPECT_NEAR(linearToSrgb(noDataColour().y), 0.5f, 1e-5f);
}

TEST(ColourMap, NamesRoundTripAndBadNamesThrow) {
    for (const ColourMapId map : allColourMaps())
        EXPECT_EQ(parseColourMap(colourMapName(map)), map);
    EXPECT_EQ(allColourMaps().size(), 6u);
    try {
        parseColourMap("jet");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("jet"), std::string::npos);
        for (const ColourMapId map : allColourMaps())
            EXPECT_NE(what.find(std::string(colourMapName(map))), std::string::npos) << what;
    }
    EXPECT_THROW(parseColourMap(""), std::invalid_argument);
    EXPECT_THROW(parseColourMap("Viridis"), std::invalid_argument);
}

} // namespace
} // namespace ls
