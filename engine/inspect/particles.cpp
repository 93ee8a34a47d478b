// Particle flow; see particles.h.
#include "inspect/particles.h"

#include "core/grid_walk.h"
#include "core/lanes.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "core/thread_pool.h"

#include <cstring>
#include <stdexcept>

namespace ls {

namespace {

// Segments are tested against kLanes particles at once (core/lanes.h).
constexpr uint32_t kLanes = lanes::kLanes;
using lanes::Floats;
using lanes::Ints;
using lanes::load;

// A segment a + ab t, t in [0, 1], |ab| > 0, and a radius, in all lanes.
struct SegmentLanes {
    Floats ax, ay, az, abx, aby, abz, invLen2, r2;

    SegmentLanes(Vec3 a, Vec3 ab, float radius) {
        const auto lanes = [](float f) { return Floats{} + f; };
        ax = lanes(a.x), ay = lanes(a.y), az = lanes(a.z);
        abx = lanes(ab.x), aby = lanes(ab.y), abz = lanes(ab.z);
        invLen2 = lanes(1 / dot(ab, ab)), r2 = lanes(radius * radius);
    }
    // The lanes whose centres are within the radius of the segment, with the segment's closest
    // point to them in the parameter range [tEnter, tExit), or [tEnter, tExit] when closed.
    Ints near(Floats x, Floats y, Floats z, float tEnter, float tExit, bool closed) const {
        const Floats cx = x - ax, cy = y - ay, cz = z - az;
        Floats t = (cx * abx + cy * aby + cz * abz) * invLen2;
        t = t < 0 ? Floats{} : t;
        t = t > 1 ? Floats{} + 1 : t;
        const Floats dx = abx * t - cx, dy = aby * t - cy, dz = abz * t - cz;
        return (dx * dx + dy * dy + dz * dz <= r2) & (t >= tEnter) &
               ((t < tExit) | (closed ? -1 : 0));
    }
};

} // namespace

ParticleField::ParticleField(const Accel& accel, ParticleEmitter emitter, Selection selection)
    : accel_(accel), emitter_(emitter), selection_(std::move(selection)) {
    if (!(emitter.radius > 0) || !(emitter.particleRadius > 0) || !(emitter.speed > 0) ||
        emitter.lifetime < 1 || emitter.trailLength < 1 || emitter.maxParticles < 1 ||
        !(emitter.spawnPerStep >= 0) || !isFinite(emitter.centre)) {
        throw std::invalid_argument("particle emitter needs positive radii, speed, lifetime, "
                                    "trail length and particle count and a finite centre");
    }
    bounds_ = accel.scene().bounds;
    bounds_.add(emitter.centre);
    spawn();
}

void ParticleField::buildCellIndex() {
    const float r = emitter_.particleRadius;
    Bounds3 region;
    for (const Particle& p : particles_) {
        region.add(p.position);
    }
    // Grown by a little more than the radius, so that every point within the radius of a particle
    // is well inside.
    const float margin = 1.01f * r;
    region.lo -= Vec3{margin, margin, margin};
    region.hi += Vec3{margin, margin, margin};
    gridOrigin_ = region.lo;
    cellSize_ = std::max(r, maxComponent(region.extent()) / 128.0f);
    for (int a = 0; a < 3; ++a) {
        cells_[a] = std::clamp(int(std::ceil(region.extent()[a] / cellSize_)), 1, 128);
    }
    const size_t cellCount = size_t(cells_[0]) * size_t(cells_[1]) * size_t(cells_[2]);
    cellStart_.assign(cellCount + 1, 0);
    // Each particle goes into the cells its sphere overlaps (a hair larger, so that rounding in
    // the walk cannot take a segment through a cell it is missing from).
    const float reach2 = (1.001f * r) * (1.001f * r);
    std::vector<std::pair<uint32_t, uint32_t>>& entries = entries_;
    entries.clear();
    for (uint32_t p = 0; p < particles_.size(); ++p) {
        const Vec3 c = (particles_[p].position - gridOrigin_) / cellSize_;
        const float reach = 1.001f * r / cellSize_;
        int l[3], h[3];
        for (int a = 0; a < 3; ++a) {
            l[a] = std::clamp(int(std::floor(c[a] - reach)), 0, cells_[a] - 1);
            h[a] = std::clamp(int(std::floor(c[a] + reach)), 0, cells_[a] - 1);
        }
        // Squared distance (in cells) from the centre to cell k along axis a.
        const auto gap2 = [&](int a, int k) {
            const float d = std::max({0.0f, float(k) - c[a], c[a] - float(k + 1)});
            return d * d;
        };
        const float limit = reach2 / (cellSize_ * cellSize_);
        for (int z = l[2]; z <= h[2]; ++z) {
            for (int y = l[1]; y <= h[1]; ++y) {
                for (int x = l[0]; x <= h[0]; ++x) {
                    if (gap2(0, x) + gap2(1, y) + gap2(2, z) <= limit) {
                        entries.emplace_back(uint32_t((z * cells_[1] + y) * cells_[0] + x), p);
                    }
                }
            }
        }
    }
    for (const auto& [cell, p] : entries) {
        ++cellStart_[cell + 1];
    }
    for (size_t c = 0; c < cellCount; ++c) {
        cellStart_[c + 1] += cellStart_[c];
    }
    // kLanes - 1 entries more, never near, for the last lanes of a cell's last test.
    entryParticle_.assign(entries.size() + kLanes - 1, 0);
    entryX_.assign(entries.size() + kLanes - 1, NAN);
    entryY_.assign(entryX_.size(), NAN), entryZ_.assign(entryX_.size(), NAN);
    cursor_.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (const auto& [cell, p] : entries) {
        const uint32_t slot = cursor_[cell]++;
        const Vec3 c = particles_[p].position;
        entryParticle_[slot] = p;
        entryX_[slot] = c.x, entryY_[slot] = c.y, entryZ_[slot] = c.z;
    }
}

void ParticleField::consume(const SegmentBatch& batch, ThreadPool& pool) {
    gathered_.assign(particles_.size(), Vec3{});
    if (particles_.empty()) {
        return;
    }
    buildCellIndex();
    // One work item per photon block, each into sums of its own, added in block order: the
    // result does not depend on the threads, and they share the blocks out as they go.
    partials_.resize(batch.blocks.size());
    pool.parallelFor(batch.blocks.size(), [&](size_t b, unsigned) {
        partials_[b].assign(particles_.size(), Vec3{});
        batch.blocks[b].forEachSegment([&](const Segment& s) {
            if (selection_.accepts(s)) {
                gatherSegment(s, partials_[b]);
            }
        });
    });
    for (const auto& sums : partials_) {
        for (size_t p = 0; p < sums.size(); ++p) {
            gathered_[p] += sums[p];
        }
    }
}

void ParticleField::gatherSegment(const Segment& s, std::vector<Vec3>& sums) const {
    const Vec3 a = s.start(), b = s.end(), ab = b - a;
    const float len2 = dot(ab, ab);
    const Vec3 ga = (a - gridOrigin_) / cellSize_, gb = (b - gridOrigin_) / cellSize_;
    const int origin[3] = {0, 0, 0};
    float t0, t1;
    if (!(len2 > 0) || !clipToCells(ga, gb - ga, origin, cells_, t0, t1)) {
        return;
    }
    const SegmentLanes lanes(a, ab, emitter_.particleRadius);
    const Vec3 weightedDirection = ab * (luminance(s.flux()) / std::sqrt(len2));
    Ints laneIndex;
    for (uint32_t lane = 0; lane < kLanes; ++lane) {
        laneIndex[lane] = int32_t(lane);
    }
    // A particle has entries in every cell its sphere overlaps; it counts in the one visited while
    // the walk passes the segment's closest point to it, so once.
    walkGrid(ga, gb, cells_, [&](int x, int y, int z, float tEnter, float tExit) {
        const size_t cell = size_t((z * cells_[1] + y) * cells_[0] + x);
        const uint32_t end = cellStart_[cell + 1];
        for (uint32_t i = cellStart_[cell]; i < end; i += kLanes) {
            const Ints near = (laneIndex < int32_t(end - i)) &
                              lanes.near(load(&entryX_[i]), load(&entryY_[i]), load(&entryZ_[i]),
                                         tEnter, tExit, tExit == t1 && tEnter < tExit);
            uint64_t halves[2]; // whether any lane is near, a word at a time
            std::memcpy(halves, &near, sizeof halves);
            if ((halves[0] | halves[1]) == 0) {
                continue;
            }
            for (uint32_t lane = 0; lane < kLanes; ++lane) { // no branches: hits come at random
                sums[entryParticle_[i + lane]] += weightedDirection * float(near[lane] & 1);
            }
        }
    });
}

void ParticleField::step() {
    ++steps_;
    std::vector<Particle> alive;
    alive.reserve(particles_.size());
    for (size_t i = 0; i < particles_.size(); ++i) {
        Particle p = std::move(particles_[i]);
        const Vec3 g = i < gathered_.size() ? gathered_[i] : Vec3{};
        const float m = length(g);
        p.velocity = m > 0 ? g * ((emitter_.attract ? -1.0f : 1.0f) * emitter_.speed / m) : Vec3{};
        Vec3 next = p.position + p.velocity;
        if (m > 0) {
            Hit hit;
            const Ray ray{p.position, p.velocity, 0.0f, 1.0f};
            if (accel_.intersect(ray, hit)) {
                if (!emitter_.followReflections) {
                    continue; // ends on the surface
                }
                const SurfaceInteraction si = accel_.surface(ray, hit);
                const Vec3 v = p.velocity;
                p.velocity = v - si.geometricNormal * (2 * dot(v, si.geometricNormal));
                next = offsetRayOrigin(si.position, si.geometricNormal, p.velocity);
            }
        }
        p.position = next;
        ++p.age;
        const bool inside = next.x >= bounds_.lo.x && next.y >= bounds_.lo.y &&
                            next.z >= bounds_.lo.z && next.x <= bounds_.hi.x &&
                            next.y <= bounds_.hi.y && next.z <= bounds_.hi.z;
        if (p.age >= emitter_.lifetime || !inside) {
            continue;
        }
        p.trail.push_back(next);
        if (int(p.trail.size()) > emitter_.trailLength) {
            p.trail.erase(p.trail.begin());
        }
        alive.push_back(std::move(p));
    }
    particles_ = std::move(alive);
    spawn();
}

void ParticleField::spawn() {
    spawnCarry_ += emitter_.spawnPerStep;
    Rng rng(emitter_.seed, mixStream(0x9A471C1E, steps_));
    while (spawnCarry_ >= 1 && int(particles_.size()) < emitter_.maxParticles) {
        spawnCarry_ -= 1;
        Particle p;
        p.id = nextId_++;
        const Vec3 d = sampleUniformSphere(rng.uniform(), rng.uniform());
        p.position = emitter_.centre + d * (emitter_.radius * std::cbrt(rng.uniform()));
        p.trail.push_back(p.position);
        particles_.push_back(std::move(p));
    }
    spawnCarry_ = std::min(spawnCarry_, 1.0f);
}

} // namespace ls
