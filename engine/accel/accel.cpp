// Embree 3 implementation of Accel; see accel.h.
#include "accel/accel.h"

#include "accel/alpha_coverage.h"
#include "accel/normal_map.h"
#include "core/packed_normal.h"

#include <cstring>
#include <embree3/rtcore.h>
#include <stdexcept>
#include <string>

namespace ls {

struct Accel::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<AlphaSurface> alphaSurfaces; // one per shape; Embree user data of filtered ones
};

namespace {

void throwOnEmbreeError(RTCDevice device, const char* what) {
    const RTCError error = rtcGetDeviceError(device);
    if (error != RTC_ERROR_NONE) {
        throw std::runtime_error(std::string("Embree failed to ") + what + " (error " +
                                 std::to_string(static_cast<int>(error)) + ")");
    }
}

} // namespace

Accel::Accel(const Scene& scene) : scene_(scene), impl_(std::make_unique<Impl>()) {
    impl_->device = rtcNewDevice("threads=1,set_affinity=0");
    if (!impl_->device) {
        throw std::runtime_error("Embree: could not create a device");
    }
    impl_->scene = rtcNewScene(impl_->device);
    rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
    impl_->alphaSurfaces.resize(scene.shapes.size());
    for (uint32_t shapeIndex = 0; shapeIndex < scene.shapes.size(); ++shapeIndex) {
        const Shape& shape = scene.shapes[shapeIndex];
        const Material& material = scene.materials[shape.material];
        RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(
            rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                    sizeof(Vec3), shape.positions.size()));
        std::memcpy(vertices, shape.positions.data(), shape.positions.size() * sizeof(Vec3));
        auto* indices = static_cast<uint32_t*>(
            rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(uint32_t), shape.triangleCount()));
        std::memcpy(indices, shape.indices.data(), shape.indices.size() * sizeof(uint32_t));
        if (needsAlphaFilter(material)) {
            impl_->alphaSurfaces[shapeIndex] = {&scene, &shape, &material};
            rtcSetGeometryUserData(geometry, &impl_->alphaSurfaces[shapeIndex]);
            rtcSetGeometryIntersectFilterFunction(geometry, &alphaFilter);
            rtcSetGeometryOccludedFilterFunction(geometry, &alphaFilter);
        }
        rtcCommitGeometry(geometry);
        rtcAttachGeometryByID(impl_->scene, geometry, shapeIndex);
        rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(impl_->scene);
    buildShadingRecords();
    throwOnEmbreeError(impl_->device, "build the scene");
}

Accel::~Accel() {
    rtcReleaseScene(impl_->scene);
    rtcReleaseDevice(impl_->device);
}

void* Accel::embreeScene() const {
    return impl_->scene;
}

bool Accel::intersect(const Ray& ray, Hit& hit) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rayHit;
    rayHit.ray.org_x = ray.origin.x;
    rayHit.ray.org_y = ray.origin.y;
    rayHit.ray.org_z = ray.origin.z;
    rayHit.ray.dir_x = ray.direction.x;
    rayHit.ray.dir_y = ray.direction.y;
    rayHit.ray.dir_z = ray.direction.z;
    rayHit.ray.tnear = ray.tmin;
    rayHit.ray.tfar = ray.tmax;
    rayHit.ray.time = 0;
    rayHit.ray.mask = 0xFFFFFFFFu;
    rayHit.ray.id = 0;
    rayHit.ray.flags = 0;
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayHit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &context, &rayHit);
    if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        return false;
    }
    hit.t = rayHit.ray.tfar;
    hit.shape = rayHit.hit.geomID;
    hit.triangle = rayHit.hit.primID;
    hit.u = rayHit.hit.u;
    hit.v = rayHit.hit.v;
    // Embree's Ng points to the counter-clockwise front, as glTF's does (tests/accel checks it).
    hit.ng = {rayHit.hit.Ng_x, rayHit.hit.Ng_y, rayHit.hit.Ng_z};
    return true;
}

void Accel::buildShadingRecords() {
    needsUv_.resize(scene_.shapes.size());
    normalMapped_.resize(scene_.shapes.size());
    firstTriangle_.resize(scene_.shapes.size());
    shading_.resize(scene_.triangleCount());
    uint32_t next = 0;
    for (size_t s = 0; s < scene_.shapes.size(); ++s) {
        const Shape& shape = scene_.shapes[s];
        const Material& m = scene_.materials[shape.material];
        needsUv_[s] = m.isTextured() && (!shape.uvs.empty() || !shape.uvs1.empty());
        normalMapped_[s] = m.normalTexture.present() && !shape.tangents.empty();
        firstTriangle_[s] = next;
        for (size_t t = 0; t < shape.triangleCount(); ++t) {
            const uint32_t* tri = &shape.indices[3 * t];
            TriangleShading& record = shading_[next++];
            const Vec3 p0 = shape.positions[tri[0]];
            const Vec3 ng =
                normalize(cross(shape.positions[tri[1]] - p0, shape.positions[tri[2]] - p0));
            record.flat = true;
            for (int k = 0; k < 3; ++k) {
                const Vec3 n = shape.normals[tri[k]];
                // Authored normals that disagree with the winding (which defines the front in
                // glTF) are turned to the front side.
                const Vec3 front = dot(n, ng) < 0 ? -n : n;
                record.normals[k] = packNormal(front);
                record.flat = record.flat && dot(front, ng) > 0.99999f;
            }
        }
    }
}

SurfaceInteraction Accel::surface(const Ray& ray, const Hit& hit) const {
    SurfaceInteraction si;
    si.position = ray.origin + ray.direction * hit.t;
    si.geometricNormal = normalize(hit.ng);
    si.shadingNormal = si.geometricNormal;
    const TriangleShading& record = shading_[firstTriangle_[hit.shape] + hit.triangle];
    const float b0 = 1.0f - hit.u - hit.v;
    if (!record.flat) {
        const Vec3 ns = normalize(unpackNormal(record.normals[0]) * b0 +
                                  unpackNormal(record.normals[1]) * hit.u +
                                  unpackNormal(record.normals[2]) * hit.v);
        if (dot(ns, ns) > 0.5f) {
            si.shadingNormal = ns;
        }
    }
    const Shape& shape = scene_.shapes[hit.shape];
    if (needsUv_[hit.shape]) {
        si.uv = shape.texCoord(0, hit.triangle, hit.u, hit.v);
        si.uv1 = shape.texCoord(1, hit.triangle, hit.u, hit.v);
    }
    if (normalMapped_[hit.shape]) {
        const Vec3 mapped = mappedNormal(scene_, shape, hit.triangle, hit.u, hit.v,
                                         si.shadingNormal, si.geometricNormal, si.uv, si.uv1);
        // The bend works on the side the ray arrives from; the result goes back to the front.
        const Vec3 wo = -ray.direction;
        const float side = dot(wo, si.geometricNormal) >= 0 ? 1.0f : -1.0f;
        si.unmappedNormal = si.shadingNormal;
        si.shadingNormal =
            side * reflectionSafeNormal(side * mapped, side * si.geometricNormal, normalize(wo));
    }
    si.object = shape.object;
    si.material = shape.material;
    si.shape = hit.shape;
    si.triangle = hit.triangle;
    return si;
}

Vec3 offsetRayOrigin(Vec3 position, Vec3 geometricNormal, Vec3 towards) {
    const float scale = 1e-4f * std::max(1.0f, maxComponent(max(position, -position)));
    const float side = dot(geometricNormal, towards) >= 0 ? 1.0f : -1.0f;
    return position + geometricNormal * (side * scale);
}

} // namespace ls
