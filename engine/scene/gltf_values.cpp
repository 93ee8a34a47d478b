// Checked reads of tinygltf's raw JSON values; see gltf_values.h.
#include "scene/gltf_values.h"

#include <cmath>
#include <fmt/format.h>

namespace ls::gltf {

const tinygltf::Value* extensionObject(const tinygltf::ExtensionMap& extensions,
                                       const std::string& name, const Diagnostics& diag,
                                       std::string_view where) {
    const auto it = extensions.find(name);
    if (it == extensions.end()) {
        return nullptr;
    }
    if (!it->second.IsObject()) {
        diag.fail(fmt::format("extension {} is not a JSON object", name), where);
    }
    return &it->second;
}

double numberMember(const tinygltf::Value& object, const std::string& key, double fallback,
                    const Diagnostics& diag, std::string_view where) {
    if (!object.Has(key)) {
        return fallback;
    }
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsNumber() || !std::isfinite(value.GetNumberAsDouble())) {
        diag.fail(fmt::format("'{}' is not a finite number", key), where);
    }
    return value.GetNumberAsDouble();
}

size_t indexMember(const tinygltf::Value& object, const std::string& key, const Diagnostics& diag,
                   std::string_view where) {
    const double value = object.Has(key) ? numberMember(object, key, -1.0, diag, where) : -1.0;
    if (!(value >= 0.0 && value <= 2147483647.0 && value == std::floor(value))) {
        diag.fail(fmt::format("'{}' is missing or not a valid index", key), where);
    }
    return static_cast<size_t>(value);
}

void requireNumbers(std::span<const double> values, size_t sizeA, size_t sizeB,
                    std::string_view what, const Diagnostics& diag, std::string_view where) {
    if (values.size() != sizeA && values.size() != sizeB) {
        diag.fail(
            fmt::format("{} has {} numbers, expected {} or {}", what, values.size(), sizeA, sizeB),
            where);
    }
    for (const double v : values) {
        if (!std::isfinite(v)) {
            diag.fail(fmt::format("{} is not finite", what), where);
        }
    }
}

} // namespace ls::gltf
