// Applying a colour map and scale to a scalar field, the legend's ticks and band edges, and the
// legend's colour-bar image.
#include "falsecolour/false_colour.h"

#include "core/units.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ls {
namespace {

constexpr int kTargetTicks = 5;
constexpr int kMaxDecadeTicks = 8;
constexpr std::array kNiceSteps = {1.0, 2.0, 5.0, 10.0};

// Decimals that show `value` with `digits` significant digits (never negative).
int significantDecimals(double value, int digits) {
    return value == 0.0 ? 0
                        : std::max(0, digits - 1 - int(std::floor(std::log10(std::abs(value)))));
}

LegendMark mark(const FalseColourScale& scale, double value, int decimals, std::string_view unit) {
    value += 0.0; // -0 (from ceil) reads as 0
    const float v = std::clamp(float(value), scale.min, scale.max);
    std::array<char, 64> text{};
    std::snprintf(text.data(), text.size(), "%.*f", decimals, value);
    std::string label = text.data();
    if (!unit.empty())
        label.append(" ").append(unit);
    return {v, scale.normalise(v), std::move(label)};
}

// Multiples k * step with min <= k * step <= max (up to rounding of the float range).
void addMultiples(std::vector<LegendMark>& ticks, const FalseColourScale& scale, double step,
                  int decimals, std::string_view unit) {
    constexpr double slack = 1e-4;
    for (double k = std::ceil(scale.min / step - slack); k <= scale.max / step + slack; ++k)
        ticks.push_back(mark(scale, k * step, decimals, unit));
}

void linearTicks(std::vector<LegendMark>& ticks, const FalseColourScale& scale,
                 std::string_view unit) {
    const double raw = (double(scale.max) - double(scale.min)) / kTargetTicks;
    const double exponent = std::floor(std::log10(raw));
    const double magnitude = std::pow(10.0, exponent);
    const double step = magnitude * *std::find_if(kNiceSteps.begin(), kNiceSteps.end(),
                                                  [&](double m) { return m * magnitude >= raw; });
    addMultiples(ticks, scale, step, std::max(0, -int(std::floor(std::log10(step) + 1e-9))), unit);
}

// Decades (every 1st, 2nd, 5th or 10th so that at most kMaxDecadeTicks remain); 1-2-5 multiples of
// decades when fewer than two decades fall in the range; linear ticks when even those are fewer
// than two.
void logTicks(std::vector<LegendMark>& ticks, const FalseColourScale& scale,
              std::string_view unit) {
    constexpr double slack = 1e-4;
    const double lo = std::ceil(std::log10(scale.min) - slack);
    const double hi = std::floor(std::log10(scale.max) + slack);
    if (hi - lo >= 1.0) {
        const double stride =
            *std::find_if(kNiceSteps.begin(), kNiceSteps.end() - 1, [&](double s) {
                return std::floor(hi / s) - std::ceil(lo / s) + 1 <= kMaxDecadeTicks;
            });
        for (double e = std::ceil(lo / stride) * stride; e <= hi; e += stride) {
            const double value = std::pow(10.0, e);
            ticks.push_back(mark(scale, value, significantDecimals(value, 1), unit));
        }
        return;
    }
    for (double e = lo - 1.0; e <= hi; ++e)
        for (const double m : {1.0, 2.0, 5.0}) {
            const double value = m * std::pow(10.0, e);
            if (value >= scale.min * (1.0 - slack) && value <= scale.max * (1.0 + slack))
                ticks.push_back(mark(scale, value, significantDecimals(value, 1), unit));
        }
    if (ticks.size() < 2) {
        ticks.clear();
        linearTicks(ticks, scale, unit);
    }
}

void setPixel(Image& image, size_t index, Rgb c) {
    float* p = &image.data[3 * index];
    p[0] = c.x, p[1] = c.y, p[2] = c.z;
}

} // namespace

FalseColourQuantity parseFalseColourQuantity(std::string_view name) {
    if (name == "illuminance") {
        return FalseColourQuantity::Illuminance;
    }
    if (name == "luminance") {
        return FalseColourQuantity::Luminance;
    }
    if (name == "mean" || name == "rgb_mean") {
        return FalseColourQuantity::RgbMean;
    }
    throw std::invalid_argument("unknown false-colour quantity '" + std::string(name) +
                                "' (expected illuminance, luminance or mean)");
}

const char* unitOf(FalseColourQuantity quantity) {
    return quantity == FalseColourQuantity::Illuminance ? "lx" : "cd/m^2";
}

std::vector<float> falseColourValues(const Image& source, FalseColourQuantity quantity) {
    std::vector<float> values(size_t(source.width) * size_t(source.height));
    for (int y = 0; y < source.height; ++y) {
        for (int x = 0; x < source.width; ++x) {
            const Rgb c = source.at(x, y);
            values[size_t(y) * size_t(source.width) + size_t(x)] =
                (quantity == FalseColourQuantity::RgbMean ? average(c) : luminance(c)) *
                kLumensPerWatt;
        }
    }
    return values;
}

Legend makeLegend(ColourMapId map, const FalseColourScale& scale, std::string_view unit) {
    scale.validate();
    Legend legend{map, std::string(colourMapName(map)), std::string(unit), scale, {}, {}};
    if (scale.logarithmic)
        logTicks(legend.ticks, scale, unit);
    else
        linearTicks(legend.ticks, scale, unit);
    for (int k = 1; k < scale.contourBands; ++k) {
        const double value = scale.denormalise(float(k) / float(scale.contourBands));
        LegendMark edge = mark(scale, value, significantDecimals(value, 3), unit);
        edge.position = float(k) / float(scale.contourBands);
        legend.bandEdges.push_back(std::move(edge));
    }
    return legend;
}

FalseColourImage applyFalseColour(std::span<const float> scalar, int width, int height,
                                  ColourMapId map, const FalseColourScale& scale,
                                  std::string_view unit) {
    if (width < 1 || height < 1 || scalar.size() != size_t(width) * size_t(height))
        throw std::invalid_argument("false colour: scalar count does not match width x height");
    FalseColourImage result{Image(width, height), makeLegend(map, scale, unit)};
    const int bands = scale.contourBands;
    std::vector<int> band(scalar.size());
    for (size_t i = 0; i < scalar.size(); ++i) {
        const float t = scale.normalise(scalar[i]);
        band[i] = scale.band(t);
        const Rgb c =
            sampleColourMap(map, band[i] < 0 ? t : (float(band[i]) + 0.5f) / float(bands));
        setPixel(result.image, i, c);
    }
    if (bands == 0)
        return result;
    const auto lowerBand = [&](int x, int y, int b) {
        if (x < 0 || y < 0 || x >= width || y >= height)
            return false;
        const int other = band[size_t(y) * size_t(width) + size_t(x)];
        return other >= 0 && other < b;
    };
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t i = size_t(y) * size_t(width) + size_t(x);
            const int b = band[i];
            if (lowerBand(x - 1, y, b) || lowerBand(x + 1, y, b) || lowerBand(x, y - 1, b) ||
                lowerBand(x, y + 1, b))
                for (int c = 0; c < 3; ++c)
                    result.image.data[3 * i + size_t(c)] *= kContourEdgeFactor;
        }
    return result;
}

Image renderLegend(const Legend& legend, int width, int height) {
    if (width < 8 || height < 8)
        throw std::invalid_argument("legend image needs at least 8 x 8 pixels");
    const bool horizontal = width >= height;
    const int length = horizontal ? width : height; // along the scale
    const int across = horizontal ? height : width; // across it
    const int bar = across * 3 / 4;
    // The bar as a scalar strip, low end first along the strip's x axis.
    std::vector<float> values(size_t(length) * size_t(bar));
    for (int i = 0; i < length; ++i) {
        const float value = legend.scale.denormalise(float(i) / float(length - 1));
        for (int j = 0; j < bar; ++j)
            values[horizontal ? size_t(j) * size_t(length) + size_t(i)
                              : size_t(length - 1 - i) * size_t(bar) + size_t(j)] = value;
    }
    const Image strip = applyFalseColour(values, horizontal ? length : bar,
                                         horizontal ? bar : length, legend.colourMap, legend.scale)
                            .image;
    Image image(width, height);
    const auto set = [&](int x, int y, Rgb c) {
        setPixel(image, size_t(y) * size_t(width) + size_t(x), c);
    };
    for (int y = 0; y < strip.height; ++y)
        for (int x = 0; x < strip.width; ++x)
            set(x, y, strip.at(x, y));
    for (const LegendMark& tick : legend.ticks) {
        const int i = int(std::lround(tick.position * float(length - 1)));
        for (int j = bar; j < across; ++j)
            horizontal ? set(i, j, {1, 1, 1}) : set(j, length - 1 - i, {1, 1, 1});
    }
    return image;
}

} // namespace ls
