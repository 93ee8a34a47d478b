// The --select / --lpe options every inspecting subcommand shares, and the Selection they make.
#pragma once

#include "select/selection.h"

#include <CLI/CLI.hpp>
#include <string>

namespace ls::cli {

struct SelectionOptions {
    std::string preset = "all";
    std::string expression; // light-path expression; wins over the preset when given
};

// Registers --select and --lpe; `presetNote` is appended to the --select help.
void addSelectionOptions(CLI::App& cmd, SelectionOptions& options, const std::string& presetNote);

// The preset, or the compiled expression (names resolved against the scene); throws
// SelectionError for a bad one.
Selection makeSelection(const SelectionOptions& options, const Scene& scene);

} // namespace ls::cli
