// Session memory estimates; see memory_estimate.h.
#include "session/memory_estimate.h"

namespace ls {

namespace {

// Segments of one pass at most: every photon at the maximum depth.
uint64_t maxSegments(const RenderSettings& s) {
    return s.photonsPerIteration * uint64_t(std::max(1, s.trace.maxDepth));
}

uint64_t photonBlocks(const RenderSettings& s) {
    const uint64_t perBlock = std::max<uint32_t>(1, s.trace.photonsPerBlock);
    return (s.photonsPerIteration + perBlock - 1) / perBlock;
}

// What the gather grid keeps per photon deposit: position, direction and flux as floats, its
// hash and its place in the buckets.
constexpr uint64_t kGridBytesPerDeposit = 9 * sizeof(float) + 2 * sizeof(uint32_t);
// A volume's walk of one selected segment through its box (start, steps, deposit, z range).
constexpr uint64_t kVolumeWalkBytes = 80;
// A particle's entries in the gathering grid: the cells its sphere overlaps (up to 8), each a
// (cell, particle) pair, the particle's coordinates and a cursor.
constexpr uint64_t kParticleGridBytes = 8 * (2 * sizeof(uint32_t)) + 3 * sizeof(float) + 8;

} // namespace

uint64_t estimatedRenderBytes(const RenderSettings& s) {
    const uint64_t pixels = uint64_t(s.sppm.width) * uint64_t(s.sppm.height);
    // visible points, the running sums (radiance, irradiance) and a pass's estimates of both
    const uint64_t image =
        pixels * (sizeof(VisiblePoint) + 2 * 3 * sizeof(double) + 2 * 3 * sizeof(float));
    const uint64_t vertices = s.photonsPerIteration * uint64_t(std::max(1, s.trace.maxDepth) + 1);
    return image + vertices * sizeof(PathVertex) + maxSegments(s) * kGridBytesPerDeposit;
}

uint64_t estimatedToolBytes(const ProbeDefinition& p, const RenderSettings&) {
    const uint64_t texels = 6 * uint64_t(p.resolution) * uint64_t(p.resolution);
    // flux (RGB), squared luminance, count and the kept photon per texel, and the filtered copy
    return texels * (3 * sizeof(double) + sizeof(double) + sizeof(uint64_t) + sizeof(KeptPhoton) +
                     sizeof(Rgb));
}

uint64_t estimatedToolBytes(const VolumeDefinition& v, const RenderSettings& s) {
    const uint64_t n = uint64_t(v.settings.resolution);
    const uint64_t voxels = n * n * n + 1;
    return voxels * (4 * sizeof(float) + sizeof(uint32_t)) + maxSegments(s) * kVolumeWalkBytes;
}

uint64_t estimatedToolBytes(const EmitterDefinition& e, const RenderSettings& s) {
    const uint64_t particles = uint64_t(std::max(0, e.emitter.maxParticles));
    const uint64_t trail = uint64_t(std::max(1, e.emitter.trailLength)) * sizeof(Vec3);
    // each particle, its trail, its gathered direction sum and one partial sum per photon block
    const uint64_t perParticle = sizeof(Particle) + trail + sizeof(Vec3) +
                                 photonBlocks(s) * sizeof(Vec3) + kParticleGridBytes;
    return particles * perParticle;
}

} // namespace ls
