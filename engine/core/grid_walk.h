// Walking a line segment through a uniform grid of cells (Amanatides & Woo 1987): calls
// visit(x, y, z, tEnter, tExit) for every cell [x, x+1) x [y, y+1) x [z, z+1) of an
// n[0] x n[1] x n[2] grid that the segment a + (b - a) t, t in [0, 1], crosses, in order.
// a and b are in grid coordinates; the parameter range is clipped to the grid. walkCells does the
// same within a window of the grid's cells; startWalk sets up a walk for walkers of their own, and
// restrictWalk cuts one down to a slab of cells exactly as the whole walk passes it.
#pragma once

#include "core/vec.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ls {

// The parameter range [t0, t1] of a + dir t, t in [0, 1], within the cells [lo, hi) (per axis),
// given invDir = 1 / dir per axis; false when the segment misses them.
inline bool clipToCells(Vec3 a, Vec3 dir, Vec3 invDir, const int lo[3], const int hi[3], float& t0,
                        float& t1) {
    t0 = 0, t1 = 1;
    for (int axis = 0; axis < 3; ++axis) {
        if (dir[axis] == 0) {
            if (!(a[axis] >= float(lo[axis]) && a[axis] < float(hi[axis]))) {
                return false;
            }
            continue;
        }
        const float enter = (float(lo[axis]) - a[axis]) * invDir[axis],
                    leave = (float(hi[axis]) - a[axis]) * invDir[axis];
        t0 = std::max(t0, std::min(enter, leave)), t1 = std::min(t1, std::max(enter, leave));
    }
    return t0 < t1;
}

inline Vec3 reciprocal(Vec3 v) {
    return {1.0f / v.x, 1.0f / v.y, 1.0f / v.z};
}

inline bool clipToCells(Vec3 a, Vec3 dir, const int lo[3], const int hi[3], float& t0, float& t1) {
    return clipToCells(a, dir, reciprocal(dir), lo, hi, t0, t1);
}

// The start of a walk through the cells [lo, hi) (per axis): the first cell, and per axis the
// step (+1, -1 or 0), the parameter of the first crossing and between crossings, and the
// parameter at which the walk leaves the cells. Parameters are in fixed point, `scale` units for
// the part [t0, t1] of the segment inside the cells: the additions of a walk are exact, so where
// it ends is known from the start, and the choice of the next axis compiles to conditional moves
// instead of branches that a walk's random turns would mispredict.
template <class Fixed> struct WalkStart {
    float t0, t1;
    int cell[3], step[3];
    Fixed next[3], delta[3], end;
    Fixed start = 0; // the parameter at the first cell: 0 but after restrictWalk
};

// False when the segment misses the cells.
template <class Fixed>
bool startWalk(Vec3 a, Vec3 b, const int lo[3], const int hi[3], float scale, WalkStart<Fixed>& w) {
    const Vec3 dir = b - a, invDir = reciprocal(dir);
    if (!clipToCells(a, dir, invDir, lo, hi, w.t0, w.t1)) {
        return false;
    }
    constexpr float kFar = 4; // beyond the end; keeps the sums of a walk far from overflow
    const float perT = 1 / (w.t1 - w.t0);
    const auto fixed = [&](float s) { return Fixed(std::clamp(s, 0.0f, kFar) * scale); };
    const Vec3 entry = a + dir * w.t0;
    int64_t end = int64_t(scale);
    for (int axis = 0; axis < 3; ++axis) {
        const int cell = std::clamp(int(std::floor(entry[axis])), lo[axis], hi[axis] - 1);
        const int step = dir[axis] > 0 ? 1 : (dir[axis] < 0 ? -1 : 0);
        w.cell[axis] = cell, w.step[axis] = step;
        if (step == 0) {
            w.next[axis] = fixed(kFar) * 2, w.delta[axis] = 0;
            continue;
        }
        const float boundary = float(cell + (step > 0 ? 1 : 0));
        w.next[axis] = fixed(((boundary - a[axis]) * invDir[axis] - w.t0) * perT);
        w.delta[axis] = fixed(std::abs(invDir[axis]) * perT);
        const int inside = step > 0 ? hi[axis] - 1 - cell : cell - lo[axis];
        end = std::min(end, int64_t(w.next[axis]) + inside * int64_t(w.delta[axis]));
    }
    w.end = Fixed(end);
    return true;
}

// Restricts a walk to its cells with lo <= cell[axis] < hi, exactly as the whole walk passes
// them: moves it to where it enters them and ends it where it leaves them. At equal parameters a
// walk crosses z before y before x (see walkCells). False when the walk misses those cells.
template <class Fixed> bool restrictWalk(WalkStart<Fixed>& w, int axis, int lo, int hi) {
    const int step = w.step[axis], first = w.cell[axis];
    const int64_t next = w.next[axis], delta = w.delta[axis];
    if (first < lo || first >= hi) {
        if (step == 0 || (step > 0) != (first < lo)) {
            return false;
        }
        // The crossing into the cells, and the state of the walk there.
        const int64_t enter = next + (step > 0 ? lo - first - 1 : first - hi) * delta;
        if (enter >= int64_t(w.end)) {
            return false;
        }
        for (int a = 0; a < 3; ++a) {
            if (a == axis || w.step[a] == 0) {
                continue;
            }
            // Crossings of axis a before `enter`, and at it when a crosses first.
            const int64_t before = enter - w.next[a] + (a > axis ? 1 : 0);
            const int64_t crossed = before > 0 ? (before - 1) / int64_t(w.delta[a]) + 1 : 0;
            w.cell[a] += w.step[a] * int(crossed);
            w.next[a] = Fixed(w.next[a] + crossed * int64_t(w.delta[a]));
        }
        w.cell[axis] = step > 0 ? lo : hi - 1;
        w.next[axis] = Fixed(enter + delta);
        w.start = Fixed(enter);
    }
    if (step != 0) {
        const int64_t leave =
            w.next[axis] +
            (step > 0 ? hi - 1 - w.cell[axis] : w.cell[axis] - lo) * int64_t(w.delta[axis]);
        w.end = Fixed(std::min(int64_t(w.end), leave));
    }
    return true;
}

// Visits the cells [lo, hi) (per axis) that the segment crosses; the visits' parameter ranges
// [tEnter, tExit] meet end to end from t0 to t1 of clipToCells.
template <class Visit>
void walkCells(Vec3 a, Vec3 b, const int lo[3], const int hi[3], Visit&& visit) {
    constexpr float kScale = 0x1p40f;
    WalkStart<int64_t> w;
    if (!startWalk(a, b, lo, hi, kScale, w)) {
        return;
    }
    const float perFixed = (w.t1 - w.t0) / kScale;
    int x = w.cell[0], y = w.cell[1], z = w.cell[2];
    int64_t tx = w.next[0], ty = w.next[1], tz = w.next[2];
    int64_t s = 0;
    float tEnter = w.t0;
    while (s < w.end) {
        // All-ones masks of the axis crossed next: x only when strictly first, then y, then z.
        const int64_t mx = -int64_t((tx < ty) & (tx < tz));
        const int64_t my = ~mx & -int64_t(ty < tz);
        const int64_t mz = ~(mx | my);
        s = std::min(std::min(std::min(tx, ty), tz), w.end);
        const float tExit = s < w.end ? w.t0 + float(s) * perFixed : w.t1; // t1 exactly at the end
        visit(x, y, z, tEnter, tExit);
        tEnter = tExit;
        x += w.step[0] & int(mx), tx += w.delta[0] & mx;
        y += w.step[1] & int(my), ty += w.delta[1] & my;
        z += w.step[2] & int(mz), tz += w.delta[2] & mz;
    }
}

template <class Visit> void walkGrid(Vec3 a, Vec3 b, const int n[3], Visit&& visit) {
    const int origin[3] = {0, 0, 0};
    walkCells(a, b, origin, n, visit);
}

} // namespace ls
