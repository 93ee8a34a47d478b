// Ray queries against the scene: an Embree 3 BVH over every shape in world space, with glTF's
// alpha modes applied. Maps each hit to the object id, material, geometric and shading normal
// (normal-mapped) and texture coordinates of the surface.
#pragma once

#include "core/packed_normal.h"
#include "scene/scene.h"

#include <cmath>
#include <memory>
#include <vector>

namespace ls {

struct Ray {
    Vec3 origin;
    Vec3 direction; // need not be unit length; t is in units of its length
    float tmin = 0.0f;
    float tmax = INFINITY;
};

// What a ray hit, before any shading work.
struct Hit {
    float t = INFINITY;
    uint32_t shape = kNoId;
    uint32_t triangle = kNoId;
    float u = 0, v = 0; // barycentrics of vertices 1 and 2
    Vec3 ng;            // unnormalised geometric normal, counter-clockwise front
};

// The surface at a hit, in world space.
struct SurfaceInteraction {
    Vec3 position;
    Vec3 geometricNormal; // unit, front side by the triangle's counter-clockwise winding
    Vec3 shadingNormal;   // unit, interpolated vertex normal (normal-mapped where the material
                          // has a map), on the geometric normal's side
    Vec3 unmappedNormal;  // the interpolated normal before the normal map bent it; zero where
                          // no map applies (see shading/bump_shadowing.h)
    Vec2 uv;              // TEXCOORD_0
    Vec2 uv1;             // TEXCOORD_1
    ObjectId object = kNoId;
    MaterialId material = 0;
    uint32_t shape = kNoId;
    uint32_t triangle = kNoId;
};

class Accel {
public:
    explicit Accel(const Scene& scene);
    ~Accel();
    Accel(const Accel&) = delete;
    Accel& operator=(const Accel&) = delete;

    // Closest hit along the ray within [tmin, tmax]; false when the ray escapes. Surfaces that
    // alphaMode MASK cuts away, or BLEND lets the ray through, are not hit (alpha_coverage.h).
    bool intersect(const Ray& ray, Hit& hit) const;
    SurfaceInteraction surface(const Ray& ray, const Hit& hit) const;

    const Scene& scene() const { return scene_; }
    // Raw Embree handle, for benchmarks that measure the bare ray rate.
    void* embreeScene() const;

private:
    void buildShadingRecords();

    // The vertex normals of one triangle in 20 bytes, so a hit costs at most one memory miss
    // instead of up to seven (indices, three positions, three normals); the geometric normal
    // comes with Embree's hit.
    struct TriangleShading {
        PackedNormal normals[3]; // unit vertex normals, on the geometric normal's side
        bool flat;               // all three equal the geometric normal: nothing to interpolate
    };
    struct Impl;
    const Scene& scene_;
    std::unique_ptr<Impl> impl_;
    std::vector<TriangleShading> shading_; // all triangles, shape after shape
    std::vector<uint32_t> firstTriangle_;  // per shape: index of its first record
    std::vector<bool> needsUv_;            // per shape: its material has textures
    std::vector<bool> normalMapped_;       // per shape: it has a normal map and tangents
};

// Ray origin nudged off a surface to the side of `towards`, so the next ray does not hit it again.
Vec3 offsetRayOrigin(Vec3 position, Vec3 geometricNormal, Vec3 towards);

} // namespace ls
