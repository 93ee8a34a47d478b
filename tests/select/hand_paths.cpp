// Hand-built photon paths for the selection tests; see hand_paths.h.
#include "select/hand_paths.h"

#include <stdexcept>

namespace ls::test {
namespace {

Event eventOf(char letter) {
    for (Event e : {Event::Diffuse, Event::Glossy, Event::Specular, Event::Transmission}) {
        if (eventLetter(e) == letter) {
            return e;
        }
    }
    throw std::invalid_argument(std::string("not an interaction letter: ") + letter);
}

} // namespace

Scene selectionScene() {
    Scene scene;
    for (const char* name : {"floor", "mirror", "glass", "wall", "panel", "wall", "1"}) {
        scene.objects.emplace_back().name = name;
    }
    Light& lamp = scene.lights.emplace_back();
    lamp.name = "lamp";
    lamp.type = LightType::Point;
    Light& panel = scene.lights.emplace_back();
    panel.name = "panel";
    panel.type = LightType::Emissive;
    panel.object = kPanelObject;
    scene.objects[kPanelObject].light = kPanel;
    return scene;
}

HandPath::HandPath(const Scene& scene, LightId light, std::string_view events,
                   const std::vector<ObjectId>& objects) {
    if (objects.size() != events.size()) {
        throw std::invalid_argument("one object per interaction");
    }
    PathVertex vertex;
    vertex.light = static_cast<uint16_t>(light);
    vertex.object = scene.lights[light].object;
    vertex.history.push(Event::Emission);
    vertices_.push_back(vertex);
    for (size_t i = 0; i <= events.size(); ++i) {
        ++vertex.depth;
        // The vertex after the last interaction ends the segment; it absorbs at the floor.
        const bool end = i == events.size();
        vertex.object = end ? kFloor : objects[i];
        vertex.history.push(end ? Event::Diffuse : eventOf(events[i]));
        vertex.end = end ? kPathAbsorbed : kPathContinues;
        vertex.position = Vec3{0, static_cast<float>(vertex.depth), 0};
        vertices_.push_back(vertex);
    }
}

HandPath::HandPath(const Scene& scene, LightId light, std::string_view events)
    : HandPath(scene, light, events, std::vector<ObjectId>(events.size(), kFloor)) {}

} // namespace ls::test
