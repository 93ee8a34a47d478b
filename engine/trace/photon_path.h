// The enriched photon (DESIGN.md, paper §3.1): the interaction history as events, and the path
// vertices the tracer writes. A photon path is a run of consecutive PathVertex records (emission
// vertex first), so the last three interactions of any segment are the records just before it.
#pragma once

#include "scene/scene.h"
#include "shading/event.h"

#include <string>

namespace ls {

// The events of a photon path, oldest first, in one 64-bit word: the newest kCapacity events
// (4 bits each) in the low 56 bits and the total count (saturating at 255) in the top 8.
class EventHistory {
public:
    static constexpr int kCapacity = 14;

    void push(Event e) {
        const uint64_t length = bits_ >> 56;
        const uint64_t events = ((bits_ << 4) | static_cast<uint64_t>(e)) & kEventMask;
        bits_ = events | ((length < 255 ? length + 1 : 255) << 56);
    }
    // Number of events that happened (saturates at 255).
    int length() const { return static_cast<int>(bits_ >> 56); }
    // Number of events still stored.
    int stored() const { return length() < kCapacity ? length() : kCapacity; }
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
    static constexpr uint64_t kEventMask = (uint64_t(1) << 56) - 1;
    uint64_t bits_ = 0;
};

// How a photon path ended; set on its last vertex.
enum PathEnd : uint8_t {
    kPathContinues = 0,
    kPathEscaped = 1,   // left the scene; the last vertex lies far beyond it (photon_escape.h)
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
    LightId light = 0;       // the emitter (32 bits: ids above 65,535 no longer wrap)
    uint8_t depth = 0;       // 0 = emission
    PathEnd end = kPathContinues;
};
static_assert(sizeof(PathVertex) == 48, "a path vertex is 48 bytes");

} // namespace ls
