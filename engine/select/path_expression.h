// Light-path expressions (grammar in engine/select/LPE.md): the compiler from text to a Glushkov
// automaton (one state per event atom plus the start state, at most 64, so a state set is one
// uint64_t) and its per-segment simulation over the photon's event history, light and last
// objects. Compiled once; matching allocates nothing and touches no strings.
#pragma once

#include "scene/scene.h"
#include "trace/segment_batch.h"

#include <array>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace ls {

class PathExpression {
public:
    // Event atoms an expression may hold: every atom is one automaton state, plus the start.
    static constexpr int kMaxAtoms = 63;
    // Characters an expression may have (a longer one is refused before it is read) and levels
    // of brackets '(' it may nest: bounds on the work and the stack a request can ask for.
    static constexpr size_t kMaxLength = 4096;
    static constexpr int kMaxDepth = 32;
    // Characters of the expression that an error message quotes at most.
    static constexpr size_t kMaxQuoted = 80;

    // Parses `text` and resolves the names in <...> against the scene. Throws SelectionError.
    PathExpression(std::string_view text, const Scene& scene);

    // Whether the whole event history up to the segment's start matches (anchored at both ends;
    // a history longer than EventHistory::kCapacity matches when its stored events finish some
    // run of the automaton after an unknown, non-empty prefix).
    bool matches(const Segment& segment) const;

    int atoms() const { return atoms_; }

private:
    // The states that may be active after at least one unknown event, for a photon of `light`.
    uint64_t prefixStates(LightId light) const;
    uint64_t reachableAfterUnknownEvents(LightId light) const;
    bool restrictionHolds(int atom, Event event, int k, const Segment& segment) const;

    int atoms_ = 0;
    std::array<uint64_t, 64> follow_{};  // states entered from each state (bit 0: start)
    std::array<uint64_t, 16> accepts_{}; // per event value: the atoms that take that event
    std::array<uint64_t, 16> checked_{}; // ... and of those, the ones with a <...> restriction
    std::array<LightId, 64> light_{};    // restricted atom on L: the light it needs (kNoId: none)
    std::array<ObjectId, 64> object_{};  // restricted atom on other events: the object it needs
    uint64_t final_ = 0;                 // states in which the whole history has matched
    std::vector<std::pair<LightId, uint64_t>> prefixByLight_; // for lights named in restrictions
    uint64_t prefixOtherLights_ = 0;                          // for every other light
};

} // namespace ls
