// Turning an EnvironmentSetting (CLI --environment, the API's session setting) into a scene's
// environment light: parsing the command line's words, reading the map, the automatic default.
#pragma once

#include "scene/scene.h"

#include <cstdint>
#include <string>

namespace ls {

// Parses the --environment value: "none", "auto", a colour "R,G,B" or one grey value (nits before
// the strength), or else the path of an equirectangular .hdr or .exr map. Sets kind, colour and
// file of `setting`; throws std::invalid_argument on a malformed colour.
void parseEnvironmentSpec(const std::string& text, EnvironmentSetting& setting);

// The most pixels an environment map may have: an 8K equirectangular map (8192 x 4096).
inline constexpr uint64_t kMaxEnvironmentTexels = 8192ull * 4096ull;

// Gives `scene` the environment `setting` asks for (scene_environment.h): reads the map file,
// checks every value, and resolves Automatic. Returns a note for the user when the automatic
// default lit a scene that has no lights, else an empty string. Throws std::invalid_argument for
// bad values and for a map file that cannot be read, is larger than kMaxEnvironmentTexels or is
// not finite, naming it by setting.fileName (or its path).
std::string applyEnvironment(Scene& scene, const EnvironmentSetting& setting);

} // namespace ls
