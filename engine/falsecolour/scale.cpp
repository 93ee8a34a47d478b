// Range selection and normalisation of the false-colour scale.
#include "falsecolour/scale.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ls {
namespace {

// The p-th percentile (0..100) of sorted values, interpolating linearly between ranks.
float percentile(const std::vector<float>& sorted, float p) {
    const float rank = std::clamp(p, 0.0f, 100.0f) / 100.0f * float(sorted.size() - 1);
    const size_t lo = size_t(rank);
    const size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (rank - float(lo)) * (sorted[hi] - sorted[lo]);
}

} // namespace

void FalseColourScale::validate() const {
    if (!std::isfinite(min) || !std::isfinite(max) || !(min < max))
        throw std::invalid_argument("false-colour range needs finite min < max");
    if (logarithmic && !(min > 0.0f))
        throw std::invalid_argument("logarithmic false-colour range needs min > 0");
    if (contourBands < 0)
        throw std::invalid_argument("contour band count must not be negative");
}

float FalseColourScale::normalise(float value) const {
    if (!std::isfinite(value))
        return NAN;
    if (logarithmic && value <= 0.0f)
        return 0.0f;
    const float t =
        logarithmic ? std::log(value / min) / std::log(max / min) : (value - min) / (max - min);
    return std::clamp(t, 0.0f, 1.0f);
}

float FalseColourScale::denormalise(float t) const {
    return logarithmic ? min * std::pow(max / min, t) : min + t * (max - min);
}

int FalseColourScale::band(float t) const {
    if (contourBands <= 0 || std::isnan(t))
        return -1;
    return std::clamp(int(std::floor(t * float(contourBands))), 0, contourBands - 1);
}

FalseColourScale automaticScale(std::span<const float> values, bool logarithmic, int contourBands,
                                float lowPercentile, float highPercentile) {
    if (!(0.0f <= lowPercentile && lowPercentile < highPercentile && highPercentile <= 100.0f))
        throw std::invalid_argument("percentiles need 0 <= low < high <= 100");
    std::vector<float> kept;
    kept.reserve(values.size());
    for (const float v : values)
        if (std::isfinite(v) && (!logarithmic || v > 0.0f))
            kept.push_back(v);
    FalseColourScale scale{logarithmic, logarithmic ? 1.0f : 0.0f, logarithmic ? 10.0f : 1.0f,
                           contourBands};
    if (!kept.empty()) {
        std::sort(kept.begin(), kept.end());
        scale.min = percentile(kept, lowPercentile);
        scale.max = percentile(kept, highPercentile);
        if (!(scale.min < scale.max))
            scale.max =
                logarithmic ? scale.min * 10.0f : scale.min + std::max(std::abs(scale.min), 1.0f);
    }
    scale.validate();
    return scale;
}

} // namespace ls
