// Walking a line segment through a uniform grid of cells (Amanatides & Woo 1987): calls
// visit(x, y, z, tEnter, tExit) for every cell [x, x+1) x [y, y+1) x [z, z+1) of an
// n[0] x n[1] x n[2] grid that the segment a + (b - a) t, t in [0, 1], crosses, in order.
// a and b are in grid coordinates; the parameter range is clipped to the grid.
#pragma once

#include "core/vec.h"

#include <algorithm>
#include <cmath>

namespace ls {

template <class Visit> void walkGrid(Vec3 a, Vec3 b, const int n[3], Visit&& visit) {
    const Vec3 dir = b - a;
    float t0 = 0, t1 = 1;
    for (int axis = 0; axis < 3; ++axis) {
        if (dir[axis] == 0) {
            if (!(a[axis] >= 0 && a[axis] < float(n[axis]))) {
                return;
            }
            continue;
        }
        float lo = -a[axis] / dir[axis], hi = (float(n[axis]) - a[axis]) / dir[axis];
        if (lo > hi) {
            std::swap(lo, hi);
        }
        t0 = std::max(t0, lo), t1 = std::min(t1, hi);
    }
    if (!(t0 < t1)) {
        return;
    }
    const Vec3 entry = a + dir * t0;
    int cell[3], step[3];
    float tNext[3], tDelta[3];
    for (int axis = 0; axis < 3; ++axis) {
        cell[axis] = std::clamp(int(std::floor(entry[axis])), 0, n[axis] - 1);
        step[axis] = dir[axis] > 0 ? 1 : (dir[axis] < 0 ? -1 : 0);
        tDelta[axis] = step[axis] != 0 ? std::abs(1.0f / dir[axis]) : INFINITY;
        const float boundary = float(cell[axis] + (step[axis] > 0 ? 1 : 0));
        tNext[axis] = step[axis] != 0 ? t0 + (boundary - entry[axis]) / dir[axis] : INFINITY;
    }
    float t = t0;
    while (t < t1) {
        const int axis =
            tNext[0] < tNext[1] ? (tNext[0] < tNext[2] ? 0 : 2) : (tNext[1] < tNext[2] ? 1 : 2);
        const float tExit = std::min(tNext[axis], t1);
        visit(cell[0], cell[1], cell[2], t, tExit);
        t = tExit;
        cell[axis] += step[axis];
        tNext[axis] += tDelta[axis];
        if (cell[axis] < 0 || cell[axis] >= n[axis]) {
            break;
        }
    }
}

} // namespace ls
