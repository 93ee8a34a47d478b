// The labelled legend image: its bar is renderLegend's, each tick's value is written at the tick
// (text pixels there, none half way between ticks) and the caption below; beside an image, the
// image is kept and the legend added at its right.
#include "falsecolour/legend_image.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace ls {
namespace {

bool isText(Rgb c) {
    return c.x > 0.5f && c.y > 0.5f && c.z > 0.5f;
}

// Text pixels in rows [y0, y1) and columns [x0, x1), clamped to the image.
int textPixels(const Image& image, int x0, int x1, int y0, int y1) {
    int n = 0;
    for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y) {
        for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
            n += isText(image.at(x, y)) ? 1 : 0;
        }
    }
    return n;
}

TEST(LegendImage, ValuesAreWrittenAtTheTicksAndTheCaptionBelow) {
    const Legend legend = makeLegend(ColourMapId::Viridis, {false, 0.0f, 100.0f, 0}, "lx");
    ASSERT_EQ(legend.ticks.size(), 6u); // 0, 20, ..., 100
    constexpr int width = 512;
    const Image image = labelledLegend(legend, "illuminance (lx)", width);
    ASSERT_EQ(image.width, width);
    ASSERT_EQ(image.height, kLegendHeight);
    const Image bar = renderLegend(legend, width, kLegendBarRows);
    for (int y = 0; y < kLegendBarRows; ++y) {
        for (int x = 0; x < width; ++x) {
            ASSERT_EQ(length(image.at(x, y) - bar.at(x, y)), 0.0f) << x << ", " << y;
        }
    }
    const int top = kLegendValueBaseline - 14, bottom = kLegendValueBaseline + 4;
    for (size_t i = 0; i < legend.ticks.size(); ++i) {
        const int x = int(std::lround(legend.ticks[i].position * float(width - 1)));
        EXPECT_GT(textPixels(image, x - 20, x + 20, top, bottom), 10)
            << "no value at the tick " << legend.ticks[i].label;
        if (i + 1 < legend.ticks.size()) {
            const int next = int(std::lround(legend.ticks[i + 1].position * float(width - 1)));
            const int middle = (x + next) / 2;
            EXPECT_EQ(textPixels(image, middle - 8, middle + 8, top, bottom), 0)
                << "text half way between ticks " << i << " and " << i + 1;
        }
    }
    EXPECT_GT(textPixels(image, 0, width, bottom, kLegendHeight), 40) << "the caption";
    EXPECT_EQ(tickValueText(legend.ticks[1], "lx"), "20");
}

TEST(LegendImage, BesideAnImageKeepsItAndAddsTheVerticalLegend) {
    const Legend legend = makeLegend(ColourMapId::Turbo, {true, 1.0f, 10000.0f, 0}, "cd/m^2");
    Image picture(40, 128);
    std::fill(picture.data.begin(), picture.data.end(), 0.25f);
    const Image out = withLegendBeside(picture, legend, "luminance (cd/m^2)");
    ASSERT_EQ(out.width, 40 + kBesideLegendWidth);
    ASSERT_EQ(out.height, 128);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < picture.width; ++x) {
            ASSERT_EQ(out.at(x, y).x, 0.25f);
        }
    }
    EXPECT_GT(textPixels(out, 40, out.width, 0, 20), 10) << "the caption on top";
    EXPECT_GT(textPixels(out, 40 + 40, out.width, 20, out.height), 30) << "the values";
    EXPECT_THROW(withLegendBeside(Image(40, 32), legend, "x"), std::runtime_error);
}

} // namespace
} // namespace ls
