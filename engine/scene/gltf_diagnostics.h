// Error and warning reporting shared by the glTF loader's stages. Errors throw SceneError with
// "<file>: <what> (<where>)"; warnings go to Scene::warnings as "<what> (<where>)". Both are
// always one line.
#pragma once

#include "scene/gltf_loader.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ls::gltf {

// Throws SceneError("<file>: <what> (<where>)").
[[noreturn]] void fail(std::string_view file, std::string_view what, std::string_view where = {});

class Diagnostics {
public:
    Diagnostics(std::string file, std::vector<std::string>& warnings)
        : file_(std::move(file)), warnings_(&warnings) {}

    [[noreturn]] void fail(std::string_view what, std::string_view where = {}) const {
        gltf::fail(file_, what, where);
    }
    void warn(std::string_view what, std::string_view where = {}) const;

private:
    std::string file_;
    std::vector<std::string>* warnings_;
};

// "mesh 2 'floor'", or "mesh 2" when the name is empty. Names are cut to 64 characters and
// control characters replaced, so that messages stay one line.
std::string describe(std::string_view kind, size_t index, std::string_view name = {});

// `text` on one line: control characters (newlines included) become spaces, runs of them collapse.
std::string oneLine(std::string_view text);

} // namespace ls::gltf
