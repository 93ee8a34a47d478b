// Voxel grid deposition by 3D DDA, four segments at a time, in slabs of z layers; see volume.h.
#include "inspect/volume.h"

#include "core/grid_walk.h"
#include "core/lanes.h"
#include "core/thread_pool.h"
#include "core/units.h"

#include <cstring>
#include <stdexcept>

namespace ls {

namespace {

// walkLanes walks kLanes segments at once (core/lanes.h).
constexpr int kLanes = int(lanes::kLanes);
using lanes::any;
using lanes::Floats;
using lanes::Ints;

} // namespace

Volume::Volume(VolumeBox box, VolumeSettings settings, Selection selection)
    : box_(box), settings_(settings), selection_(std::move(selection)), n_(settings.resolution) {
    if (n_ < kMinResolution || n_ > kMaxResolution) {
        throw std::invalid_argument("volume resolution " + std::to_string(n_) + " is outside [" +
                                    std::to_string(kMinResolution) + ", " +
                                    std::to_string(kMaxResolution) + "]");
    }
    if (!(settings.density > 0) || !std::isfinite(settings.density)) {
        throw std::invalid_argument("volume density must be a positive number (1/m)");
    }
    if (!isFinite(box.centre) || !isFinite(box.halfExtent) || !(box.halfExtent.x > 0) ||
        !(box.halfExtent.y > 0) || !(box.halfExtent.z > 0)) {
        throw std::invalid_argument("volume box needs a finite centre and positive half extents");
    }
    for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
            const float expected = a == b ? 1.0f : 0.0f;
            if (!(std::abs(dot(box.axes[a], box.axes[b]) - expected) < 1e-4f)) {
                throw std::invalid_argument("volume box axes must be orthonormal");
            }
        }
    }
    voxelSize_ = box.halfExtent * (2.0f / float(n_));
    reset();
}

void Volume::reset() {
    const size_t voxels = size_t(n_) * size_t(n_) * size_t(n_) + 1;
    value_.assign(voxels, {});
    count_.assign(voxels, 0);
    passes_ = 0;
}

template <class Next> void Volume::walkLanes(Next&& next, size_t idleVoxel) {
    // Each lane runs walkCells' loop on a walk of its own and takes the next one when it is
    // through. Lanes left without one stand still, adding nothing but counts to the extra voxel.
    Ints voxel{}, sx{}, sy{}, sz{}, tx{}, ty{}, tz{}, dx{}, dy{}, dz{}, end{}, s{};
    Floats perUnit[kLanes] = {}; // RGB and a zero, per lane
    const LaneWalk idle{int32_t(idleVoxel), {}, {}, {}, 0, 1, {}};
    int busy = 0;
    const auto take = [&](int lane) {
        LaneWalk walk;
        const bool got = next(walk);
        const LaneWalk& w = got ? walk : idle;
        busy += got ? 1 : 0;
        voxel[lane] = w.voxel, s[lane] = w.start, end[lane] = w.end;
        sx[lane] = w.stride[0], sy[lane] = w.stride[1], sz[lane] = w.stride[2];
        tx[lane] = w.next[0], ty[lane] = w.next[1], tz[lane] = w.next[2];
        dx[lane] = w.delta[0], dy[lane] = w.delta[1], dz[lane] = w.delta[2];
        perUnit[lane] = Floats{w.perUnit[0], w.perUnit[1], w.perUnit[2], 0};
    };
    for (int lane = 0; lane < kLanes; ++lane) {
        take(lane);
    }
    float(*value)[4] = reinterpret_cast<float(*)[4]>(value_.data());
    uint32_t* photons = count_.data();
    while (busy > 0) {
        // All-ones masks of the axis crossed next: x only when strictly first, then y, then z.
        const Ints mx = (tx < ty) & (tx < tz);
        const Ints my = ~mx & (ty < tz);
        const Ints mz = ~(mx | my);
        Ints next = (tx & mx) | (ty & my) | (tz & mz);
        next = next < end ? next : end;
        const Floats length = __builtin_convertvector(next - s, Floats);
        for (int lane = 0; lane < kLanes; ++lane) {
            Floats v;
            std::memcpy(&v, value[voxel[lane]], sizeof v);
            v += perUnit[lane] * length[lane];
            std::memcpy(value[voxel[lane]], &v, sizeof v);
            ++photons[voxel[lane]];
        }
        s = next;
        voxel += (sx & mx) | (sy & my) | (sz & mz);
        tx += dx & mx, ty += dy & my, tz += dz & mz;
        const Ints through = s >= end;
        if (any(through)) {
            for (int lane = 0; lane < kLanes; ++lane) {
                if (through[lane]) {
                    --busy;
                    take(lane);
                }
            }
        }
    }
}

void Volume::consume(const SegmentBatch& batch, ThreadPool& pool) {
    // First the walks of each block's selected segments, with their work per z layer: their voxel
    // visits, spread evenly over the layers they cross.
    blocks_.resize(batch.blocks.size());
    pool.parallelFor(batch.blocks.size(), [&](size_t b, unsigned) {
        BlockWalks& out = blocks_[b];
        out.walks.clear();
        out.workSteps.assign(size_t(n_) + 1, 0.0f);
        batch.blocks[b].forEachSegment([&](const Segment& s) {
            BoxWalk box;
            if (!selection_.accepts(s) || !startBoxWalk(s.start(), s.end(), s.flux(), box)) {
                return;
            }
            const int first = std::min(int(box.zLo), n_ - 1), last = std::min(int(box.zHi), n_ - 1);
            const float perLayer = box.visits / float(last - first + 1);
            out.workSteps[size_t(first)] += perLayer, out.workSteps[size_t(last) + 1] -= perLayer;
            out.walks.push_back(box);
        });
    });
    // Slab boundaries where the summed work reaches 1/S, 2/S, ... of the total.
    std::vector<float> work(size_t(n_), 0.0f);
    float perLayer = 0, total = 0;
    for (int z = 0; z < n_; ++z) {
        for (const BlockWalks& block : blocks_) {
            perLayer += block.workSteps[size_t(z)];
        }
        work[size_t(z)] = total += std::max(perLayer, 0.0f);
    }
    const size_t slabs = 2 * size_t(pool.size());
    std::vector<int> boundary(slabs + 1, n_);
    boundary[0] = 0;
    for (size_t k = 1; k < slabs; ++k) {
        const float share = total * float(k) / float(slabs);
        const int layer = int(std::lower_bound(work.begin(), work.end(), share) - work.begin());
        boundary[k] = std::clamp(layer + 1, boundary[k - 1], n_);
    }
    // Then each slab walks its part of the walks that reach it, block by block, its idle lanes
    // counting into its thread's own extra voxel.
    const size_t voxels = size_t(n_) * size_t(n_) * size_t(n_);
    if (value_.size() < voxels + pool.size()) {
        value_.resize(voxels + pool.size());
        count_.resize(voxels + pool.size());
    }
    pool.parallelFor(slabs, [&](size_t slab, unsigned thread) {
        const int zBegin = boundary[slab], zEnd = boundary[slab + 1];
        size_t b = 0, i = 0;
        walkLanes(
            [&](LaneWalk& walk) {
                for (; b < blocks_.size(); ++b, i = 0) {
                    const std::vector<BoxWalk>& walks = blocks_[b].walks;
                    while (i < walks.size()) {
                        const BoxWalk& box = walks[i++];
                        if (box.zHi >= float(zBegin) && box.zLo < float(zEnd) &&
                            prepare(box, zBegin, zEnd, walk)) {
                            return true;
                        }
                    }
                }
                return false;
            },
            voxels + thread);
    });
    ++passes_;
}

void Volume::deposit(Vec3 start, Vec3 end, Rgb flux) {
    BoxWalk box;
    bool pending = startBoxWalk(start, end, flux, box);
    walkLanes(
        [&](LaneWalk& walk) {
            const bool walks = pending && prepare(box, 0, n_, walk);
            pending = false;
            return walks;
        },
        size_t(n_) * size_t(n_) * size_t(n_));
}

bool Volume::startBoxWalk(Vec3 start, Vec3 end, Rgb flux, BoxWalk& box) const {
    // Grid coordinates: voxel (i, j, k) covers [i, i+1) x [j, j+1) x [k, k+1).
    const auto toGrid = [&](Vec3 p) {
        const Vec3 d = p - box_.centre;
        Vec3 g;
        for (int a = 0; a < 3; ++a) {
            g[a] = (dot(d, box_.axes[a]) + box_.halfExtent[a]) / voxelSize_[a];
        }
        return g;
    };
    const Vec3 a = toGrid(start), b = toGrid(end), d = b - a;
    const int lo[3] = {0, 0, 0}, hi[3] = {n_, n_, n_};
    WalkStart<int32_t>& w = box.walk;
    if (!startWalk(a, b, lo, hi, kWalkScale, w)) {
        return false;
    }
    // flux x density x length per unit of the segment's parameter, of which a unit of the walk's
    // is (t1 - t0) / kWalkScale.
    box.perUnit = flux * (settings_.density * length(end - start) * (w.t1 - w.t0) / kWalkScale);
    // Widened by a little, so that rounding cannot hide a slab the walk enters from the test that
    // saves the others their restrictWalk.
    constexpr float kMargin = 1e-3f;
    const float z0 = a.z + d.z * w.t0, z1 = a.z + d.z * w.t1;
    box.zLo = std::clamp(std::min(z0, z1) - kMargin, 0.0f, float(n_));
    box.zHi = std::clamp(std::max(z0, z1) + kMargin, 0.0f, float(n_));
    // Starting a walk costs about as much as kStartVisits visits.
    constexpr float kStartVisits = 16;
    box.visits = (std::abs(d.x) + std::abs(d.y) + std::abs(d.z)) * (w.t1 - w.t0) + kStartVisits;
    return true;
}

bool Volume::prepare(const BoxWalk& box, int zBegin, int zEnd, LaneWalk& walk) const {
    WalkStart<int32_t> w = box.walk;
    if (zBegin >= zEnd || !restrictWalk(w, 2, zBegin, zEnd)) {
        return false;
    }
    const int32_t axisStride[3] = {1, n_, n_ * n_};
    walk.voxel = int32_t(index(w.cell[0], w.cell[1], w.cell[2]));
    walk.start = w.start, walk.end = w.end;
    for (int a = 0; a < 3; ++a) {
        walk.stride[a] = w.step[a] * axisStride[a];
        walk.next[a] = w.next[a], walk.delta[a] = w.delta[a];
        walk.perUnit[a] = box.perUnit[a];
    }
    return true;
}

Rgb Volume::deposited(size_t voxel) const {
    const std::array<float, 4>& v = value_[voxel];
    return {v[0], v[1], v[2]};
}

Rgb Volume::radiance(size_t voxel) const {
    if (passes_ == 0) {
        return {};
    }
    const float volume = voxelSize_.x * voxelSize_.y * voxelSize_.z;
    return deposited(voxel) / (float(passes_) * 4.0f * kPi * volume);
}

Vec3 Volume::voxelCentre(int x, int y, int z) const {
    const int c[3] = {x, y, z};
    Vec3 p = box_.centre;
    for (int a = 0; a < 3; ++a) {
        p += box_.axes[a] * ((float(c[a]) + 0.5f) * voxelSize_[a] - box_.halfExtent[a]);
    }
    return p;
}

} // namespace ls
