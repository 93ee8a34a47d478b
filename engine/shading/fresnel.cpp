// Fresnel reflectances; see fresnel.h.
#include "shading/fresnel.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ls {

namespace {

// KHR_materials_specular's rescaling of an exact Fresnel reflectance (linear in `exact`, so it
// also rescales averages).
Rgb rescaleForSpecular(float exact, float ior, float specular, Rgb specularColor) {
    if (specular == 1.0f && specularColor.x == 1.0f && specularColor.y == 1.0f &&
        specularColor.z == 1.0f) {
        return {exact, exact, exact};
    }
    const float r = (ior - 1.0f) / (ior + 1.0f);
    const float f0 = r * r;
    const float shape = f0 < 1.0f ? std::clamp((exact - f0) / (1.0f - f0), 0.0f, 1.0f) : 1.0f;
    const Rgb tinted = min(specularColor * f0, Rgb{1, 1, 1});
    return (tinted + (Rgb{1, 1, 1} - tinted) * shape) * specular;
}

// fresnelDiffuseAverage tabulated over n = 1 ... 4, from outside (eta = 1/n) and inside (n).
class DiffuseFresnelTable {
public:
    static constexpr int kSize = 256;
    static constexpr float kMaxIndex = 4.0f;

    DiffuseFresnelTable() {
        for (int i = 0; i < kSize; ++i) {
            const float n = 1.0f + (kMaxIndex - 1.0f) * float(i) / float(kSize - 1);
            outside_[size_t(i)] = average(1.0f / n);
            inside_[size_t(i)] = average(n);
        }
    }

    float lookup(float eta) const {
        const bool inside = eta > 1.0f;
        const float n = inside ? eta : 1.0f / eta;
        const float x = std::clamp((n - 1.0f) / (kMaxIndex - 1.0f), 0.0f, 1.0f) * (kSize - 1);
        const int i = std::min(int(x), kSize - 2);
        const float t = x - float(i);
        const auto& table = inside ? inside_ : outside_;
        return table[size_t(i)] * (1.0f - t) + table[size_t(i) + 1] * t;
    }

private:
    // int_0^1 F(mu, eta) 2 mu dmu by the midpoint rule.
    static float average(float eta) {
        constexpr int steps = 1024;
        double sum = 0;
        for (int k = 0; k < steps; ++k) {
            const float mu = (float(k) + 0.5f) / steps;
            sum += double(fresnelDielectric(mu, eta)) * 2.0 * mu / steps;
        }
        return static_cast<float>(sum);
    }

    std::array<float, kSize> outside_{}, inside_{};
};

} // namespace

float fresnelDielectric(float cosIncident, float eta) {
    cosIncident = std::clamp(cosIncident, 0.0f, 1.0f);
    const float sin2T = eta * eta * (1.0f - cosIncident * cosIncident);
    if (sin2T >= 1.0f) {
        return 1.0f;
    }
    const float cosT = std::sqrt(1.0f - sin2T);
    const float rs = (eta * cosIncident - cosT) / (eta * cosIncident + cosT);
    const float rp = (cosIncident - eta * cosT) / (cosIncident + eta * cosT);
    return 0.5f * (rs * rs + rp * rp);
}

Rgb fresnelSchlick(Rgb f0, float cosTheta) {
    const float m = std::clamp(1.0f - cosTheta, 0.0f, 1.0f);
    const float m5 = (m * m) * (m * m) * m;
    return f0 + (Rgb{1, 1, 1} - f0) * m5;
}

Rgb fresnelSpecularLayer(float cosTheta, float eta, float ior, float specular, Rgb specularColor) {
    return rescaleForSpecular(fresnelDielectric(cosTheta, eta), ior, specular, specularColor);
}

float fresnelDiffuseAverage(float eta) {
    static const DiffuseFresnelTable table;
    return table.lookup(eta);
}

Rgb fresnelSpecularLayerAverage(float eta, float ior, float specular, Rgb specularColor) {
    return rescaleForSpecular(fresnelDiffuseAverage(eta), ior, specular, specularColor);
}

} // namespace ls
