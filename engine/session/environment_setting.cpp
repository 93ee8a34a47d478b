// Environment settings to environment lights; see environment_setting.h.
#include "session/environment_setting.h"

#include "core/units.h"
#include "image/image_io.h"
#include "scene/scene_environment.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <stdexcept>

namespace ls {

namespace {

bool parseNumber(const std::string& text, float& value) {
    size_t used = 0;
    try {
        value = std::stof(text, &used);
    } catch (const std::exception&) {
        return false;
    }
    return used == text.size();
}

bool looksNumeric(const std::string& text) {
    return !text.empty() && text.find_first_not_of("0123456789.,+-eE ") == std::string::npos;
}

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) {
        c = char(std::tolower(static_cast<unsigned char>(c)));
    }
    return ext;
}

// The map of `path`, called `name` in messages. A map that is no image, too large or holds a
// value that is not finite is bad input: std::invalid_argument.
std::shared_ptr<const EnvironmentMap> readEnvironmentMap(const std::string& path,
                                                         const std::string& name) {
    const std::string ext = lowerExtension(path);
    if (ext != ".hdr" && ext != ".exr") {
        throw std::invalid_argument("environment map " + name +
                                    ": expected a linear .hdr or .exr image");
    }
    Image image;
    try {
        image = readImage(path, kMaxEnvironmentTexels);
    } catch (const ImageTooLarge& e) {
        throw std::invalid_argument("environment map " + name + ": " + e.what());
    } catch (const std::runtime_error&) {
        throw std::invalid_argument("environment map " + name +
                                    " cannot be read (missing, damaged or not .hdr/.exr)");
    }
    auto map = std::make_shared<EnvironmentMap>();
    map->width = image.width;
    map->height = image.height;
    map->radiance.resize(size_t(image.width) * size_t(image.height));
    for (size_t i = 0; i < map->radiance.size(); ++i) {
        const Rgb value{image.data[3 * i], image.data[3 * i + 1], image.data[3 * i + 2]};
        if (!isFinite(value)) {
            throw std::invalid_argument("environment map " + name +
                                        " holds a value that is not finite");
        }
        // Negative values (ringing in some filtered maps) emit nothing.
        map->radiance[i] = {std::max(0.0f, value.x), std::max(0.0f, value.y),
                            std::max(0.0f, value.z)};
    }
    return map;
}

} // namespace

void parseEnvironmentSpec(const std::string& text, EnvironmentSetting& setting) {
    using Kind = EnvironmentSetting::Kind;
    if (text == "none" || text == "auto") {
        setting.kind = text == "none" ? Kind::None : Kind::Automatic;
        return;
    }
    if (!looksNumeric(text)) {
        setting.kind = Kind::File;
        setting.file = text;
        return;
    }
    float c[3];
    const size_t comma1 = text.find(','), comma2 = text.find(',', comma1 + 1);
    const bool grey = comma1 == std::string::npos && parseNumber(text, c[0]);
    const bool rgb = comma1 != std::string::npos && comma2 != std::string::npos &&
                     text.find(',', comma2 + 1) == std::string::npos &&
                     parseNumber(text.substr(0, comma1), c[0]) &&
                     parseNumber(text.substr(comma1 + 1, comma2 - comma1 - 1), c[1]) &&
                     parseNumber(text.substr(comma2 + 1), c[2]);
    if (!grey && !rgb) {
        throw std::invalid_argument("--environment: expected none, auto, a colour R,G,B, one grey "
                                    "value or an .hdr/.exr file, got '" +
                                    text + "'");
    }
    setting.kind = Kind::Colour;
    setting.colour = grey ? Rgb{c[0], c[0], c[0]} : Rgb{c[0], c[1], c[2]};
}

std::string applyEnvironment(Scene& scene, const EnvironmentSetting& setting) {
    using Kind = EnvironmentSetting::Kind;
    if (!(setting.strength >= 0) || !std::isfinite(setting.strength)) {
        throw std::invalid_argument("environment strength must be a finite number >= 0 (nits)");
    }
    if (!std::isfinite(setting.rotationDegrees)) {
        throw std::invalid_argument("environment rotation must be a finite number of degrees");
    }
    Environment environment;
    environment.strength = setting.strength;
    environment.rotation = setting.rotationDegrees * kDegree;
    std::string note;
    switch (setting.kind) {
    case Kind::None:
        break;
    case Kind::Automatic:
        if (!hasOwnLights(scene)) {
            environment.map = constantEnvironmentMap({1, 1, 1});
            environment.source = "uniform white";
            note = fmt::format("the scene has no lights: lit by a uniform white environment of "
                               "{:g} cd/m^2 (--environment none turns it off)",
                               setting.strength);
        }
        break;
    case Kind::Colour: {
        const Rgb c = setting.colour;
        if (!isFinite(c) || std::min({c.x, c.y, c.z}) < 0) {
            throw std::invalid_argument("environment colour must be finite and non-negative");
        }
        environment.map = constantEnvironmentMap(c);
        environment.source = "colour";
        break;
    }
    case Kind::File: {
        const std::string& name = setting.fileName.empty() ? setting.file : setting.fileName;
        // A pipeline rebuild (an edit, new settings) keeps the map the scene already holds.
        environment.map = scene.environment.map && scene.environment.source == name
                              ? scene.environment.map
                              : readEnvironmentMap(setting.file, name);
        environment.source = name;
        break;
    }
    }
    setEnvironment(scene, std::move(environment));
    return note;
}

} // namespace ls
