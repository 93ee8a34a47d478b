// Environment photon emission; see environment_light.h.
#include "trace/environment_light.h"

#include "core/sampling.h"
#include "core/units.h"

#include <cmath>

namespace ls {

namespace {

// cos of the polar angle (from +Y) at the top edge of map row `row` of `height`.
double rowEdgeCos(int row, int height) {
    return std::cos(double(row) * double(kPi) / double(height));
}

} // namespace

EnvironmentEmitter::EnvironmentEmitter(const Environment& environment, Vec3 centre, float radius)
    : environment_(environment), centre_(centre), radius_(radius) {
    if (!environment_.enabled()) {
        return;
    }
    const EnvironmentMap& map = *environment_.map;
    std::vector<double> rowWeights(size_t(map.height));
    std::vector<double> texelWeights(size_t(map.width));
    double sum[3] = {};
    columns_.reserve(size_t(map.height));
    for (int row = 0; row < map.height; ++row) {
        const double solidAngle = texelSolidAngle(row);
        for (int column = 0; column < map.width; ++column) {
            const Rgb L = map.radiance[size_t(row) * size_t(map.width) + size_t(column)];
            texelWeights[size_t(column)] = luminance(L);
            sum[0] += L.x * solidAngle, sum[1] += L.y * solidAngle, sum[2] += L.z * solidAngle;
        }
        columns_.emplace_back(texelWeights);
        rowWeights[size_t(row)] = columns_.back().total() * solidAngle;
    }
    rows_ = DiscreteDistribution(rowWeights);
    const double scale = double(environment_.strength) * double(kPi) * double(radius_) *
                         double(radius_) / double(kLumensPerWatt);
    power_ = {float(sum[0] * scale), float(sum[1] * scale), float(sum[2] * scale)};
}

double EnvironmentEmitter::texelSolidAngle(int row) const {
    const EnvironmentMap& map = *environment_.map;
    return 2.0 * double(kPi) / double(map.width) *
           (rowEdgeCos(row, map.height) - rowEdgeCos(row + 1, map.height));
}

PhotonEmission EnvironmentEmitter::sample(const float u[6]) const {
    const EnvironmentMap& map = *environment_.map;
    float inRow = 0, inColumn = 0;
    const size_t row = rows_.sample(u[1], inRow);
    const DiscreteDistribution& columns = columns_[row];
    const size_t column = columns.sample(u[2], inColumn);
    const int r = int(row);
    const double cosTop = rowEdgeCos(r, map.height), cosBottom = rowEdgeCos(r + 1, map.height);
    const float cosTheta = float(cosTop + (cosBottom - cosTop) * double(inRow));
    const Vec3 towards =
        environment_.direction((float(column) + inColumn) / float(map.width), cosTheta);

    // pdf over solid angle: P(row) P(column | row) / texel solid angle.
    const double pdf = rows_.probability(row) * columns.probability(column) / texelSolidAngle(r);
    const Rgb L = map.radiance[row * size_t(map.width) + column] * environment_.strength;
    const Frame frame(towards);
    const Vec2 d = sampleUniformDisc(u[3], u[4]);
    PhotonEmission out;
    out.origin = centre_ + towards * (1.01f * radius_) + (frame.t * d.x + frame.b * d.y) * radius_;
    out.direction = -towards;
    out.flux = L / kLumensPerWatt * float(double(kPi) * double(radius_) * double(radius_) / pdf);
    return out;
}

} // namespace ls
