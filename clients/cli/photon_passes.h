// The loop every photon-fed tool of the command line runs: trace a pass, hand it to the tool,
// show progress (pass count and photon rate).
#pragma once

#include "trace/photon_tracer.h"

#include <functional>
#include <string>

namespace ls::cli {

struct PassStats {
    uint64_t photons = 0;  // emitted over all passes
    uint64_t segments = 0; // path segments traced over all passes
    double seconds = 0;    // wall time of the whole loop
};

// Traces passes 0 .. passes-1 of `photonsPerPass` photons each into one reused batch and calls
// consume(batch, pass) after each, with a progress line labelled `label`.
PassStats runPhotonPasses(PhotonTracer& tracer, int passes, uint64_t photonsPerPass,
                          const std::string& label,
                          const std::function<void(const SegmentBatch&, int)>& consume);

} // namespace ls::cli
