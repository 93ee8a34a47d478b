// Node transforms of the glTF hierarchy in double precision: local TRS or matrix, composition to
// world space, and the maps applied to points, directions and normals.
#pragma once

#include "core/vec.h"
#include "scene/gltf_diagnostics.h"

#include <array>
#include <optional>
#include <string_view>
#include <tiny_gltf.h>

namespace ls::gltf {

// True for a vector of (about) unit length: what normalize() gives for a usable direction.
inline bool isUnitVector(Vec3 v) {
    return isFinite(v) && dot(v, v) > 0.5f;
}

// A 3x3 linear map, column-major.
struct Mat3d {
    std::array<double, 9> m{};

    Vec3 operator()(Vec3 v) const;
};

// An affine transform, column-major like glTF's node.matrix.
class Transform {
public:
    Transform(); // identity
    explicit Transform(const std::array<double, 16>& columnMajor) : m_(columnMajor) {}

    Transform operator*(const Transform& rhs) const;
    Vec3 point(Vec3 p) const;
    Mat3d linear() const;
    // The unit world direction of the local direction `local`; nothing when the map collapses it.
    std::optional<Vec3> direction(Vec3 local) const;
    // Maps normals like the inverse transpose (up to a positive scale), also when singular.
    Mat3d normalMatrix() const;
    double determinant() const; // of the linear part; negative: mirrors, so windings flip
    bool isFinite() const;

private:
    double at(int row, int col) const { return m_[col * 4 + row]; }

    std::array<double, 16> m_;
};

// The node's local transform (matrix, else T * R * S); fails on malformed or non-finite values.
Transform localTransform(const tinygltf::Node& node, const Diagnostics& diag,
                         std::string_view where);

} // namespace ls::gltf
