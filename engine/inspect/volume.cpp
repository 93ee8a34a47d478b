// Voxel grid deposition by 3D DDA; see volume.h.
#include "inspect/volume.h"

#include "core/grid_walk.h"
#include "core/thread_pool.h"
#include "core/units.h"

#include <cstring>
#include <stdexcept>

namespace ls {

namespace {

// walkLanes walks kLanes segments at once, with GCC's (and Clang's) vector types.
constexpr int kLanes = 4;
using Ints = int32_t __attribute__((vector_size(kLanes * sizeof(int32_t))));
using Floats = float __attribute__((vector_size(kLanes * sizeof(float))));

bool any(Ints mask) {
    return (mask[0] | mask[1] | mask[2] | mask[3]) != 0;
}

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
    grid_.value.assign(voxels, {});
    grid_.count.assign(voxels, 0);
    passes_ = 0;
}

void Volume::consume(const SegmentBatch& batch, ThreadPool& pool) {
    // Work item k walks blocks k, k + T, ... into its own grid; the grids are then added in item
    // order, so the result depends on the thread count only, not on scheduling.
    const size_t items = std::min<size_t>(pool.size(), std::max<size_t>(1, batch.blocks.size()));
    walks_.resize(items);
    partials_.resize(items);
    pool.parallelFor(items, [&](size_t k, unsigned) {
        std::vector<LaneWalk>& walks = walks_[k];
        walks.clear();
        for (size_t b = k; b < batch.blocks.size(); b += items) {
            batch.blocks[b].forEachSegment([&](const Segment& s) {
                LaneWalk walk;
                if (selection_.accepts(s) && prepare(s.start(), s.end(), s.flux(), walk)) {
                    walks.push_back(walk);
                }
            });
        }
        Grid& grid = partials_[k];
        grid.value.resize(grid_.value.size());
        grid.count.resize(grid_.count.size());
        walkLanes(grid, walks.data(), walks.size());
    });
    // The sum, a range of voxels per work item, leaves the item grids zero for the next pass.
    constexpr size_t kRange = size_t(1) << 14;
    const size_t voxels = grid_.count.size();
    pool.parallelFor((voxels + kRange - 1) / kRange, [&](size_t r, unsigned) {
        const size_t end = std::min(voxels, (r + 1) * kRange);
        for (Grid& grid : partials_) {
            for (size_t v = r * kRange; v < end; ++v) {
                for (int c = 0; c < 3; ++c) {
                    grid_.value[v][c] += grid.value[v][c];
                }
                grid_.count[v] += grid.count[v];
                grid.value[v] = {}, grid.count[v] = 0;
            }
        }
    });
    ++passes_;
}

void Volume::deposit(Vec3 start, Vec3 end, Rgb flux) {
    LaneWalk walk;
    if (prepare(start, end, flux, walk)) {
        walkLanes(grid_, &walk, 1);
    }
}

bool Volume::prepare(Vec3 start, Vec3 end, Rgb flux, LaneWalk& walk) const {
    // Grid coordinates: voxel (i, j, k) covers [i, i+1) x [j, j+1) x [k, k+1).
    const auto toGrid = [&](Vec3 p) {
        const Vec3 d = p - box_.centre;
        Vec3 g;
        for (int a = 0; a < 3; ++a) {
            g[a] = (dot(d, box_.axes[a]) + box_.halfExtent[a]) / voxelSize_[a];
        }
        return g;
    };
    const int lo[3] = {0, 0, 0}, hi[3] = {n_, n_, n_};
    WalkStart<int32_t> w;
    if (!startWalk(toGrid(start), toGrid(end), lo, hi, kWalkScale, w)) {
        return false;
    }
    const int32_t axisStride[3] = {1, n_, n_ * n_};
    walk.voxel = int32_t(index(w.cell[0], w.cell[1], w.cell[2]));
    walk.end = w.end;
    // flux x density x length per unit of the segment's parameter, of which a unit of the walk's
    // is (t1 - t0) / kWalkScale.
    const Rgb perUnit =
        flux * (settings_.density * length(end - start) * (w.t1 - w.t0) / kWalkScale);
    for (int a = 0; a < 3; ++a) {
        walk.stride[a] = w.step[a] * axisStride[a];
        walk.next[a] = w.next[a], walk.delta[a] = w.delta[a];
        walk.perUnit[a] = perUnit[a];
    }
    return true;
}

void Volume::walkLanes(Grid& grid, const LaneWalk* walks, size_t count) const {
    // Each lane runs walkCells' loop on a segment of its own and takes the next one when it is
    // through. Lanes left without one stand still, adding nothing but counts to the extra voxel.
    Ints voxel{}, sx{}, sy{}, sz{}, tx{}, ty{}, tz{}, dx{}, dy{}, dz{}, end{}, s{};
    Floats perUnit[kLanes] = {}; // RGB and a zero, per lane
    const LaneWalk idle{int32_t(size_t(n_) * size_t(n_) * size_t(n_)), {}, {}, {}, 1, {}};
    size_t taken = 0;
    int busy = 0;
    const auto take = [&](int lane) {
        const LaneWalk& w = taken < count ? walks[taken++] : idle;
        busy += &w == &idle ? 0 : 1;
        voxel[lane] = w.voxel, s[lane] = 0, end[lane] = w.end;
        sx[lane] = w.stride[0], sy[lane] = w.stride[1], sz[lane] = w.stride[2];
        tx[lane] = w.next[0], ty[lane] = w.next[1], tz[lane] = w.next[2];
        dx[lane] = w.delta[0], dy[lane] = w.delta[1], dz[lane] = w.delta[2];
        perUnit[lane] = Floats{w.perUnit[0], w.perUnit[1], w.perUnit[2], 0};
    };
    for (int lane = 0; lane < kLanes; ++lane) {
        take(lane);
    }
    float(*value)[4] = reinterpret_cast<float(*)[4]>(grid.value.data());
    uint32_t* photons = grid.count.data();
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

Rgb Volume::deposited(size_t voxel) const {
    const std::array<float, 4>& v = grid_.value[voxel];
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
