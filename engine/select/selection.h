// Selection (paper §4, and beyond): which photon segments a tool looks at. A preset
// (all, direct, indirect, diffuse, specular, caustic) or a light-path expression over the event
// history of the photon when it reaches the tool, optionally restricted by light and object.
// Every tool takes one Selection; accepts() runs once per segment and must be cheap.
#pragma once

#include "scene/scene.h"
#include "trace/segment_batch.h"

#include <memory>
#include <stdexcept>
#include <string>

namespace ls {

// A bad expression: what() names the problem and the character position (0-based) it is at.
class SelectionError : public std::invalid_argument {
public:
    SelectionError(const std::string& message, size_t position)
        : std::invalid_argument(message), position_(position) {}
    size_t position() const { return position_; }

private:
    size_t position_;
};

enum class SelectionPreset {
    All,      // every segment
    Direct,   // straight from the light: no interaction yet
    Indirect, // at least one interaction
    Diffuse,  // last interaction D
    Specular, // last interaction S
    Caustic,  // last interaction S or T
};

class Selection {
public:
    // Everything.
    Selection();
    static Selection preset(SelectionPreset preset);
    // Parses "all", "direct", "indirect", "diffuse", "specular", "caustic"; throws
    // SelectionError for anything else.
    static Selection preset(const std::string& name);
    // Compiles a light-path expression (grammar in engine/select/LPE.md); names in <...> are
    // resolved against the scene's light and object names (or numeric ids). Throws SelectionError.
    static Selection expression(const std::string& text, const Scene& scene);

    // Whether the photon travelling along `segment` is selected, judged by its state at the
    // segment's start (light, event history up to the start, last three objects).
    bool accepts(const Segment& segment) const;

    const std::string& description() const { return description_; }
    // True for the `all` preset: consumers may then skip the test (and add what photons do not
    // carry, such as the emission the camera sees directly).
    bool selectsAll() const { return all_; }

    class Matcher; // implementation of one kind of selection
private:
    Selection(std::shared_ptr<const Matcher> matcher, std::string description);

    std::shared_ptr<const Matcher> matcher_;
    std::string description_;
    bool all_ = false;
};

} // namespace ls
