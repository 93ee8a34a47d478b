// Spherical plot construction; see spherical_plot.h.
#include "inspect/spherical_plot.h"

#include "core/units.h"
#include "scene/gltf_builder.h"

#include <algorithm>
#include <stdexcept>

namespace ls {

namespace {

// Texels under a vertex's footprint: directions sampled over each adjacent triangle between the
// vertex and the triangle's centre (a 4 x 4 barycentric grid per triangle).
void footprintTexels(const CubeMapLayout& layout, Vec3 v, Vec3 a, Vec3 b,
                     std::vector<uint32_t>& texels) {
    const Vec3 centre = (v + a + b) / 3.0f;
    constexpr int kSteps = 4;
    for (int i = 0; i <= kSteps; ++i) {
        for (int j = 0; j <= kSteps - i; ++j) {
            const float s = float(i) / kSteps, t = float(j) / kSteps;
            // Samples cover the part of the triangle nearer the vertex than the centre.
            const Vec3 p = v + ((a + v) * 0.5f - v) * s + (centre - v) * t;
            // Light arriving from direction p travels along -p: that is the texel it fills.
            texels.push_back(layout.texel(-normalize(p)));
        }
    }
}

} // namespace

SphericalPlot makeSphericalPlot(const Probe& probe, const SphericalPlotSettings& settings) {
    if (settings.subdivisions < 0 || settings.subdivisions > 7) {
        throw std::invalid_argument("spherical plot subdivisions must be in [0, 7]");
    }
    if (!(settings.scale > 0) || !std::isfinite(settings.scale)) {
        throw std::invalid_argument("spherical plot scale must be a positive number");
    }
    const MeshData sphere = mesh::icosphere(1.0f, settings.subdivisions);
    const std::vector<Rgb> filtered = probe.filteredRadiance();
    const Vec3 centre = std::visit([](const auto& s) { return s.centre; }, probe.shape());

    const size_t n = sphere.positions.size();
    std::vector<std::vector<uint32_t>> footprints(n);
    for (size_t t = 0; t < sphere.triangleCount(); ++t) {
        const uint32_t* tri = &sphere.indices[3 * t];
        for (int k = 0; k < 3; ++k) {
            footprintTexels(probe.layout(), sphere.positions[tri[k]],
                            sphere.positions[tri[(k + 1) % 3]], sphere.positions[tri[(k + 2) % 3]],
                            footprints[tri[k]]);
        }
    }
    SphericalPlot plot;
    plot.indices = sphere.indices;
    for (size_t v = 0; v < n; ++v) {
        auto& texels = footprints[v];
        std::sort(texels.begin(), texels.end());
        texels.erase(std::unique(texels.begin(), texels.end()), texels.end());
        Rgb sum{};
        for (uint32_t t : texels) {
            sum += filtered[t];
        }
        const Rgb radiance = texels.empty() ? Rgb{} : sum / float(texels.size());
        const Vec3 direction = normalize(sphere.positions[v]);
        plot.directions.push_back(direction);
        plot.radiance.push_back(radiance);
        plot.positions.push_back(centre + direction * (luminance(radiance) * settings.scale));
        const float peak = maxComponent(radiance);
        plot.colours.push_back(peak > 0 ? radiance / peak : Rgb{});
    }
    return plot;
}

float automaticPlotScale(const Probe& probe, int subdivisions) {
    const SphericalPlot unit = makeSphericalPlot(probe, {subdivisions, 1.0f});
    float peak = 0;
    for (const Rgb& r : unit.radiance) {
        peak = std::max(peak, luminance(r));
    }
    const float radius = std::sqrt(probe.crossSection() / kPi);
    return peak > 0 ? 10.0f * radius / peak : 1.0f;
}

} // namespace ls
