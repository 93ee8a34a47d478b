// Volumetric inspection (paper §4.4): a box of any orientation holding an N^3 voxel grid, as a
// SegmentConsumer. Every selected photon segment that crosses the box is walked through the
// voxels with a 3D DDA (Amanatides & Woo 1987) and deposits flux x density x the length it spends
// in each voxel: light scattered isotropically by a thin medium of the user's density, without
// attenuation. Accumulates over passes; per-voxel photon counts let clients blend by confidence.
#pragma once

#include "core/grid_walk.h"
#include "select/selection.h"

#include <array>
#include <vector>

namespace ls {

struct VolumeBox {
    Vec3 centre;
    Vec3 halfExtent{1, 1, 1};                         // m, > 0 along each box axis
    Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; // orthonormal box axes in world space
};

struct VolumeSettings {
    int resolution = 64;  // voxels per edge, [kMinResolution, kMaxResolution]
    float density = 1.0f; // scattering coefficient (1/m), > 0
};

class Volume final : public SegmentConsumer {
public:
    static constexpr int kMinResolution = 32;
    static constexpr int kMaxResolution = 256;

    // Throws std::invalid_argument for a degenerate box, non-orthonormal axes, a resolution out
    // of range or a non-positive density.
    Volume(VolumeBox box, VolumeSettings settings, Selection selection);

    void consume(const SegmentBatch& batch, ThreadPool& pool) override;
    void reset();

    // Walks one segment through the grid (what consume does for each selected segment).
    void deposit(Vec3 start, Vec3 end, Rgb flux);

    int resolution() const { return n_; }
    const VolumeBox& box() const { return box_; }
    int passes() const { return passes_; }
    size_t index(int x, int y, int z) const {
        return (size_t(z) * size_t(n_) + size_t(y)) * size_t(n_) + size_t(x);
    }
    // Summed deposit of a voxel over all passes: flux x density x length (W).
    Rgb deposited(size_t voxel) const;
    uint32_t count(size_t voxel) const { return count_[voxel]; }
    // Isotropically scattered radiance of a voxel, averaged over passes:
    // deposit / (passes x 4 pi x voxel volume), W/(m^2 sr) per metre of path through it.
    Rgb radiance(size_t voxel) const;
    // World-space centre of a voxel.
    Vec3 voxelCentre(int x, int y, int z) const;

private:
    // A segment's walk through the voxels of some z layers (see startWalk), for a lane of
    // walkLanes: voxel indices and their steps per axis, and walk parameters in kWalkScale units
    // of the segment's part inside the box.
    static constexpr float kWalkScale = 0x1p24f;
    struct LaneWalk {
        int32_t voxel, stride[3];
        int32_t next[3], delta[3], start, end;
        float perUnit[3]; // deposit per unit of the walk parameter (W)
    };
    // A selected segment's walk through the whole grid, with its deposit per unit of the walk
    // parameter (W), and the z range [zLo, zHi] (grid units) of its part inside the box and about
    // how much work walking that part is (in voxel visits).
    struct BoxWalk {
        WalkStart<int32_t> walk;
        Rgb perUnit;
        float zLo, zHi, visits;
    };
    // The selected segments of a photon block that cross the box, and an estimate of the work of
    // walking them per z layer, as differences from one layer to the next.
    struct BlockWalks {
        std::vector<BoxWalk> walks;
        std::vector<float> workSteps;
    };
    // The walk of a segment through the grid; false when it misses the box.
    bool startBoxWalk(Vec3 start, Vec3 end, Rgb flux, BoxWalk& box) const;
    // The part of a walk in the z layers [zBegin, zEnd); false when it has none.
    bool prepare(const BoxWalk& box, int zBegin, int zEnd, LaneWalk& walk) const;
    // Walks the walks that next(walk) gives until it returns false, kLanes at a time; lanes
    // without a walk count into the extra voxel `idleVoxel`, which no other thread uses.
    template <class Next> void walkLanes(Next&& next, size_t idleVoxel);

    VolumeBox box_;
    VolumeSettings settings_;
    Selection selection_;
    int n_;
    Vec3 voxelSize_; // m, along each box axis
    // Per voxel its deposit (W; RGB and a zero, for four-wide adds) and its photon count: n^3
    // voxels and then one extra per thread of consume (at least one), which that thread's idle
    // lanes of walkLanes count into (one shared by all threads would be a data race).
    std::vector<std::array<float, 4>> value_;
    std::vector<uint32_t> count_;
    int passes_ = 0;
    // consume() splits the grid into slabs of z layers, two per thread, with about the same work
    // each: the threads' slabs stay apart (and in their caches) without grids of their own, and
    // each walk is cut where it crosses from one slab to the next, exactly, so that the result is
    // the same on any thread count but for the order of additions.
    std::vector<BlockWalks> blocks_; // one per photon block of consume(), reused
};

} // namespace ls
