// The volume's placement in world space; see volume_frame.h.
#include "inspect/volume_frame.h"

#include "core/grid_walk.h"

#include <stdexcept>

namespace ls {

VolumeFrame::VolumeFrame(const VolumeBox& box, const Volume& volume)
    : box_(box), n_(volume.resolution()), voxelSize_(box.halfExtent * (2.0f / float(n_))) {
    const float tolerance = 1e-4f * maxComponent(box.halfExtent);
    const int last = n_ - 1;
    for (const Vec3 corner : {Vec3{0, 0, 0}, Vec3{float(last), float(last), float(last)}}) {
        const Vec3 expected = toWorld(corner + Vec3{0.5f, 0.5f, 0.5f});
        const Vec3 actual = volume.voxelCentre(int(corner.x), int(corner.y), int(corner.z));
        if (!(length(expected - actual) <= tolerance)) {
            throw std::invalid_argument("the box given does not match the volume's box");
        }
    }
}

Vec3 VolumeFrame::toGrid(Vec3 world) const {
    const Vec3 d = world - box_.centre;
    Vec3 g;
    for (int a = 0; a < 3; ++a) {
        g[a] = (dot(d, box_.axes[a]) + box_.halfExtent[a]) / voxelSize_[a];
    }
    return g;
}

Vec3 VolumeFrame::toWorld(Vec3 grid) const {
    Vec3 p = box_.centre;
    for (int a = 0; a < 3; ++a) {
        p += box_.axes[a] * (grid[a] * voxelSize_[a] - box_.halfExtent[a]);
    }
    return p;
}

std::array<double, 16> VolumeFrame::indexToWorld() const {
    const Vec3 origin = toWorld({0.5f, 0.5f, 0.5f});
    std::array<double, 16> m{};
    for (int row = 0; row < 3; ++row) {
        for (int a = 0; a < 3; ++a) {
            m[size_t(4 * row + a)] = double(box_.axes[a][row]) * double(voxelSize_[a]);
        }
        m[size_t(4 * row + 3)] = double(origin[row]);
    }
    m[15] = 1;
    return m;
}

bool VolumeFrame::crosses(Vec3 a, Vec3 b) const {
    // The box as a grid of one cell: the walk visits it exactly when the segment enters the box.
    const float n = float(n_);
    const int one[3] = {1, 1, 1};
    bool crossed = false;
    walkGrid(toGrid(a) / n, toGrid(b) / n, one,
             [&](int, int, int, float, float) { crossed = true; });
    return crossed;
}

} // namespace ls
