// The enriched photon (DESIGN.md, paper §3.1): the interaction history as events, and the path
// vertices the tracer writes. A photon path is a run of consecutive PathVertex records (emission
// vertex first), so the last three interactions of any segment are the records just before it.
#pragma once

#include "scene/scene.h"
#include "shading/event.h"

#include <string>

namespace ls {

// The events of a photon path, oldest first; keeps the newest kCapacity events (4 bits each) and
// the total count.
class EventHistory {
public:
    static constexpr int kCapacity = 16;

    void push(Event e) {
        bits_ = (bits_ << 4) | static_cast<uint64_t>(e);
        length_ = static_cast<uint8_t>(length_ < 255 ? length_ + 1 : 255);
    }
    // Number of events that happened (saturates at 255).
    int length() const { return length_; }
    // Number of events still stored.
    int stored() const { return length_ < kCapacity ? length_ : kCapacity; }
    // The k-th most recent event (k = 0 is the latest); None beyond what is stored.
    Event back(int k = 0) const {
        return k < stored() ? static_cast<Event>((bits_ >> (4 * k)) & 0xFu) : Event::None;
    }
    // Stored events as letters, oldest first, e.g. "LSD".
    std::string toString() const {
        std::string s;
        for (int k = stored() - 1; k >= 0; --k) {
            s.push_back(eventLetter(back(k)));
        }
        return s;
    }
    uint64_t bits() const { return bits_; }
    bool operator==(const EventHistory&) const = default;

private:
    uint64_t bits_ = 0;
    uint8_t length_ = 0;
};

// How a photon path ended; set on its last vertex.
enum PathEnd : uint8_t {
    kPathContinues = 0,
    kPathEscaped = 1,   // left the scene; the last vertex is where it crossed the scene bounds
    kPathAbsorbed = 2,  // absorbed at the last vertex (Russian roulette or no valid scattering)
    kPathTruncated = 3, // stopped by the maximum depth
};

// One vertex of a photon path: the emission point (depth 0) or an interaction.
struct PathVertex {
    Vec3 position;
    ObjectId object = kNoId; // object hit here (emitting object at depth 0, kNoId for punctual)
    Rgb flux;                // flux arriving here (W); at depth 0 the emitted flux
    uint32_t photon = 0;     // photon index within its pass
    EventHistory history;    // events up to and including this vertex
    uint16_t light = 0;      // LightId of the emitter
    uint8_t depth = 0;       // 0 = emission
    PathEnd end = kPathContinues;
};

} // namespace ls
