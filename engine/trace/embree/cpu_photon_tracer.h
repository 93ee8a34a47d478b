// CPU photon tracer on Embree: photons of a pass are split into blocks traced in parallel on the
// pinned thread pool; each photon owns a random stream, so the batch is identical for any number
// of threads.
#pragma once

#include "accel/accel.h"
#include "core/thread_pool.h"
#include "trace/light_sampler.h"
#include "trace/photon_escape.h"
#include "trace/photon_tracer.h"

namespace ls {

class CpuPhotonTracer final : public PhotonTracer {
public:
    CpuPhotonTracer(const Accel& accel, ThreadPool& pool, TraceSettings settings);

    void trace(uint32_t pass, uint64_t photonCount, SegmentBatch& batch,
               const std::atomic<bool>* cutShort = nullptr) override;
    const LightSampler& lights() const { return lights_; }

private:
    void tracePhoton(uint32_t pass, uint32_t photon, float photonShare, PhotonBlock& block,
                     EnergyTally& energy) const;

    const Accel& accel_;
    ThreadPool& pool_;
    TraceSettings settings_;
    LightSampler lights_;
    PhotonEscape escape_;
};

} // namespace ls
