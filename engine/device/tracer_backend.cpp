// Backend choice; see tracer_backend.h.
#include "device/tracer_backend.h"

#include "device/device_memory_error.h"
#include "trace/embree/cpu_photon_tracer.h"

#include <spdlog/spdlog.h>

#ifdef LIGHTSCOPE_HAVE_OPENCL
#include "device/opencl_devices.h"
#include "device/program_cache.h"
#include "trace/opencl/opencl_photon_tracer.h"
#endif

namespace ls {

bool openClBuilt() {
#ifdef LIGHTSCOPE_HAVE_OPENCL
    return true;
#else
    return false;
#endif
}

namespace {

TracerBackend embree(const Accel& accel, ThreadPool& pool, const TraceSettings& settings,
                     std::string fallbackReason) {
    if (!fallbackReason.empty()) {
        spdlog::warn("OpenCL backend unavailable, tracing on Embree: {}", fallbackReason);
    }
    return {std::make_unique<CpuPhotonTracer>(accel, pool, settings), "embree",
            std::move(fallbackReason)};
}

#ifdef LIGHTSCOPE_HAVE_OPENCL
// The OpenCL tracer until a pass fails on its device (a lost device, a driver error): that pass
// and all after it run on Embree, so the session keeps going with the same photons.
class FallbackTracer final : public PhotonTracer {
public:
    FallbackTracer(std::unique_ptr<PhotonTracer> device, const Accel& accel, ThreadPool& pool,
                   const TraceSettings& settings)
        : device_(std::move(device)), accel_(accel), pool_(pool), settings_(settings) {}

    void trace(uint32_t pass, uint64_t photonCount, SegmentBatch& batch,
               const std::atomic<bool>* cutShort) override {
        if (!cpu_) {
            try {
                device_->trace(pass, photonCount, batch, cutShort);
                return;
            } catch (const std::exception& e) {
                spdlog::error("OpenCL pass {} failed, tracing on Embree from now on: {}", pass,
                              e.what());
                cpu_ = std::make_unique<CpuPhotonTracer>(accel_, pool_, settings_);
                device_.reset();
            }
        }
        cpu_->trace(pass, photonCount, batch, cutShort);
    }

private:
    std::unique_ptr<PhotonTracer> device_;
    std::unique_ptr<CpuPhotonTracer> cpu_;
    const Accel& accel_;
    ThreadPool& pool_;
    TraceSettings settings_;
};

const std::vector<OpenClDevice>& machineDevices() {
    static const std::vector<OpenClDevice> devices = enumerateOpenClDevices();
    return devices;
}
#endif

} // namespace

TracerBackend makePhotonTracer(const Accel& accel, ThreadPool& pool, const TraceSettings& settings,
                               const DeviceSpec& devices) {
    if (!devices.usesOpenCl()) {
        return embree(accel, pool, settings, {});
    }
#ifdef LIGHTSCOPE_HAVE_OPENCL
    try {
        std::vector<OpenClDevice> chosen = selectOpenClDevices(devices, machineDevices());
        if (chosen.empty()) {
            return embree(accel, pool, settings, "no OpenCL device on this machine");
        }
        std::string name = "opencl";
        for (const OpenClDevice& d : chosen) {
            name += " [" + d.describe() + "]";
        }
        auto tracer = std::make_unique<OpenClPhotonTracer>(accel.scene(), settings, chosen);
        spdlog::info("tracing photons on {}", name);
        return {
            std::make_unique<FallbackTracer>(std::move(tracer), accel, pool, settings), name, {}};
    } catch (const DeviceMemoryError&) {
        throw;
    } catch (const cl::Error& e) {
        return embree(accel, pool, settings,
                      std::string(e.what()) + " failed (OpenCL error " + std::to_string(e.err()) +
                          ")");
    } catch (const std::exception& e) {
        return embree(accel, pool, settings, e.what());
    }
#else
    return embree(accel, pool, settings, "this build has no OpenCL backend");
#endif
}

} // namespace ls
