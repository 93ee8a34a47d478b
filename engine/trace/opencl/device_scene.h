// The scene as the OpenCL kernels read it: the flat BVH, per-triangle vertex normals, shape and
// material records and the emitter table, in the byte layout of kernels/types.cl. Packed once per
// scene on the host, uploaded to every device as it is.
#pragma once

#include "accel/flat_bvh.h"
#include "scene/scene.h"
#include "trace/photon_escape.h"

#include <stdexcept>
#include <vector>

namespace ls {

// A scene the kernels cannot render (what() says why); the caller falls back to Embree.
class UnsupportedOnDevice : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct DeviceTriangleShading {
    float normals[9]; // three unit vertex normals on the front side
    uint32_t flat;    // all three equal the face normal
};
static_assert(sizeof(DeviceTriangleShading) == 40);

struct DeviceShape {
    uint32_t object;
    uint32_t material;
};

struct DeviceMaterial {
    float baseColor[3];
    float metallic, roughness, transmission, ior;
    uint32_t flags; // kThinWalled
    static constexpr uint32_t kThinWalled = 1;
};
static_assert(sizeof(DeviceMaterial) == 32);

enum class DeviceEmitterType : uint32_t { Point, Spot, Directional, Triangle, UniformEnvironment };

struct DeviceEmitter {
    float p0[3];
    DeviceEmitterType type;
    float e1[3];
    uint32_t light;
    float e2[3];
    uint32_t object;
    float normal[3];
    uint32_t doubleSided;
    float power[3];
    float pick;
    float cosOuter, rimWidth; // spots: light_sampler.h
    float cdf;
    float padding;
};
static_assert(sizeof(DeviceEmitter) == 96);

struct DeviceScene {
    FlatBvh bvh;
    std::vector<DeviceTriangleShading> shading; // in the flat BVH's triangle order
    std::vector<DeviceShape> shapes;
    std::vector<DeviceMaterial> materials;
    std::vector<DeviceEmitter> emitters; // only emitters with power; empty: nothing emits
    PhotonEscape escape; // where escaped photons end, as on the CPU (photon_escape.h)

    // Packs the scene; throws UnsupportedOnDevice for what the kernels do not implement yet
    // (textured materials).
    explicit DeviceScene(const Scene& scene);
    size_t bytes() const;
};

} // namespace ls
