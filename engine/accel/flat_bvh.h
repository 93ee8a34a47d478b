// The flat BVH for the OpenCL backend: a binary SAH tree built on the host by Embree's
// rtcBuildBVH and stored as two plain arrays (32-byte nodes in depth-first order, 48-byte
// triangles in leaf order) that are uploaded to a device as they are. intersect() walks the same
// layout on the host the way the device kernel does, so tests can check the tree against Embree.
#pragma once

#include "accel/accel.h"

#include <cstdint>
#include <vector>

namespace ls {

// Interior (count == 0): the left child follows the node, `link` is the right child.
// Leaf (count > 0): triangles [link, link + count).
struct FlatBvhNode {
    float lo[3];
    uint32_t link;
    float hi[3];
    uint32_t count;
};
static_assert(sizeof(FlatBvhNode) == 32, "a flat BVH node is 32 bytes");

// A triangle as corner and edges (Moller-Trumbore), with the shape and triangle it came from.
struct FlatTriangle {
    float v0[3];
    uint32_t shape;
    float e1[3]; // v1 - v0
    uint32_t triangle;
    float e2[3]; // v2 - v0
    uint32_t padding = 0;
};
static_assert(sizeof(FlatTriangle) == 48, "a flat triangle is 48 bytes");

class FlatBvh {
public:
    explicit FlatBvh(const Scene& scene);

    const std::vector<FlatBvhNode>& nodes() const { return nodes_; }
    const std::vector<FlatTriangle>& triangles() const { return triangles_; }
    int depth() const { return depth_; }
    size_t bytes() const {
        return nodes_.size() * sizeof(FlatBvhNode) + triangles_.size() * sizeof(FlatTriangle);
    }

    // Closest hit within [tmin, tmax], with the same hit record as Accel::intersect.
    bool intersect(const Ray& ray, Hit& hit) const;

    // Traversal stack entries a walk can need (the device kernel's stack must hold this many).
    static constexpr int kMaxDepth = 48;

private:
    std::vector<FlatBvhNode> nodes_;
    std::vector<FlatTriangle> triangles_;
    int depth_ = 0;
};

} // namespace ls
