// Double-precision node transforms; see gltf_transform.h.
#include "scene/gltf_transform.h"

#include "scene/gltf_values.h"

#include <algorithm>
#include <cmath>

namespace ls::gltf {

Vec3 Mat3d::operator()(Vec3 v) const {
    const double x = v.x, y = v.y, z = v.z;
    const auto row = [&](int r) {
        return static_cast<float>(m[r] * x + m[3 + r] * y + m[6 + r] * z);
    };
    return {row(0), row(1), row(2)};
}

Transform::Transform() : m_{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1} {}

Transform Transform::operator*(const Transform& rhs) const {
    std::array<double, 16> out{};
    for (int col = 0; col < 4; ++col) {
        for (int row = 0; row < 4; ++row) {
            double sum = 0;
            for (int k = 0; k < 4; ++k) {
                sum += at(row, k) * rhs.at(k, col);
            }
            out[col * 4 + row] = sum;
        }
    }
    return Transform(out);
}

Vec3 Transform::point(Vec3 p) const {
    const double x = p.x, y = p.y, z = p.z;
    const auto row = [&](int r) {
        return static_cast<float>(at(r, 0) * x + at(r, 1) * y + at(r, 2) * z + at(r, 3));
    };
    return {row(0), row(1), row(2)};
}

Mat3d Transform::linear() const {
    return {{m_[0], m_[1], m_[2], m_[4], m_[5], m_[6], m_[8], m_[9], m_[10]}};
}

std::optional<Vec3> Transform::direction(Vec3 local) const {
    const Vec3 d = normalize(linear()(local));
    return isUnitVector(d) ? std::optional<Vec3>(d) : std::nullopt;
}

Mat3d Transform::normalMatrix() const {
    // The cofactor matrix is det * inverse transpose; the sign of det keeps the orientation.
    const Mat3d a = linear();
    const auto e = [&](int row, int col) { return a.m[col * 3 + row]; };
    Mat3d c;
    for (int col = 0; col < 3; ++col) {
        for (int row = 0; row < 3; ++row) {
            const int r0 = (row + 1) % 3, r1 = (row + 2) % 3;
            const int c0 = (col + 1) % 3, c1 = (col + 2) % 3;
            c.m[col * 3 + row] = e(r0, c0) * e(r1, c1) - e(r0, c1) * e(r1, c0);
        }
    }
    if (determinant() < 0) {
        for (double& v : c.m) {
            v = -v;
        }
    }
    return c;
}

double Transform::determinant() const {
    return at(0, 0) * (at(1, 1) * at(2, 2) - at(1, 2) * at(2, 1)) -
           at(0, 1) * (at(1, 0) * at(2, 2) - at(1, 2) * at(2, 0)) +
           at(0, 2) * (at(1, 0) * at(2, 1) - at(1, 1) * at(2, 0));
}

bool Transform::isFinite() const {
    return std::all_of(m_.begin(), m_.end(), [](double v) { return std::isfinite(v); });
}

Transform localTransform(const tinygltf::Node& node, const Diagnostics& diag,
                         std::string_view where) {
    requireNumbers(node.matrix, 0, 16, "matrix", diag, where);
    requireNumbers(node.translation, 0, 3, "translation", diag, where);
    requireNumbers(node.rotation, 0, 4, "rotation", diag, where);
    requireNumbers(node.scale, 0, 3, "scale", diag, where);
    if (!node.matrix.empty()) {
        std::array<double, 16> m{};
        std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
        return Transform(m);
    }
    const std::vector<double> t =
        node.translation.empty() ? std::vector<double>{0, 0, 0} : node.translation;
    const std::vector<double> s = node.scale.empty() ? std::vector<double>{1, 1, 1} : node.scale;
    const std::vector<double> q =
        node.rotation.empty() ? std::vector<double>{0, 0, 0, 1} : node.rotation;
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(len > 0) || !std::isfinite(len)) {
        diag.fail("rotation quaternion has zero or non-finite length", where);
    }
    const double x = q[0] / len, y = q[1] / len, z = q[2] / len, w = q[3] / len;
    const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    std::array<double, 16> m{};
    for (int col = 0; col < 3; ++col) {
        for (int row = 0; row < 3; ++row) {
            m[col * 4 + row] = r[row][col] * s[col];
        }
        m[12 + col] = t[col];
    }
    m[15] = 1;
    return Transform(m);
}

} // namespace ls::gltf
