// Estimates of the memory a live session holds, from its settings and tool definitions alone,
// before anything is allocated, so that a server can refuse a request that would not fit. Each
// figure follows the data structures it counts (bytes): the SPPM image (a visible point and two
// RGB double sums per pixel), one photon pass at the longest path the settings allow (every
// photon with max depth + 1 vertices, plus the gather grid's copy of each deposit), and each
// tool's accumulators and per-pass work lists. The pass term is an upper bound (Russian roulette
// ends most paths far sooner), the rest is what the structures allocate.
#pragma once

#include "session/live_session.h"

#include <cstdint>

namespace ls {

uint64_t estimatedRenderBytes(const RenderSettings& settings);
uint64_t estimatedToolBytes(const ProbeDefinition& probe, const RenderSettings& settings);
uint64_t estimatedToolBytes(const VolumeDefinition& volume, const RenderSettings& settings);
uint64_t estimatedToolBytes(const EmitterDefinition& emitter, const RenderSettings& settings);

} // namespace ls
