// Photon passes on OpenCL devices; see opencl_photon_tracer.h.
#include "trace/opencl/opencl_photon_tracer.h"

#include "device/program_cache.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstring>
#include <exception>
#include <thread>

namespace ls {

namespace {

// The kernels write PathVertex records as they are: kernels/types.cl declares the same layout.
static_assert(offsetof(PathVertex, history) == 32 && offsetof(PathVertex, light) == 40 &&
                  offsetof(PathVertex, depth) == 44 && offsetof(PathVertex, end) == 45,
              "kernels/types.cl PathVertex must match engine/trace/photon_path.h");

constexpr size_t kTallyFloats = 15; // emitted, absorbed, escaped, truncated, roulette (RGB)

// A buffer with the vector's contents; OpenCL has no empty buffers, so an empty vector uploads
// one zero element.
template <class T>
cl::Buffer upload(const cl::Context& context, const std::vector<T>& data, const T& filler = {}) {
    const std::vector<T> one{filler};
    const std::vector<T>& source = data.empty() ? one : data;
    return cl::Buffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, source.size() * sizeof(T),
                      const_cast<T*>(source.data()));
}

std::string mebibytes(size_t bytes) {
    return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

void addTally(EnergyTally& tally, const float* t) {
    double* sums[5] = {tally.emitted, tally.absorbed, tally.escaped, tally.truncated,
                       tally.roulette};
    for (int k = 0; k < 5; ++k) {
        for (int c = 0; c < 3; ++c) {
            sums[k][c] += t[3 * k + c];
        }
    }
}

} // namespace

struct OpenClPhotonTracer::Device {
    OpenClDevice info;
    cl::Context context;
    cl::CommandQueue queue;
    cl::Kernel kernel;
    cl::Buffer nodes, triangles, shading, shapes, materials, emitters;
    cl::Buffer vertices, counts, tallies;
    size_t launchPhotons = 0; // photons per kernel launch (a multiple of the block size)
    double photonsPerSecond = 0;
    uint64_t lastPhotons = 0;
    // Read-back staging, reused by every launch.
    std::vector<PathVertex> hostVertices;
    std::vector<uint32_t> hostCounts;
    std::vector<float> hostTallies;
};

OpenClPhotonTracer::OpenClPhotonTracer(const Scene& scene, TraceSettings settings,
                                       std::vector<OpenClDevice> devices,
                                       OpenClTraceOptions options)
    : settings_(settings), options_(options), scene_(scene) {
    settings_.maxDepth = std::clamp(settings_.maxDepth, 1, 250);
    settings_.photonsPerBlock = std::max(1u, settings_.photonsPerBlock);
    const size_t stride = size_t(settings_.maxDepth) + 1;
    const size_t perBlock = settings_.photonsPerBlock;
    for (OpenClDevice& info : devices) {
        auto d = std::make_unique<Device>();
        const size_t photonBytes =
            stride * sizeof(PathVertex) + sizeof(uint32_t) + kTallyFloats * sizeof(float);
        const size_t launchBlocks = std::max<size_t>(
            1, std::min(options_.passBufferBytes, size_t(info.maxAllocationBytes)) /
                   (stride * sizeof(PathVertex)) / perBlock);
        d->launchPhotons = launchBlocks * perBlock;
        const size_t passBytes = d->launchPhotons * photonBytes;
        const size_t largest = std::max(d->launchPhotons * stride * sizeof(PathVertex),
                                        scene_.bvh.triangles().size() * sizeof(FlatTriangle));
        const uint64_t budget = options_.memoryBudgetBytes > 0 ? options_.memoryBudgetBytes
                                                               : info.globalMemoryBytes * 9 / 10;
        if (scene_.bytes() + passBytes > budget || largest > info.maxAllocationBytes) {
            throw DeviceMemoryError("the scene (" + mebibytes(scene_.bytes()) +
                                    ") and one launch's photon paths (" + mebibytes(passBytes) +
                                    ") do not fit " + info.describe() + ": " + mebibytes(budget) +
                                    " usable, largest buffer " +
                                    mebibytes(info.maxAllocationBytes));
        }
        d->context = cl::Context(info.device);
        d->queue = cl::CommandQueue(d->context, info.device);
        const cl::Program program =
            buildProgram(d->context, info, kPhotonKernelSource, "-cl-std=CL1.2");
        d->kernel = cl::Kernel(program, "tracePhotons");
        FlatBvhNode emptyNode{
            {INFINITY, INFINITY, INFINITY}, 0, {-INFINITY, -INFINITY, -INFINITY}, 1};
        d->nodes = upload(d->context, scene_.bvh.nodes(), emptyNode);
        d->triangles = upload(d->context, scene_.bvh.triangles());
        d->shading = upload(d->context, scene_.shading);
        d->shapes = upload(d->context, scene_.shapes);
        d->materials = upload(d->context, scene_.materials);
        d->emitters = upload(d->context, scene_.emitters);
        d->vertices = cl::Buffer(d->context, CL_MEM_WRITE_ONLY,
                                 d->launchPhotons * stride * sizeof(PathVertex));
        d->counts = cl::Buffer(d->context, CL_MEM_WRITE_ONLY, d->launchPhotons * sizeof(uint32_t));
        d->tallies = cl::Buffer(d->context, CL_MEM_WRITE_ONLY,
                                d->launchPhotons * kTallyFloats * sizeof(float));
        d->photonsPerSecond = std::max(1u, info.computeUnits);
        d->info = std::move(info);
        devices_.push_back(std::move(d));
    }
    if (devices_.empty()) {
        throw std::invalid_argument("the OpenCL photon tracer needs at least one device");
    }
}

OpenClPhotonTracer::~OpenClPhotonTracer() = default;

std::vector<uint64_t> OpenClPhotonTracer::lastSplit() const {
    std::vector<uint64_t> split;
    for (const auto& d : devices_) {
        split.push_back(d->lastPhotons);
    }
    return split;
}

void OpenClPhotonTracer::trace(uint32_t pass, uint64_t photonCount, SegmentBatch& batch,
                               const std::atomic<bool>*) {
    const uint32_t perBlock = settings_.photonsPerBlock;
    const size_t blockCount =
        batch.beginPass(pass, scene_.emitters.empty() ? 0 : photonCount, perBlock);
    std::vector<EnergyTally> tallies(blockCount);

    // Whole blocks per device, in proportion to each device's speed in the last pass.
    double speed = 0;
    for (const auto& d : devices_) {
        speed += d->photonsPerSecond;
    }
    std::vector<size_t> firstBlock(devices_.size() + 1, 0);
    double running = 0;
    for (size_t i = 0; i < devices_.size(); ++i) {
        running += devices_[i]->photonsPerSecond;
        firstBlock[i + 1] =
            i + 1 == devices_.size()
                ? blockCount
                : std::min(blockCount, size_t(double(blockCount) * running / speed + 0.5));
    }
    std::vector<std::exception_ptr> errors(devices_.size());
    const auto run = [&](size_t i) {
        try {
            const auto start = std::chrono::steady_clock::now();
            traceRange(*devices_[i], pass, firstBlock[i], firstBlock[i + 1] - firstBlock[i], batch,
                       tallies);
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            Device& d = *devices_[i];
            d.lastPhotons = 0;
            for (size_t b = firstBlock[i]; b < firstBlock[i + 1]; ++b) {
                d.lastPhotons += batch.blocks[b].photonCount;
            }
            if (d.lastPhotons > 0 && seconds > 0) {
                d.photonsPerSecond = double(d.lastPhotons) / seconds;
            }
        } catch (...) {
            errors[i] = std::current_exception();
        }
    };
    std::vector<std::thread> helpers;
    for (size_t i = 1; i < devices_.size(); ++i) {
        helpers.emplace_back(run, i);
    }
    run(0);
    for (auto& t : helpers) {
        t.join();
    }
    for (const auto& e : errors) {
        if (e) {
            std::rethrow_exception(e);
        }
    }
    for (const auto& t : tallies) {
        batch.energy.add(t);
    }
}

void OpenClPhotonTracer::traceRange(Device& d, uint32_t pass, size_t firstBlock, size_t blockCount,
                                    SegmentBatch& batch, std::vector<EnergyTally>& tallies) const {
    const uint32_t perBlock = settings_.photonsPerBlock;
    const size_t stride = size_t(settings_.maxDepth) + 1;
    const float share = batch.photonCount > 0 ? 1.0f / float(batch.photonCount) : 0.0f;
    const size_t launchBlocks = d.launchPhotons / perBlock;
    // The escape box, and in w the reach past it (photon_escape.h).
    const Bounds3& escape = scene_.escape.bounds();
    const cl_float4 escapeLo{{escape.lo.x, escape.lo.y, escape.lo.z, 0}};
    const cl_float4 escapeHi{{escape.hi.x, escape.hi.y, escape.hi.z, scene_.escape.reach()}};
    for (size_t b0 = firstBlock; b0 < firstBlock + blockCount; b0 += launchBlocks) {
        const size_t b1 = std::min(firstBlock + blockCount, b0 + launchBlocks);
        const auto first = static_cast<uint32_t>(b0 * perBlock);
        const auto count =
            static_cast<uint32_t>(std::min<uint64_t>(b1 * perBlock, batch.photonCount) - first);
        cl::Kernel& k = d.kernel;
        cl_uint arg = 0;
        k.setArg(arg++, d.nodes);
        k.setArg(arg++, d.triangles);
        k.setArg(arg++, d.shading);
        k.setArg(arg++, d.shapes);
        k.setArg(arg++, d.materials);
        k.setArg(arg++, d.emitters);
        k.setArg(arg++, static_cast<cl_uint>(scene_.emitters.size()));
        k.setArg(arg++, static_cast<cl_ulong>(settings_.seed));
        k.setArg(arg++, static_cast<cl_uint>(pass));
        k.setArg(arg++, static_cast<cl_uint>(first));
        k.setArg(arg++, static_cast<cl_uint>(count));
        k.setArg(arg++, share);
        k.setArg(arg++, static_cast<cl_int>(settings_.maxDepth));
        k.setArg(arg++, static_cast<cl_int>(settings_.rouletteStartDepth));
        k.setArg(arg++, escapeLo);
        k.setArg(arg++, escapeHi);
        k.setArg(arg++, d.vertices);
        k.setArg(arg++, d.counts);
        k.setArg(arg++, d.tallies);
        const size_t group = options_.workGroupSize;
        const size_t global = group > 0 ? (count + group - 1) / group * group : count;
        d.queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(global),
                                     group > 0 ? cl::NDRange(group) : cl::NullRange);
        d.hostCounts.resize(count);
        d.hostTallies.resize(size_t(count) * kTallyFloats);
        d.hostVertices.resize(size_t(count) * stride);
        d.queue.enqueueReadBuffer(d.counts, CL_FALSE, 0, count * sizeof(uint32_t),
                                  d.hostCounts.data());
        d.queue.enqueueReadBuffer(d.tallies, CL_FALSE, 0, d.hostTallies.size() * sizeof(float),
                                  d.hostTallies.data());
        d.queue.enqueueReadBuffer(d.vertices, CL_TRUE, 0,
                                  d.hostVertices.size() * sizeof(PathVertex),
                                  d.hostVertices.data());
        for (size_t b = b0; b < b1; ++b) {
            PhotonBlock& block = batch.startBlock(b, perBlock);
            for (uint32_t i = 0; i < block.photonCount; ++i) {
                const size_t local = block.firstPhoton + i - first;
                const PathVertex* path = &d.hostVertices[local * stride];
                block.vertices.insert(block.vertices.end(), path, path + d.hostCounts[local]);
                addTally(tallies[b], &d.hostTallies[local * kTallyFloats]);
            }
        }
    }
}

} // namespace ls
