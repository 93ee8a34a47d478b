// Photon paths on the CPU; see cpu_photon_tracer.h.
#include "trace/embree/cpu_photon_tracer.h"

#include "core/rng.h"
#include "shading/bsdf.h"

namespace ls {

namespace {

void addFlux(double (&tally)[3], Rgb flux) {
    tally[0] += flux.x, tally[1] += flux.y, tally[2] += flux.z;
}

} // namespace

CpuPhotonTracer::CpuPhotonTracer(const Accel& accel, ThreadPool& pool, TraceSettings settings)
    : accel_(accel), pool_(pool), settings_(settings), lights_(accel.scene()),
      escape_(accel.scene()) {
    settings_.maxDepth = std::clamp(settings_.maxDepth, 1, 250);
    settings_.photonsPerBlock = std::max(1u, settings_.photonsPerBlock);
}

void CpuPhotonTracer::trace(uint32_t pass, uint64_t photonCount, SegmentBatch& batch,
                            const std::atomic<bool>* cutShort) {
    const uint32_t perBlock = settings_.photonsPerBlock;
    const size_t blockCount = batch.beginPass(pass, lights_.empty() ? 0 : photonCount, perBlock);
    std::vector<EnergyTally> tallies(blockCount);
    const float share = batch.photonCount > 0 ? 1.0f / float(batch.photonCount) : 0.0f;
    const size_t kept = std::max<size_t>(1, blockCount / 8); // traced even when cut short
    pool_.parallelFor(blockCount, [&](size_t b, unsigned) {
        PhotonBlock& block = batch.startBlock(b, perBlock);
        if (b >= kept && cutShort && cutShort->load(std::memory_order_relaxed)) {
            block.photonCount = 0;
            return;
        }
        for (uint32_t i = 0; i < block.photonCount; ++i) {
            tracePhoton(pass, block.firstPhoton + i, share, block, tallies[b]);
        }
    });
    uint64_t traced = 0;
    for (const PhotonBlock& block : batch.blocks) {
        traced += block.photonCount;
    }
    // Cut short: the photons traced stand for the pass, each carrying its share of the whole.
    const double scale = traced > 0 ? double(batch.photonCount) / double(traced) : 1.0;
    if (traced < batch.photonCount) {
        for (PhotonBlock& block : batch.blocks) {
            for (PathVertex& v : block.vertices) {
                v.flux = v.flux * float(scale);
            }
        }
        batch.photonCount = traced;
    }
    for (const auto& t : tallies) {
        batch.energy.add(t, scale);
    }
}

void CpuPhotonTracer::tracePhoton(uint32_t pass, uint32_t photon, float photonShare,
                                  PhotonBlock& block, EnergyTally& energy) const {
    Rng rng(settings_.seed, mixStream(pass, photon));
    float u[6];
    for (float& x : u) {
        x = rng.uniform();
    }
    const PhotonEmission emission = lights_.sample(u);
    if (!(maxComponent(emission.flux) > 0)) {
        return; // a black texel or a cut-out part: no path, rather than one that carries nothing
    }
    const Scene& scene = accel_.scene();

    // The photon's state between interactions; each vertex is written straight into the block
    // (building it on the stack and copying it stalls on store forwarding).
    Rgb flux = emission.flux * photonShare;
    EventHistory history;
    history.push(Event::Emission);
    const LightId light = emission.light;
    const auto append = [&](Vec3 position, ObjectId object, int depth, PathEnd end) {
        PathVertex& v = block.vertices.emplace_back();
        v.position = position;
        v.object = object;
        v.flux = flux;
        v.photon = photon;
        v.history = history;
        v.light = light;
        v.depth = static_cast<uint8_t>(depth);
        v.end = end;
    };
    append(emission.origin, emission.object, 0, kPathContinues);
    addFlux(energy.emitted, flux);

    // Each loop turn records the vertex where the current ray ends, with the flux arriving there.
    Ray ray{emission.origin, emission.direction};
    if (emission.object != kNoId) {
        ray.origin = offsetRayOrigin(emission.origin, emission.surfaceNormal, emission.direction);
    }
    Rgb medium{}; // absorption coefficient where the ray travels
    for (int depth = 1;; ++depth) {
        Hit hit;
        if (!accel_.intersect(ray, hit)) {
            append(escape_.end(ray.origin, ray.direction), kNoId, depth, kPathEscaped);
            addFlux(energy.escaped, flux);
            return;
        }
        if (maxComponent(medium) > 0) {
            const Rgb arriving = flux * transmittance(medium, hit.t);
            addFlux(energy.absorbed, flux - arriving);
            flux = arriving;
        }
        const SurfaceInteraction si = accel_.surface(ray, hit);
        const ShadingParams params = evaluateMaterial(scene, si);
        const Vec3 wo = -ray.direction;
        const LobeChoice choice = chooseLobe(params, si, wo, rng.uniform());
        BsdfSample bs;
        const float u1 = rng.uniform(), u2 = rng.uniform();
        const bool scattered =
            sampleLobe(choice, params, si, wo, u1, u2, Transport::Importance, bs);
        history.push(bs.event); // what the lobe did, or would have done where it absorbs
        if (!scattered || !(maxComponent(bs.weight) > 0) || !(maxComponent(flux) > 0)) {
            append(si.position, si.object, depth, kPathAbsorbed);
            addFlux(energy.absorbed, flux);
            return;
        }
        if (depth >= settings_.maxDepth) {
            append(si.position, si.object, depth, kPathTruncated);
            addFlux(energy.truncated, flux);
            return;
        }
        const Rgb scatteredFlux = flux * bs.weight;
        addFlux(energy.absorbed, flux - scatteredFlux);
        float survive = 1.0f;
        if (depth >= settings_.rouletteStartDepth) {
            survive = std::min(1.0f, maxComponent(scatteredFlux) / maxComponent(flux));
        }
        if (rng.uniform() >= survive) {
            append(si.position, si.object, depth, kPathAbsorbed);
            addFlux(energy.roulette, scatteredFlux);
            return;
        }
        append(si.position, si.object, depth, kPathContinues);
        flux = scatteredFlux / survive;
        addFlux(energy.roulette, scatteredFlux - flux);
        medium = mediumAfter(bs, params, si, medium);
        ray = Ray{offsetRayOrigin(si.position, si.geometricNormal, bs.wi), bs.wi};
    }
}

} // namespace ls
