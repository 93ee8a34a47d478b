// The false-colour scale: the value range (fixed or from percentiles), linear or logarithmic
// normalisation to [0, 1], and contour bands.
#pragma once

#include <span>

namespace ls {

struct FalseColourScale {
    bool logarithmic = false;
    float min = 0.0f;
    float max = 1.0f;
    int contourBands = 0; // 0: a continuous map; N > 0: N bands with darkened edges (isolux lines)

    // Throws std::invalid_argument unless min < max are finite, min > 0 when logarithmic, and
    // contourBands >= 0.
    void validate() const;

    // value -> [0, 1]: (v - min) / (max - min), or (log v - log min) / (log max - log min) when
    // logarithmic; clamped. NaN and infinities give NaN (no data); non-positive values on a log
    // scale give 0.
    float normalise(float value) const;

    // The inverse of normalise for t in [0, 1].
    float denormalise(float t) const;

    // The band of a normalised t: floor(t * N) clamped to [0, N - 1]; -1 for NaN or without
    // contour bands.
    int band(float t) const;
};

// A scale whose range runs from the lowPercentile-th to the highPercentile-th percentile (linear
// interpolation between ranks) of the finite values, or of the finite positive values when
// logarithmic; the percentiles need 0 <= low < high <= 100. Without such values the range is [0, 1]
// (linear) or [1, 10] (log); a degenerate range [v, v] widens to [v, v + max(|v|, 1)] (linear) or
// [v, 10 v] (log).
FalseColourScale automaticScale(std::span<const float> values, bool logarithmic,
                                int contourBands = 0, float lowPercentile = 1.0f,
                                float highPercentile = 99.0f);

} // namespace ls
