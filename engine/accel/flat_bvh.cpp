// Flat BVH built with Embree's rtcBuildBVH; see flat_bvh.h.
#include "accel/flat_bvh.h"

#include <algorithm>
#include <embree3/rtcore.h>
#include <stdexcept>
#include <string>

namespace ls {

namespace {

// The builder's own tree, in Embree's thread-local memory until it is flattened.
struct BuildNode {
    bool leaf;
};
struct BuildInner : BuildNode {
    BuildNode* children[2];
    RTCBounds bounds[2];
};
struct BuildLeaf : BuildNode {
    uint32_t count;
    uint32_t* refs; // shape and triangle of each primitive, in the same allocation
};

void* createInner(RTCThreadLocalAllocator alloc, unsigned int childCount, void*) {
    if (childCount != 2) {
        return nullptr;
    }
    auto* node = static_cast<BuildInner*>(rtcThreadLocalAlloc(alloc, sizeof(BuildInner), 16));
    node->leaf = false;
    return node;
}

void setChildren(void* nodePtr, void** children, unsigned int, void*) {
    auto* node = static_cast<BuildInner*>(nodePtr);
    node->children[0] = static_cast<BuildNode*>(children[0]);
    node->children[1] = static_cast<BuildNode*>(children[1]);
}

void setBounds(void* nodePtr, const RTCBounds** bounds, unsigned int, void*) {
    auto* node = static_cast<BuildInner*>(nodePtr);
    node->bounds[0] = *bounds[0];
    node->bounds[1] = *bounds[1];
}

void* createLeaf(RTCThreadLocalAllocator alloc, const RTCBuildPrimitive* prims, size_t count,
                 void*) {
    auto* leaf = static_cast<BuildLeaf*>(
        rtcThreadLocalAlloc(alloc, sizeof(BuildLeaf) + count * 2 * sizeof(uint32_t), 16));
    leaf->leaf = true;
    leaf->count = static_cast<uint32_t>(count);
    leaf->refs = reinterpret_cast<uint32_t*>(leaf + 1);
    for (size_t i = 0; i < count; ++i) {
        leaf->refs[2 * i] = prims[i].geomID;
        leaf->refs[2 * i + 1] = prims[i].primID;
    }
    return leaf;
}

void copy3(float (&to)[3], Vec3 v) {
    to[0] = v.x, to[1] = v.y, to[2] = v.z;
}

Vec3 vec3(const float (&v)[3]) {
    return {v[0], v[1], v[2]};
}

// Writes the subtree below `node` (whose box is `box`) depth-first; returns its depth.
struct Flattener {
    const Scene& scene;
    std::vector<FlatBvhNode>& nodes;
    std::vector<FlatTriangle>& triangles;

    int write(const BuildNode* node, const RTCBounds& box) {
        const size_t index = nodes.size();
        FlatBvhNode& flat = nodes.emplace_back();
        flat.lo[0] = box.lower_x, flat.lo[1] = box.lower_y, flat.lo[2] = box.lower_z;
        flat.hi[0] = box.upper_x, flat.hi[1] = box.upper_y, flat.hi[2] = box.upper_z;
        if (node->leaf) {
            const auto* leaf = static_cast<const BuildLeaf*>(node);
            flat.link = static_cast<uint32_t>(triangles.size());
            flat.count = leaf->count;
            for (uint32_t i = 0; i < leaf->count; ++i) {
                addTriangle(leaf->refs[2 * i], leaf->refs[2 * i + 1]);
            }
            return 1;
        }
        const auto* inner = static_cast<const BuildInner*>(node);
        const int left = write(inner->children[0], inner->bounds[0]);
        const auto right = static_cast<uint32_t>(nodes.size());
        const int rightDepth = write(inner->children[1], inner->bounds[1]);
        nodes[index].link = right; // `flat` may have moved with the vector
        nodes[index].count = 0;
        return 1 + std::max(left, rightDepth);
    }

    void addTriangle(uint32_t shapeIndex, uint32_t triangle) {
        const Shape& shape = scene.shapes[shapeIndex];
        const uint32_t* t = &shape.indices[3 * size_t(triangle)];
        const Vec3 p0 = shape.positions[t[0]];
        FlatTriangle& flat = triangles.emplace_back();
        copy3(flat.v0, p0);
        copy3(flat.e1, shape.positions[t[1]] - p0);
        copy3(flat.e2, shape.positions[t[2]] - p0);
        flat.shape = shapeIndex;
        flat.triangle = triangle;
    }
};

// Slab test: entry distance of the ray into the node's box, or INFINITY when it misses.
float boxEntry(const FlatBvhNode& node, Vec3 origin, Vec3 inverseDir, float tmin, float tmax) {
    for (int a = 0; a < 3; ++a) {
        const float t0 = (node.lo[a] - origin[a]) * inverseDir[a];
        const float t1 = (node.hi[a] - origin[a]) * inverseDir[a];
        tmin = std::max(tmin, std::min(t0, t1));
        tmax = std::min(tmax, std::max(t0, t1));
    }
    return tmin <= tmax ? tmin : INFINITY;
}

} // namespace

FlatBvh::FlatBvh(const Scene& scene) {
    std::vector<RTCBuildPrimitive> prims;
    prims.reserve(scene.triangleCount());
    for (uint32_t s = 0; s < scene.shapes.size(); ++s) {
        const Shape& shape = scene.shapes[s];
        for (uint32_t t = 0; t < shape.triangleCount(); ++t) {
            Bounds3 box;
            for (int k = 0; k < 3; ++k) {
                box.add(shape.positions[shape.indices[3 * size_t(t) + k]]);
            }
            prims.push_back({box.lo.x, box.lo.y, box.lo.z, s, box.hi.x, box.hi.y, box.hi.z, t});
        }
    }
    if (prims.empty()) {
        return;
    }
    RTCDevice device = rtcNewDevice("set_affinity=0");
    if (!device) {
        throw std::runtime_error("Embree: could not create a device for the flat BVH");
    }
    RTCBVH bvh = rtcNewBVH(device);
    RTCBuildArguments args = rtcDefaultBuildArguments();
    args.buildQuality = RTC_BUILD_QUALITY_MEDIUM;
    args.maxBranchingFactor = 2;
    args.maxDepth = kMaxDepth - 8;
    args.maxLeafSize = 4;
    args.traversalCost = 1.0f;
    args.intersectionCost = 1.0f;
    args.bvh = bvh;
    args.primitives = prims.data();
    args.primitiveCount = prims.size();
    args.primitiveArrayCapacity = prims.capacity();
    args.createNode = createInner;
    args.setNodeChildren = setChildren;
    args.setNodeBounds = setBounds;
    args.createLeaf = createLeaf;
    const auto* root = static_cast<const BuildNode*>(rtcBuildBVH(&args));
    const RTCError error = rtcGetDeviceError(device);
    if (root && error == RTC_ERROR_NONE) {
        const RTCBounds box{scene.bounds.lo.x, scene.bounds.lo.y, scene.bounds.lo.z, 0,
                            scene.bounds.hi.x, scene.bounds.hi.y, scene.bounds.hi.z, 0};
        nodes_.reserve(2 * prims.size());
        triangles_.reserve(prims.size());
        depth_ = Flattener{scene, nodes_, triangles_}.write(root, box);
    }
    rtcReleaseBVH(bvh);
    rtcReleaseDevice(device);
    if (!root || error != RTC_ERROR_NONE) {
        throw std::runtime_error("Embree could not build the flat BVH (error " +
                                 std::to_string(static_cast<int>(error)) + ")");
    }
}

bool FlatBvh::intersect(const Ray& ray, Hit& hit) const {
    if (nodes_.empty()) {
        return false;
    }
    const Vec3 o = ray.origin, d = ray.direction;
    const Vec3 inverseDir{1.0f / d.x, 1.0f / d.y, 1.0f / d.z};
    float tmax = ray.tmax;
    bool found = false;
    uint32_t stack[kMaxDepth];
    int top = 0;
    uint32_t current = 0;
    if (boxEntry(nodes_[0], o, inverseDir, ray.tmin, tmax) == INFINITY) {
        return false;
    }
    for (;;) {
        const FlatBvhNode& node = nodes_[current];
        if (node.count == 0) {
            const uint32_t left = current + 1, right = node.link;
            const float tl = boxEntry(nodes_[left], o, inverseDir, ray.tmin, tmax);
            const float tr = boxEntry(nodes_[right], o, inverseDir, ray.tmin, tmax);
            if (tl != INFINITY || tr != INFINITY) {
                const bool leftFirst = tl <= tr;
                current = leftFirst ? left : right;
                if ((leftFirst ? tr : tl) != INFINITY) {
                    stack[top++] = leftFirst ? right : left;
                }
                continue;
            }
        } else {
            for (uint32_t i = node.link; i < node.link + node.count; ++i) {
                const FlatTriangle& tri = triangles_[i];
                const Vec3 e1 = vec3(tri.e1), e2 = vec3(tri.e2);
                const Vec3 p = cross(d, e2);
                const float det = dot(e1, p);
                if (det == 0.0f) {
                    continue;
                }
                const float inv = 1.0f / det;
                const Vec3 s = o - vec3(tri.v0);
                const float u = dot(s, p) * inv;
                const Vec3 q = cross(s, e1);
                const float v = dot(d, q) * inv;
                const float t = dot(e2, q) * inv;
                if (u >= 0 && v >= 0 && u + v <= 1 && t >= ray.tmin && t <= tmax) {
                    tmax = t;
                    found = true;
                    hit.t = t, hit.u = u, hit.v = v;
                    hit.shape = tri.shape, hit.triangle = tri.triangle;
                    hit.ng = cross(e1, e2);
                }
            }
        }
        // Pop the next subtree that the ray still reaches before the closest hit so far.
        for (;;) {
            if (top == 0) {
                return found;
            }
            current = stack[--top];
            if (boxEntry(nodes_[current], o, inverseDir, ray.tmin, tmax) != INFINITY) {
                break;
            }
        }
    }
}

} // namespace ls
