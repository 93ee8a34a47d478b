// The photon tracer interface. Backends (CPU on Embree here; OpenCL later) turn one pass of
// photons into a SegmentBatch; results depend only on the seed, the pass index and the photon
// count, never on thread scheduling.
#pragma once

#include "trace/segment_batch.h"

#include <atomic>
#include <cstdint>

namespace ls {

struct TraceSettings {
    uint64_t seed = 1;               // base seed; photon i of pass p uses its own stream
    int maxDepth = 16;               // interactions per photon path, >= 1
    int rouletteStartDepth = 3;      // Russian roulette from this interaction on (1 = always)
    uint32_t photonsPerBlock = 1024; // work-item size; does not change the results
};

class PhotonTracer {
public:
    virtual ~PhotonTracer() = default;
    // Emits `photonCount` photons of pass `pass` and traces their paths into `batch`, replacing
    // its contents but reusing its memory (pass the same batch every time: fresh memory for every
    // pass costs page faults that rival the ray casting).
    //
    // Once `cutShort` is true a backend may end the pass early (a camera change wants a first
    // frame now; photons do not depend on the view): the photons traced by then, at least an
    // eighth of the pass, stand for all of it, their flux scaled up, and batch.photonCount says
    // how many there are. Such a pass depends on timing, so only interactive callers pass a flag.
    virtual void trace(uint32_t pass, uint64_t photonCount, SegmentBatch& batch,
                       const std::atomic<bool>* cutShort = nullptr) = 0;
};

} // namespace ls
