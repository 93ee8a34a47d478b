// Interaction events of a light path, as letters of Heckbert's path notation: L emission,
// D diffuse, G glossy, S specular reflection, T refraction / transmission.
#pragma once

#include <cstdint>

namespace ls {

enum class Event : uint8_t {
    None = 0,
    Emission = 1,
    Diffuse = 2,
    Glossy = 3,
    Specular = 4,
    Transmission = 5
};

constexpr char eventLetter(Event e) {
    constexpr char letters[] = {'-', 'L', 'D', 'G', 'S', 'T'};
    return letters[static_cast<uint8_t>(e) < 6 ? static_cast<uint8_t>(e) : 0];
}

} // namespace ls
