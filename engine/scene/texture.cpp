// Texture lookups (bilinear sampling with the glTF wrap modes, mean colour, the coordinates a
// TextureRef reads); see scene.h.
#include "scene/scene.h"

#include <algorithm>
#include <cmath>

namespace ls {

namespace {

// The texel column (or row) for integer coordinate `i` of an axis with `size` texels. `i` lies in
// [-1, 2 * size] (see sample()).
int wrapIndex(int i, int size, TextureWrap wrap) {
    switch (wrap) {
    case TextureWrap::ClampToEdge:
        return std::clamp(i, 0, size - 1);
    case TextureWrap::MirroredRepeat: {
        const int period = 2 * size;
        const int j = (i % period + period) % period;
        return j < size ? j : period - 1 - j;
    }
    case TextureWrap::Repeat:
        break;
    }
    return (i % size + size) % size;
}

// The texel-space coordinate of `t` on an axis of `size` texels, reduced by the wrap mode to
// [-0.5, 2 * size - 0.5] so that it converts to int safely; NaN reads as 0.
float texelCoordinate(float t, int size, TextureWrap wrap) {
    const float period = wrap == TextureWrap::MirroredRepeat ? 2.0f : 1.0f;
    if (!std::isfinite(t)) {
        t = 0;
    } else if (wrap == TextureWrap::ClampToEdge) {
        t = std::clamp(t, 0.0f, 1.0f);
    } else {
        t -= period * std::floor(t / period);
    }
    return std::clamp(t * static_cast<float>(size) - 0.5f, -0.5f,
                      period * static_cast<float>(size) - 0.5f);
}

} // namespace

Texture::Sample Texture::sample(Vec2 uv) const {
    if (width <= 0 || height <= 0) {
        return {0, 0, 0, 0};
    }
    const float x = texelCoordinate(uv.x, width, wrapS);
    const float y = texelCoordinate(uv.y, height, wrapT);
    const float x0 = std::floor(x), y0 = std::floor(y);
    const float fx = x - x0, fy = y - y0;
    const int ix = static_cast<int>(x0), iy = static_cast<int>(y0);
    const int cols[2] = {wrapIndex(ix, width, wrapS), wrapIndex(ix + 1, width, wrapS)};
    const int rows[2] = {wrapIndex(iy, height, wrapT), wrapIndex(iy + 1, height, wrapT)};
    const float weights[2][2] = {{(1 - fx) * (1 - fy), fx * (1 - fy)}, {(1 - fx) * fy, fx * fy}};
    float out[4] = {0, 0, 0, 0};
    for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 2; ++c) {
            const float* texel = &rgba[(static_cast<size_t>(rows[r]) * static_cast<size_t>(width) +
                                        static_cast<size_t>(cols[c])) *
                                       4];
            for (int k = 0; k < 4; ++k) {
                out[k] += weights[r][c] * texel[k];
            }
        }
    }
    return {out[0], out[1], out[2], out[3]};
}

Vec2 TextureRef::coordinates(Vec2 uv0, Vec2 uv1) const {
    const Vec2 uv = texCoord == 1 ? uv1 : uv0;
    const auto& m = transform;
    return {m[0] * uv.x + m[1] * uv.y + m[2], m[3] * uv.x + m[4] * uv.y + m[5]};
}

Texture::Sample sampleTexture(const std::vector<Texture>& textures, const TextureRef& ref, Vec2 uv0,
                              Vec2 uv1) {
    if (!ref.present()) {
        return {1, 1, 1, 1};
    }
    return textures[static_cast<size_t>(ref.texture)].sample(ref.coordinates(uv0, uv1));
}

} // namespace ls
