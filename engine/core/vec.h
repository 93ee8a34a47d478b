// Small fixed-size vector types (Vec2, Vec3) and the RGB colour type used across the engine.
#pragma once

#include <algorithm>
#include <cmath>

namespace ls {

struct Vec2 {
    float x = 0, y = 0;
};

struct Vec3 {
    float x = 0, y = 0, z = 0;

    constexpr float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr Vec3& operator+=(Vec3 b) {
        x += b.x, y += b.y, z += b.z;
        return *this;
    }
    constexpr Vec3& operator-=(Vec3 b) {
        x -= b.x, y -= b.y, z -= b.z;
        return *this;
    }
    constexpr Vec3& operator*=(float s) {
        x *= s, y *= s, z *= s;
        return *this;
    }
    constexpr Vec3& operator*=(Vec3 b) {
        x *= b.x, y *= b.y, z *= b.z;
        return *this;
    }
};

// Linear RGB, radiometric (see units.h).
using Rgb = Vec3;

constexpr Vec3 operator+(Vec3 a, Vec3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Vec3 operator-(Vec3 a, Vec3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Vec3 operator-(Vec3 a) {
    return {-a.x, -a.y, -a.z};
}
constexpr Vec3 operator*(Vec3 a, Vec3 b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}
constexpr Vec3 operator*(Vec3 a, float s) {
    return {a.x * s, a.y * s, a.z * s};
}
constexpr Vec3 operator*(float s, Vec3 a) {
    return a * s;
}
constexpr Vec3 operator/(Vec3 a, float s) {
    return a * (1.0f / s);
}
constexpr Vec2 operator+(Vec2 a, Vec2 b) {
    return {a.x + b.x, a.y + b.y};
}
constexpr Vec2 operator*(Vec2 a, float s) {
    return {a.x * s, a.y * s};
}

constexpr float dot(Vec3 a, Vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float length(Vec3 a) {
    return std::sqrt(dot(a, a));
}
inline Vec3 normalize(Vec3 a) {
    const float len = length(a);
    return len > 0 ? a / len : Vec3{};
}
constexpr Vec3 min(Vec3 a, Vec3 b) {
    return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
constexpr Vec3 max(Vec3 a, Vec3 b) {
    return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
constexpr float maxComponent(Vec3 a) {
    return std::max(a.x, std::max(a.y, a.z));
}
constexpr float average(Vec3 a) {
    return (a.x + a.y + a.z) / 3.0f;
}
inline bool isFinite(Vec3 a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// Mirror reflection of the direction `w` (pointing away from the surface) about `n`.
constexpr Vec3 reflect(Vec3 w, Vec3 n) {
    return 2.0f * dot(w, n) * n - w;
}

// Rec. 709 luminance weights of linear RGB.
constexpr float luminance(Rgb c) {
    return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
}

// Axis-aligned bounding box; empty until something is added.
struct Bounds3 {
    Vec3 lo{INFINITY, INFINITY, INFINITY};
    Vec3 hi{-INFINITY, -INFINITY, -INFINITY};

    void add(Vec3 p) { lo = min(lo, p), hi = max(hi, p); }
    void add(const Bounds3& b) { lo = min(lo, b.lo), hi = max(hi, b.hi); }
    bool empty() const { return lo.x > hi.x; }
    Vec3 centre() const { return (lo + hi) * 0.5f; }
    Vec3 extent() const { return empty() ? Vec3{} : hi - lo; }
    float diagonal() const { return length(extent()); }
};

// Orthonormal frame around a unit normal (Duff et al. 2017, branchless).
struct Frame {
    Vec3 t, b, n;

    explicit Frame(Vec3 normal) : n(normal) {
        const float sign = std::copysign(1.0f, n.z);
        const float a = -1.0f / (sign + n.z);
        const float c = n.x * n.y * a;
        t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
        b = {c, sign + n.y * n.y * a, -n.y};
    }
    Vec3 toWorld(Vec3 v) const { return t * v.x + b * v.y + n * v.z; }
    Vec3 toLocal(Vec3 v) const { return {dot(v, t), dot(v, b), dot(v, n)}; }
};

} // namespace ls
