// JSON values of the inspection exports: floats by their shortest decimal form (0.05, not the
// 0.05000000074505806 of the float widened to double) and vectors as [x, y, z].
#pragma once

#include "core/vec.h"

#include <charconv>
#include <cstdlib>
#include <nlohmann/json.hpp>

namespace ls {

inline double jsonNumber(float value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text - 1, value).ptr;
    *end = '\0';
    return std::strtod(text, nullptr);
}

inline nlohmann::json jsonVec(Vec3 v) {
    return nlohmann::json::array({jsonNumber(v.x), jsonNumber(v.y), jsonNumber(v.z)});
}

} // namespace ls
