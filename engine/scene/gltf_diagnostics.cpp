// One-line error and warning messages of the glTF loader; see gltf_diagnostics.h.
#include "scene/gltf_diagnostics.h"

#include <fmt/format.h>

namespace ls::gltf {

namespace {

std::string withWhere(std::string_view what, std::string_view where) {
    return where.empty() ? std::string(what) : fmt::format("{} ({})", what, where);
}

} // namespace

void fail(std::string_view file, std::string_view what, std::string_view where) {
    throw SceneError(oneLine(fmt::format("{}: {}", file, withWhere(what, where))));
}

void Diagnostics::warn(std::string_view what, std::string_view where) const {
    warnings_->push_back(oneLine(withWhere(what, where)));
}

std::string describe(std::string_view kind, size_t index, std::string_view name) {
    constexpr size_t kMaxName = 64;
    if (name.empty()) {
        return fmt::format("{} {}", kind, index);
    }
    const bool cut = name.size() > kMaxName;
    return fmt::format("{} {} '{}{}'", kind, index, oneLine(name.substr(0, kMaxName)),
                       cut ? "..." : "");
}

std::string oneLine(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const bool control = static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
        if (!control) {
            out += c;
        } else if (!out.empty() && out.back() != ' ') {
            out += ' ';
        }
    }
    while (!out.empty() && out.back() == ' ') {
        out.pop_back();
    }
    return out;
}

} // namespace ls::gltf
