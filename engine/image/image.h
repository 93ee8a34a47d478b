// A linear RGB float image (row-major, top row first) and its per-pixel access.
#pragma once

#include "core/vec.h"

#include <vector>

namespace ls {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<float> data; // width * height * 3

    Image() = default;
    Image(int w, int h) : width(w), height(h), data(size_t(w) * size_t(h) * 3, 0.0f) {}

    Rgb at(int x, int y) const {
        const float* p = &data[3 * (size_t(y) * size_t(width) + size_t(x))];
        return {p[0], p[1], p[2]};
    }
};

} // namespace ls
