// The --devices option of the local commands (render, probe, volume, particles), as the
// server's: which backend traces the photons (cpu = Embree, gpu, all or opencl:N,...). The
// engine logs the OpenCL devices chosen, or why it fell back to Embree.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace ls::cli {

// Adds --devices (default "cpu"), checked when the command line is parsed.
void addDevicesOption(CLI::App& command, std::string& devices);

} // namespace ls::cli
