// Particle flow (paper §4.5): particles spawned in a spherical emitter drift with the light.
// Each particle gathers, like a small sphere probe, the selected photon segments that pass
// through it in the latest pass; its velocity is the flux-weighted mean of their directions
// (reversed in "attract" mode, so particles move towards the sources) scaled to the emitter's
// speed, and its position advances by explicit Euler steps. Particles end when they grow old,
// leave the scene bounds or hit geometry; with followReflections they are mirrored at the
// surface instead (the paper's user-study wish: follow the reflected light).
//
// Beyond the paper's per-particle cube map this keeps only the flux-weighted direction sum per
// particle: the velocity needs nothing else, and 1,000 particles x 32^2 x 6 texels would cost
// 100 MB for no change in motion.
#pragma once

#include "accel/accel.h"
#include "select/selection.h"

#include <vector>

namespace ls {

struct ParticleEmitter {
    Vec3 centre;
    float radius = 0.1f;            // m, spawn positions are uniform in this sphere
    float spawnPerStep = 10;        // particles spawned per step
    int lifetime = 100;             // steps a particle lives
    float speed = 0.02f;            // m per step
    int trailLength = 32;           // positions kept per particle (clients draw them as Béziers)
    float particleRadius = 0.05f;   // m, the gathering sphere of each particle
    int maxParticles = 1000;        // alive at once
    bool attract = false;           // move towards the light sources instead of with the light
    bool followReflections = false; // mirror at surfaces instead of ending there
    uint64_t seed = 1;
};

struct Particle {
    uint32_t id = 0;
    Vec3 position;
    Vec3 velocity;           // m per step
    int age = 0;             // steps
    std::vector<Vec3> trail; // oldest first, the current position last
};

class ParticleField final : public SegmentConsumer {
public:
    // Throws std::invalid_argument for non-positive radii, speed or lifetime.
    ParticleField(const Accel& accel, ParticleEmitter emitter, Selection selection);

    // Gathers a pass into every live particle (call before step()).
    void consume(const SegmentBatch& batch, ThreadPool& pool) override;
    // Sets velocities from what was gathered, advances, ends and spawns particles.
    void step();

    const std::vector<Particle>& particles() const { return particles_; }
    uint32_t spawned() const { return nextId_; }

private:
    void spawn();
    void buildCellIndex();
    // Adds the segment's flux-weighted direction to every particle it passes through.
    void gatherSegment(const Segment& s, std::vector<Vec3>& sums) const;

    const Accel& accel_;
    ParticleEmitter emitter_;
    Selection selection_;
    Bounds3 bounds_;
    std::vector<Particle> particles_;
    std::vector<Vec3> gathered_;              // flux-weighted direction sum per particle (W)
    std::vector<std::vector<Vec3>> partials_; // gathered_ per photon block of consume(), reused
    uint32_t nextId_ = 0;
    float spawnCarry_ = 0;
    uint64_t steps_ = 0;
    // Particles by grid cell, for segment lookups: a grid over the particles' bounding box (grown
    // by about their radius), cells as wide as that radius, each particle in the cells its sphere
    // overlaps. A cell's entries hold the particle and its centre, side by side so that a cell's
    // distance tests vectorise.
    Vec3 gridOrigin_;
    int cells_[3] = {1, 1, 1};
    float cellSize_ = 1;
    std::vector<uint32_t> cellStart_, entryParticle_;
    std::vector<float> entryX_, entryY_, entryZ_;
    // Scratch space of buildCellIndex(), kept so that steps reuse their memory.
    std::vector<std::pair<uint32_t, uint32_t>> entries_; // (cell, particle)
    std::vector<uint32_t> cursor_;
};

} // namespace ls
