// Where a Volume's voxels lie in world space: the oriented box, the voxel size and the maps
// between world and grid coordinates, shared by the volume's exports and its ray-marched preview.
#pragma once

#include "inspect/volume.h"

#include <array>

namespace ls {

class VolumeFrame {
public:
    // `box` must be the box the volume was made with: throws std::invalid_argument when the
    // volume's voxel centres do not lie where the box puts them.
    VolumeFrame(const VolumeBox& box, const Volume& volume);

    const VolumeBox& box() const { return box_; }
    int resolution() const { return n_; }
    Vec3 voxelSize() const { return voxelSize_; } // m, along each box axis
    float voxelVolume() const { return voxelSize_.x * voxelSize_.y * voxelSize_.z; } // m^3

    // Grid coordinates: voxel (i, j, k) covers [i, i+1) x [j, j+1) x [k, k+1).
    Vec3 toGrid(Vec3 world) const;
    Vec3 toWorld(Vec3 grid) const;
    // The affine map from voxel index space, where voxel (i, j, k) has its centre at (i, j, k),
    // to world space (m), row-major, acting on column vectors: world = M (i, j, k, 1)^T. The
    // columns are the box axes times the voxel size, then the centre of voxel (0, 0, 0).
    std::array<double, 16> indexToWorld() const;
    // Whether the segment a-b passes through the box.
    bool crosses(Vec3 a, Vec3 b) const;

private:
    VolumeBox box_;
    int n_;
    Vec3 voxelSize_;
};

} // namespace ls
