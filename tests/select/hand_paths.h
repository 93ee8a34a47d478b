// Hand-built photon paths for the selection tests: a small scene of named lights and objects, and
// photon paths whose last segment carries exactly the history, light and objects a test asks for.
#pragma once

#include "scene/scene.h"
#include "trace/segment_batch.h"

#include <string_view>
#include <vector>

namespace ls::test {

// Lights and objects of selectionScene(). Two objects are called "wall"; one is called "1".
inline constexpr LightId kLamp = 0;  // "lamp", a point light
inline constexpr LightId kPanel = 1; // "panel", emitted by the object kPanelObject
inline constexpr ObjectId kFloor = 0, kMirror = 1, kGlass = 2, kWall = 3, kPanelObject = 4,
                          kOtherWall = 5, kObjectNamedOne = 6;

Scene selectionScene();

// A photon path: emission by `light` (at its emitting object, if any), then one interaction per
// letter of `events` (D G S T) at the object of the same index, then the end of the last segment.
class HandPath {
public:
    HandPath(const Scene& scene, LightId light, std::string_view events,
             const std::vector<ObjectId>& objects);
    // Every interaction at kFloor.
    HandPath(const Scene& scene, LightId light, std::string_view events);

    // The segment that leaves the last interaction (or the light, when there is none).
    Segment segment() const { return Segment(&vertices_.back()); }

private:
    std::vector<PathVertex> vertices_;
};

} // namespace ls::test
