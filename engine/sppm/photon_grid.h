// Photon side of SPPM: the surface hits of one pass in a spatial hash grid with cells as wide as
// the gather diameter, so a gather visits 2 x 2 x 2 cells. Built in batch order, so gathers see
// photons in a fixed order and images are reproducible bit for bit.
#pragma once

#include "select/selection.h"

#include <vector>

namespace ls {

struct PhotonDeposit {
    Vec3 position;
    Vec3 wi;  // unit, pointing back to where the photon came from
    Rgb flux; // W
};

class PhotonGrid {
public:
    // Collects every selected segment that ends on a surface; `radius` is the gather radius (m).
    void build(const SegmentBatch& batch, float radius, const Selection& selection);

    // Calls f(deposit) for every deposit within `radius` of p.
    template <class F> void forEachNear(Vec3 p, F&& f) const {
        const float r2 = radius_ * radius_;
        const int x0 = cellCoord(p.x - radius_), y0 = cellCoord(p.y - radius_),
                  z0 = cellCoord(p.z - radius_);
        size_t buckets[8];
        int count = 0;
        for (int dz = 0; dz < 2; ++dz) {
            for (int dy = 0; dy < 2; ++dy) {
                for (int dx = 0; dx < 2; ++dx) {
                    const size_t h = hash(x0 + dx, y0 + dy, z0 + dz);
                    bool seen = false; // two cells may share a bucket: visit it once
                    for (int k = 0; k < count; ++k) {
                        seen = seen || buckets[k] == h;
                    }
                    if (!seen) {
                        buckets[count++] = h;
                    }
                }
            }
        }
        for (int k = 0; k < count; ++k) {
            for (uint32_t i = cellStart_[buckets[k]]; i < cellStart_[buckets[k] + 1]; ++i) {
                const PhotonDeposit& d = deposits_[i];
                const Vec3 v = d.position - p;
                if (dot(v, v) <= r2) {
                    f(d);
                }
            }
        }
    }

    size_t size() const { return deposits_.size(); }
    float radius() const { return radius_; }

private:
    int cellCoord(float x) const { return static_cast<int>(std::floor(x * invCell_)); }
    size_t hash(int x, int y, int z) const {
        const auto h =
            (uint32_t(x) * 73856093u) ^ (uint32_t(y) * 19349663u) ^ (uint32_t(z) * 83492791u);
        return h & mask_;
    }

    float radius_ = 0, invCell_ = 0;
    size_t mask_ = 0;
    std::vector<uint32_t> cellStart_;
    std::vector<PhotonDeposit> deposits_;
    // Scratch space of build(), kept so that passes reuse their memory.
    std::vector<PhotonDeposit> scratchDeposits_;
    std::vector<uint32_t> scratchCells_, scratchCursor_;
};

} // namespace ls
