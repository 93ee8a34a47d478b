// Selection: the presets and compiled light-path expressions behind the one Selection type
// (see selection.h); each kind is a Matcher that judges a segment by the photon's state at its
// start.
#include "select/selection.h"

#include "select/path_expression.h"

#include <utility>

namespace ls {

class Selection::Matcher {
public:
    virtual ~Matcher() = default;
    virtual bool accepts(const Segment& segment) const = 0;
};

namespace {

class PresetMatcher final : public Selection::Matcher {
public:
    explicit PresetMatcher(SelectionPreset preset) : preset_(preset) {}

    bool accepts(const Segment& segment) const override {
        const bool interacted = segment.interactions() >= 1;
        const Event last = segment.history().back(); // an interaction only when interacted
        switch (preset_) {
        case SelectionPreset::All:
            return true;
        case SelectionPreset::Direct:
            return !interacted;
        case SelectionPreset::Indirect:
            return interacted;
        case SelectionPreset::Diffuse:
            return interacted && last == Event::Diffuse;
        case SelectionPreset::Specular:
            return interacted && last == Event::Specular;
        case SelectionPreset::Caustic:
            return interacted && (last == Event::Specular || last == Event::Transmission);
        }
        return false;
    }

private:
    SelectionPreset preset_;
};

class ExpressionMatcher final : public Selection::Matcher {
public:
    explicit ExpressionMatcher(PathExpression expression) : expression_(std::move(expression)) {}

    bool accepts(const Segment& segment) const override { return expression_.matches(segment); }

private:
    PathExpression expression_;
};

struct PresetName {
    SelectionPreset preset;
    const char* name;
};

constexpr PresetName kPresetNames[] = {
    {SelectionPreset::All, "all"},           {SelectionPreset::Direct, "direct"},
    {SelectionPreset::Indirect, "indirect"}, {SelectionPreset::Diffuse, "diffuse"},
    {SelectionPreset::Specular, "specular"}, {SelectionPreset::Caustic, "caustic"},
};

} // namespace

Selection::Selection() : Selection(preset(SelectionPreset::All)) {}

Selection::Selection(std::shared_ptr<const Matcher> matcher, std::string description)
    : matcher_(std::move(matcher)), description_(std::move(description)) {}

Selection Selection::preset(SelectionPreset preset) {
    for (const PresetName& entry : kPresetNames) {
        if (entry.preset == preset) {
            Selection selection(std::make_shared<PresetMatcher>(preset), entry.name);
            selection.all_ = preset == SelectionPreset::All;
            return selection;
        }
    }
    throw SelectionError("unknown selection preset", 0);
}

Selection Selection::preset(const std::string& name) {
    for (const PresetName& entry : kPresetNames) {
        if (name == entry.name) {
            return preset(entry.preset);
        }
    }
    throw SelectionError("unknown selection preset '" + name +
                             "'; expected all, direct, indirect, diffuse, specular or caustic",
                         0);
}

Selection Selection::expression(const std::string& text, const Scene& scene) {
    return Selection(std::make_shared<ExpressionMatcher>(PathExpression(text, scene)), text);
}

bool Selection::accepts(const Segment& segment) const {
    return matcher_->accepts(segment);
}

} // namespace ls
