// The photon pass loop; see photon_passes.h.
#include "photon_passes.h"

#include "progress.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace ls::cli {

PassStats runPhotonPasses(PhotonTracer& tracer, int passes, uint64_t photonsPerPass,
                          const std::string& label,
                          const std::function<void(const SegmentBatch&, int)>& consume) {
    PassStats stats;
    Progress progress(label);
    const auto start = std::chrono::steady_clock::now();
    SegmentBatch batch;
    for (int pass = 0; pass < passes; ++pass) {
        tracer.trace(uint32_t(pass), photonsPerPass, batch);
        consume(batch, pass);
        stats.photons += batch.photonCount;
        stats.segments += batch.segmentCount();
        stats.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        char detail[96];
        std::snprintf(detail, sizeof detail, "pass %d/%d, %.2f M photons/s", pass + 1, passes,
                      1e-6 * double(stats.photons) / std::max(1e-9, stats.seconds));
        progress.update(double(pass + 1) / double(passes), detail);
    }
    progress.finish();
    return stats;
}

} // namespace ls::cli
