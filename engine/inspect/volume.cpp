// Voxel grid deposition by 3D DDA; see volume.h.
#include "inspect/volume.h"

#include "core/grid_walk.h"
#include "core/thread_pool.h"
#include "core/units.h"

#include <stdexcept>

namespace ls {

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
    value_.assign(size_t(n_) * size_t(n_) * size_t(n_) * 3, 0.0f);
    count_.assign(size_t(n_) * size_t(n_) * size_t(n_), 0);
    passes_ = 0;
}

void Volume::consume(const SegmentBatch& batch, ThreadPool& pool) {
    // Work item k walks blocks k, k + T, ... into its own grid; the grids are then added in item
    // order, so the result depends on the thread count only, not on scheduling.
    const size_t items = std::min<size_t>(pool.size(), std::max<size_t>(1, batch.blocks.size()));
    partials_.resize(items);
    pool.parallelFor(items, [&](size_t k, unsigned) {
        Accumulator& acc = partials_[k];
        acc.value.assign(value_.size(), 0.0f);
        acc.count.assign(count_.size(), 0);
        for (size_t b = k; b < batch.blocks.size(); b += items) {
            batch.blocks[b].forEachSegment([&](const Segment& s) {
                if (selection_.accepts(s)) {
                    depositInto(acc, s.start(), s.end(), s.flux());
                }
            });
        }
    });
    for (const Accumulator& acc : partials_) {
        for (size_t i = 0; i < value_.size(); ++i) {
            value_[i] += acc.value[i];
        }
        for (size_t i = 0; i < count_.size(); ++i) {
            count_[i] += acc.count[i];
        }
    }
    ++passes_;
}

void Volume::deposit(Vec3 start, Vec3 end, Rgb flux) {
    Accumulator acc{std::move(value_), std::move(count_)};
    depositInto(acc, start, end, flux);
    value_ = std::move(acc.value);
    count_ = std::move(acc.count);
}

void Volume::depositInto(Accumulator& acc, Vec3 start, Vec3 end, Rgb flux) const {
    // Grid coordinates: voxel (i, j, k) covers [i, i+1) x [j, j+1) x [k, k+1).
    const auto toGrid = [&](Vec3 p) {
        const Vec3 d = p - box_.centre;
        Vec3 g;
        for (int a = 0; a < 3; ++a) {
            g[a] = (dot(d, box_.axes[a]) + box_.halfExtent[a]) / voxelSize_[a];
        }
        return g;
    };
    const Rgb perUnitT = flux * (settings_.density * length(end - start));
    const int n[3] = {n_, n_, n_};
    walkGrid(toGrid(start), toGrid(end), n, [&](int x, int y, int z, float tEnter, float tExit) {
        const size_t v = index(x, y, z);
        const Rgb add = perUnitT * (tExit - tEnter);
        acc.value[3 * v] += add.x, acc.value[3 * v + 1] += add.y, acc.value[3 * v + 2] += add.z;
        ++acc.count[v];
    });
}

Rgb Volume::deposited(size_t voxel) const {
    return {value_[3 * voxel], value_[3 * voxel + 1], value_[3 * voxel + 2]};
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
