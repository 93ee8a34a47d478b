// False-colour scale, legend and images: normalisation round trips, automatic ranges, nice ticks
// that match the image, contour-band edges, the legend image.
#include "falsecolour/false_colour.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>
#include <vector>

namespace ls {
namespace {

void expectSame(Rgb a, Rgb b) {
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.z, b.z);
}

TEST(FalseColourScale, LinearAndLogRoundTrips) {
    const FalseColourScale linear{false, -2.0f, 30.0f, 0};
    const FalseColourScale log{true, 0.05f, 2000.0f, 0};
    for (int i = 0; i <= 100; ++i) {
        const float t = float(i) / 100.0f;
        EXPECT_NEAR(linear.normalise(linear.denormalise(t)), t, 1e-6f);
        EXPECT_NEAR(log.normalise(log.denormalise(t)), t, 1e-6f);
        const float v = -2.0f + 32.0f * t;
        EXPECT_NEAR(linear.denormalise(linear.normalise(v)), v, 1e-5f);
        const float w = 0.05f * std::pow(40000.0f, t);
        EXPECT_NEAR(log.denormalise(log.normalise(w)), w, 1e-5f * w);
    }
    EXPECT_NEAR(log.normalise(10.0f), 0.5f, 1e-6f); // the geometric mean of 0.05 and 2000
    EXPECT_NEAR(linear.normalise(14.0f), 0.5f, 1e-6f);
    EXPECT_EQ(linear.normalise(-50.0f), 0.0f);
    EXPECT_EQ(log.normalise(1e6f), 1.0f);
    EXPECT_EQ(log.normalise(0.0f), 0.0f);
    EXPECT_EQ(log.normalise(-1.0f), 0.0f);
    EXPECT_TRUE(std::isnan(linear.normalise(NAN)));
    EXPECT_TRUE(std::isnan(log.normalise(INFINITY)));
}

TEST(FalseColourScale, ValidationRejectsBadRanges) {
    EXPECT_THROW((FalseColourScale{false, 1.0f, 1.0f, 0}.validate()), std::invalid_argument);
    EXPECT_THROW((FalseColourScale{false, 0.0f, NAN, 0}.validate()), std::invalid_argument);
    EXPECT_THROW((FalseColourScale{true, 0.0f, 10.0f, 0}.validate()), std::invalid_argument);
    EXPECT_THROW((FalseColourScale{false, 0.0f, 1.0f, -1}.validate()), std::invalid_argument);
    EXPECT_NO_THROW((FalseColourScale{true, 0.1f, 10.0f, 5}.validate()));
}

TEST(AutomaticScale, PercentilesOfValidValues) {
    std::vector<float> clean;
    for (int i = 0; i <= 100; ++i)
        clean.push_back(float(i));
    const FalseColourScale linear = automaticScale(clean, false, 3);
    EXPECT_FLOAT_EQ(linear.min, 1.0f);
    EXPECT_FLOAT_EQ(linear.max, 99.0f);
    EXPECT_EQ(linear.contourBands, 3);

    std::vector<float> positive(clean.begin() + 1, clean.end()); // 1..100
    std::vector<float> dirty = positive;
    dirty.insert(dirty.end(), {NAN, INFINITY, -INFINITY, 0.0f, 0.0f, -7.0f, NAN});
    const FalseColourScale expected = automaticScale(positive, true);
    const FalseColourScale log = automaticScale(dirty, true);
    EXPECT_TRUE(log.logarithmic);
    EXPECT_EQ(log.min, expected.min);
    EXPECT_EQ(log.max, expected.max);
    EXPECT_GT(log.min, 0.0f);

    // Linear keeps zero and negatives but not NaN or infinities.
    std::vector<float> signedValues = {NAN, -INFINITY, -10.0f, 0.0f, 10.0f, INFINITY};
    const FalseColourScale full = automaticScale(signedValues, false, 0, 0.0f, 100.0f);
    EXPECT_EQ(full.min, -10.0f);
    EXPECT_EQ(full.max, 10.0f);
}

TEST(AutomaticScale, DegenerateInputs) {
    const std::vector<float> none = {NAN, -1.0f, 0.0f};
    const FalseColourScale log = automaticScale(none, true);
    EXPECT_EQ(log.min, 1.0f);
    EXPECT_EQ(log.max, 10.0f);
    const std::vector<float> constant(10, 5.0f);
    EXPECT_EQ(automaticScale(constant, true).max, 50.0f);
    EXPECT_EQ(automaticScale(constant, false).max, 10.0f);
    EXPECT_THROW(automaticScale(constant, false, 0, 60.0f, 40.0f), std::invalid_argument);
}

// 1, 2 or 5 times a power of ten (up to float rounding).
bool isOneTwoFive(double value) {
    const double mantissa = value / std::pow(10.0, std::floor(std::log10(value) + 1e-5));
    return std::abs(mantissa - 1) < 1e-4 || std::abs(mantissa - 2) < 1e-4 ||
           std::abs(mantissa - 5) < 1e-4;
}

// Multiples of one 1-2-5 step, evenly spaced.
bool isEvenlyStepped(const std::vector<LegendMark>& ticks) {
    const double step = double(ticks[1].value) - double(ticks[0].value);
    for (size_t i = 1; i < ticks.size(); ++i) {
        const double k = double(ticks[i].value) / step;
        if (std::abs(double(ticks[i].value) - double(ticks[i - 1].value) - step) > 1e-4 * step ||
            std::abs(k - std::round(k)) > 1e-3)
            return false;
    }
    return isOneTwoFive(step);
}

void expectNiceTicks(const FalseColourScale& scale) {
    SCOPED_TRACE(testing::Message()
                 << (scale.logarithmic ? "log " : "linear ") << scale.min << ".." << scale.max);
    const Legend legend = makeLegend(ColourMapId::Viridis, scale, "lx");
    ASSERT_GE(legend.ticks.size(), 2u);
    EXPECT_LE(legend.ticks.size(), 11u);
    for (const LegendMark& tick : legend.ticks) {
        EXPECT_GE(tick.value, scale.min);
        EXPECT_LE(tick.value, scale.max);
        EXPECT_EQ(tick.position, scale.normalise(tick.value));
        EXPECT_TRUE(tick.label.ends_with(" lx")) << tick.label;
        EXPECT_NEAR(std::stod(tick.label), tick.value, 1e-4 * std::abs(tick.value) + 1e-6)
            << tick.label;
    }
    // Log scales: decades or 1-2-5 multiples of decades, or linear steps when the range is too
    // narrow for two of those; linear scales: 1-2-5 steps.
    const bool decades = std::all_of(legend.ticks.begin(), legend.ticks.end(),
                                     [](const LegendMark& t) { return isOneTwoFive(t.value); });
    EXPECT_TRUE((scale.logarithmic && decades) || isEvenlyStepped(legend.ticks));
}

TEST(Legend, TicksAreNiceNumbersInRange) {
    for (const auto& [lo, hi] : {std::pair{0.0f, 1.0f},
                                 {3.0f, 47.0f},
                                 {-2.5f, 13.0f},
                                 {0.013f, 0.087f},
                                 {100.0f, 25000.0f},
                                 {0.1f, 0.3f}})
        expectNiceTicks({false, lo, hi, 0});
    for (const auto& [lo, hi] : {std::pair{0.1f, 1000.0f},
                                 {3.0f, 8.0f},
                                 {1.5f, 40.0f},
                                 {1.0f, 1e9f},
                                 {0.002f, 0.9f},
                                 {1e-6f, 1e12f}})
        expectNiceTicks({true, lo, hi, 0});
    const Legend decades = makeLegend(ColourMapId::Turbo, {true, 0.1f, 1000.0f, 0}, "cd/m^2");
    ASSERT_EQ(decades.ticks.size(), 5u);
    EXPECT_EQ(decades.ticks.front().label, "0.1 cd/m^2");
    EXPECT_EQ(decades.ticks.back().label, "1000 cd/m^2");
    EXPECT_EQ(decades.colourMapName, "turbo");
    EXPECT_EQ(decades.unit, "cd/m^2");
}

TEST(Legend, TickValuesInTheImageShowTheLegendColours) {
    for (const FalseColourScale& scale :
         {FalseColourScale{false, 3.0f, 470.0f, 0}, FalseColourScale{true, 0.02f, 5000.0f, 0}}) {
        for (const ColourMapId map : allColourMaps()) {
            const Legend legend = makeLegend(map, scale, "lx");
            std::vector<float> scalar;
            for (const LegendMark& tick : legend.ticks)
                scalar.push_back(tick.value);
            const FalseColourImage fc =
                applyFalseColour(scalar, int(scalar.size()), 1, map, scale, "lx");
            ASSERT_EQ(fc.legend.ticks.size(), legend.ticks.size());
            for (size_t i = 0; i < legend.ticks.size(); ++i) {
                EXPECT_EQ(fc.legend.ticks[i].label, legend.ticks[i].label);
                expectSame(fc.image.at(int(i), 0), sampleColourMap(map, legend.ticks[i].position));
            }
        }
    }
}

TEST(FalseColour, NoDataPixels) {
    const std::vector<float> scalar = {NAN, 1.0f, INFINITY, -1.0f};
    const FalseColourImage fc =
        applyFalseColour(scalar, 2, 2, ColourMapId::HeatedBody, {true, 0.5f, 2.0f, 0});
    expectSame(fc.image.at(0, 0), noDataColour());
    expectSame(fc.image.at(0, 1), noDataColour());
    expectSame(fc.image.at(1, 1), sampleColourMap(ColourMapId::HeatedBody, 0.0f));
    EXPECT_THROW(applyFalseColour(scalar, 3, 2, ColourMapId::Hue, {}), std::invalid_argument);
}

TEST(FalseColour, ContourEdgesWhereTheBandChanges) {
    // A horizontal ramp 0..64 across 64 columns and 4 bands: bands change at x = 16, 32, 48.
    constexpr int width = 64, height = 3, bands = 4;
    const FalseColourScale scale{false, 0.0f, 64.0f, bands};
    std::vector<float> scalar;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            scalar.push_back(float(x) + 0.5f);
    const FalseColourImage fc =
        applyFalseColour(scalar, width, height, ColourMapId::Viridis, scale);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int band = x / 16;
            const Rgb centre = sampleColourMap(ColourMapId::Viridis, (float(band) + 0.5f) / bands);
            const bool edge = x > 0 && x % 16 == 0;
            expectSame(fc.image.at(x, y), edge ? centre * kContourEdgeFactor : centre);
        }
    ASSERT_EQ(fc.legend.bandEdges.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_FLOAT_EQ(fc.legend.bandEdges[size_t(k)].value, 16.0f * float(k + 1));
        EXPECT_EQ(fc.legend.bandEdges[size_t(k)].position, 0.25f * float(k + 1));
    }
    EXPECT_EQ(fc.legend.bandEdges[0].label, "16.0"); // three significant digits, no unit given
}

TEST(FalseColour, ContourEdgesFollowARing) {
    // Radial distance from the centre: the edge pixels are exactly those next to a lower band.
    constexpr int n = 41;
    const FalseColourScale scale{false, 0.0f, 20.0f, 5};
    std::vector<float> scalar;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            scalar.push_back(std::hypot(float(x - n / 2), float(y - n / 2)));
    const FalseColourImage fc = applyFalseColour(scalar, n, n, ColourMapId::HeatedBody, scale);
    const auto bandAt = [&](int x, int y) {
        return scale.band(scale.normalise(scalar[size_t(y * n + x)]));
    };
    int edges = 0;
    for (int y = 1; y < n - 1; ++y)
        for (int x = 1; x < n - 1; ++x) {
            const int b = bandAt(x, y);
            const bool edge = bandAt(x - 1, y) < b || bandAt(x + 1, y) < b ||
                              bandAt(x, y - 1) < b || bandAt(x, y + 1) < b;
            const Rgb centre = sampleColourMap(ColourMapId::HeatedBody, (float(b) + 0.5f) / 5.0f);
            expectSame(fc.image.at(x, y), edge ? centre * kContourEdgeFactor : centre);
            edges += edge;
        }
    EXPECT_GT(edges, 50);
}

TEST(Legend, RenderedBarMatchesTheMapAndTicks) {
    const FalseColourScale scale{true, 1.0f, 10000.0f, 0};
    const Legend legend = makeLegend(ColourMapId::Turbo, scale, "lx");
    constexpr int width = 201, height = 20;
    const Image bar = renderLegend(legend, width, height);
    ASSERT_EQ(bar.width, width);
    const Rgb white{1, 1, 1};
    for (int x = 0; x < width; ++x) {
        const Rgb expected = sampleColourMap(ColourMapId::Turbo,
                                             scale.normalise(scale.denormalise(float(x) / 200.0f)));
        expectSame(bar.at(x, 0), expected);
        expectSame(bar.at(x, 14), expected);
    }
    std::vector<bool> tick(width, false);
    for (const LegendMark& t : legend.ticks)
        tick[size_t(std::lround(t.position * 200.0f))] = true;
    EXPECT_TRUE(tick[0] && tick[50] && tick[100] && tick[150] && tick[200]);
    for (int x = 0; x < width; ++x)
        for (int y = 15; y < height; ++y)
            expectSame(bar.at(x, y), tick[size_t(x)] ? white : Rgb{});

    const Image vertical = renderLegend(legend, 16, 101);
    expectSame(vertical.at(0, 100), sampleColourMap(ColourMapId::Turbo, 0.0f));
    expectSame(vertical.at(11, 0), sampleColourMap(ColourMapId::Turbo, 1.0f));
    expectSame(vertical.at(12, 0), white);
    expectSame(vertical.at(12, 50), white); // 100 lx, half way up
    expectSame(vertical.at(12, 49), Rgb{});
    EXPECT_THROW(renderLegend(legend, 4, 100), std::invalid_argument);
}

TEST(Legend, RenderedBarShowsBands) {
    const Legend legend = makeLegend(ColourMapId::Locs, {false, 0.0f, 4.0f, 4}, "");
    const Image bar = renderLegend(legend, 101, 8);
    const Rgb first = sampleColourMap(ColourMapId::Locs, 0.125f);
    expectSame(bar.at(0, 0), first);
    expectSame(bar.at(24, 0), first);
    std::vector<int> darkened;
    for (int x = 0; x < 101; ++x) {
        const float t = legend.scale.normalise(legend.scale.denormalise(float(x) / 100.0f));
        const float centre = (float(legend.scale.band(t)) + 0.5f) / 4.0f;
        const Rgb c = sampleColourMap(ColourMapId::Locs, centre);
        if (length(bar.at(x, 0) - c) > 0) {
            expectSame(bar.at(x, 0), c * kContourEdgeFactor);
            darkened.push_back(x);
        }
    }
    EXPECT_EQ(darkened, (std::vector<int>{25, 50, 75})); // one dark column at each band edge
    EXPECT_EQ(legend.ticks.front().label, "0");          // a step of 1: no decimals, no unit
}

} // namespace
} // namespace ls
