// Shared selection options; see selection_options.h.
#include "selection_options.h"

namespace ls::cli {

void addSelectionOptions(CLI::App& cmd, SelectionOptions& options, const std::string& presetNote) {
    cmd.add_option("--select", options.preset,
                   "Preset: all, direct, indirect, diffuse, specular, caustic" + presetNote)
        ->capture_default_str();
    cmd.add_option(
        "--lpe", options.expression,
        "Light-path expression instead of --select, e.g. 'L S+ D' (engine/select/LPE.md)");
}

Selection makeSelection(const SelectionOptions& options, const Scene& scene) {
    return options.expression.empty() ? Selection::preset(options.preset)
                                      : Selection::expression(options.expression, scene);
}

} // namespace ls::cli
