// The live session's pipeline, passes and tools; see live_session.h.
#include "session/live_session.h"

#include "core/units.h"
#include "scene/gltf_lights.h"
#include "session/environment_setting.h"
#include "session/memory_estimate.h"
#include "sppm/camera_rays.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <spdlog/spdlog.h>
#include <sstream>
#include <stdexcept>

namespace ls {

LiveSession::Pipeline::Pipeline(std::unique_ptr<Scene> s, const RenderSettings& settings,
                                const Camera& camera, ThreadPool& pool)
    : scene(std::move(s)), accel(*scene),
      tracer(makePhotonTracer(accel, pool, settings.trace, settings.devices)),
      renderer(accel, camera, [&] {
          SppmSettings sppm = settings.sppm;
          sppm.photonsPerPass = settings.photonsPerIteration;
          return sppm;
      }()) {}

namespace {

void requireUnit(float value, const char* field) {
    if (!(value >= 0 && value <= 1)) {
        throw std::invalid_argument(std::string(field) + " must be in [0, 1]");
    }
}

void requireColour(Rgb c, const char* field, float max) {
    if (!isFinite(c) || c.x < 0 || c.y < 0 || c.z < 0 || maxComponent(c) > max) {
        std::ostringstream message;
        message << field << " must be finite and in [0, " << max << "]";
        throw std::invalid_argument(message.str());
    }
}

// Sets `field` to the edit's value, if it has one, once it passes the check.
void setUnit(const std::optional<float>& value, float& field, const char* name) {
    if (value) {
        requireUnit(*value, name);
        field = *value;
    }
}

void setColour(const std::optional<Rgb>& value, Rgb& field, const char* name, float max) {
    if (value) {
        requireColour(*value, name, max);
        field = *value;
    }
}

Vec3 transformPoint(const float* m, Vec3 p) {
    return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12],
            m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
            m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}

// Normals transform by the inverse transpose of the linear part, i.e. by its cofactor matrix
// (the determinant's scale drops out on normalising; its sign keeps the orientation).
Vec3 transformNormal(const float* m, Vec3 n) {
    const Vec3 c0{m[0], m[1], m[2]}, c1{m[4], m[5], m[6]}, c2{m[8], m[9], m[10]};
    const Vec3 r0 = cross(c1, c2), r1 = cross(c2, c0), r2 = cross(c0, c1);
    const float det = dot(c0, r0);
    const Vec3 t = r0 * n.x + r1 * n.y + r2 * n.z;
    return normalize(det < 0 ? -t : t);
}

void applyTransform(Scene& scene, const ObjectTransformEdit& edit) {
    if (edit.object >= scene.objects.size()) {
        throw std::invalid_argument("transforms.object_id " + std::to_string(edit.object) +
                                    " is not an object of the scene");
    }
    const float* m = edit.matrix;
    for (int i = 0; i < 16; ++i) {
        if (!std::isfinite(m[i])) {
            throw std::invalid_argument("transforms.matrix must be 16 finite numbers");
        }
    }
    const Vec3 c0{m[0], m[1], m[2]}, c1{m[4], m[5], m[6]}, c2{m[8], m[9], m[10]};
    if (std::abs(dot(c0, cross(c1, c2))) < 1e-12f || m[3] != 0 || m[7] != 0 || m[11] != 0 ||
        m[15] != 1) {
        throw std::invalid_argument("transforms.matrix must be an invertible affine matrix "
                                    "(column-major, last row 0 0 0 1)");
    }
    for (uint32_t s : scene.objects[edit.object].shapes) {
        Shape& shape = scene.shapes[s];
        for (Vec3& p : shape.positions) {
            p = transformPoint(m, p);
        }
        for (Vec3& n : shape.normals) {
            n = transformNormal(m, n);
        }
        // Tangents are directions; a mirroring matrix turns the bitangent, so its sign flips.
        const float mirror = dot(c0, cross(c1, c2)) < 0 ? -1.0f : 1.0f;
        for (Tangent& t : shape.tangents) {
            t.direction = normalize(c0 * t.direction.x + c1 * t.direction.y + c2 * t.direction.z);
            t.sign *= mirror;
        }
    }
}

void applyMaterial(Scene& scene, const MaterialEdit& e) {
    if (e.material >= scene.materials.size()) {
        throw std::invalid_argument("materials.material_id " + std::to_string(e.material) +
                                    " is not a material of the scene");
    }
    Material& m = scene.materials[e.material];
    setColour(e.baseColor, m.baseColor, "materials.base_color", 1);
    setUnit(e.metallic, m.metallic, "materials.metallic");
    setUnit(e.roughness, m.roughness, "materials.roughness");
    setUnit(e.transmission, m.transmission, "materials.transmission");
    if (e.ior) {
        if (!(*e.ior >= 1 && *e.ior <= 3)) {
            throw std::invalid_argument("materials.ior must be in [1, 3]");
        }
        m.ior = *e.ior;
    }
    setColour(e.emission, m.emission, "materials.emission", 1e9f);
    setUnit(e.specular, m.specular, "materials.specular");
    setColour(e.specularColor, m.specularColor, "materials.specular_color", 100);
    setUnit(e.clearcoat, m.clearcoat, "materials.clearcoat");
    setUnit(e.clearcoatRoughness, m.clearcoatRoughness, "materials.clearcoat_roughness");
    setUnit(e.anisotropyStrength, m.anisotropyStrength, "materials.anisotropy_strength");
    if (e.anisotropyRotation) {
        if (!std::isfinite(*e.anisotropyRotation)) {
            throw std::invalid_argument("materials.anisotropy_rotation_radians must be finite");
        }
        m.anisotropyRotation = *e.anisotropyRotation;
    }
    setColour(e.attenuation, m.attenuation, "materials.attenuation", 1e6f);
}

void applyLight(Scene& scene, const LightEdit& e) {
    if (e.light >= scene.lights.size() || scene.lights[e.light].type == LightType::Emissive ||
        scene.lights[e.light].type == LightType::Environment) {
        throw std::invalid_argument("lights.light_id " + std::to_string(e.light) +
                                    " is not a point, spot or directional light of the scene "
                                    "(edit an emitting object's material, or the environment "
                                    "setting, instead)");
    }
    Light& l = scene.lights[e.light];
    const float oldIntensity = maxComponent(l.intensity);
    Rgb colour = oldIntensity > 0 ? l.intensity / oldIntensity : Rgb{1, 1, 1};
    float intensity = oldIntensity;
    if (e.colour) {
        requireColour(*e.colour, "lights.color", 1);
        colour = *e.colour;
    }
    if (e.intensity) {
        if (!(*e.intensity >= 0) || !std::isfinite(*e.intensity)) {
            throw std::invalid_argument("lights.intensity must be a finite number >= 0");
        }
        intensity = *e.intensity;
    }
    l.intensity = colour * intensity;
    const float inner = e.innerConeAngle.value_or(l.innerConeAngle);
    const float outer = e.outerConeAngle.value_or(l.outerConeAngle);
    if ((e.innerConeAngle || e.outerConeAngle) &&
        (l.type != LightType::Spot || !(inner >= 0 && inner < outer && outer <= kPi / 2))) {
        throw std::invalid_argument("lights cone angles apply to spot lights only and need "
                                    "0 <= inner_cone_radians < outer_cone_radians <= pi/2");
    }
    l.innerConeAngle = inner, l.outerConeAngle = outer;
}

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

Scene editedScene(const Scene& scene, const SceneEdits& edits) {
    Scene out = scene;
    for (const ObjectTransformEdit& t : edits.transforms) {
        applyTransform(out, t);
    }
    for (const MaterialEdit& m : edits.materials) {
        applyMaterial(out, m);
    }
    for (const LightEdit& l : edits.lights) {
        applyLight(out, l);
    }
    // An object whose material now emits becomes a light, as at load time.
    gltf::appendEmissiveLights(out);
    out.bounds = Bounds3();
    for (const Shape& shape : out.shapes) {
        for (const Vec3& p : shape.positions) {
            out.bounds.add(p);
        }
    }
    return out;
}

LiveSession::LiveSession(Scene scene, RenderSettings settings, std::optional<Camera> camera,
                         ThreadPool& pool)
    : pool_(pool), settings_(settings), camera_(camera ? *camera : defaultCamera(scene)) {
    pipeline_ = buildPipeline(std::move(scene), settings_, camera_, pool_);
}

LiveSession::~LiveSession() = default;

std::unique_ptr<LiveSession::Pipeline> LiveSession::buildPipeline(Scene scene,
                                                                  const RenderSettings& settings,
                                                                  const Camera& camera,
                                                                  ThreadPool& pool) {
    const std::string note = applyEnvironment(scene, settings.environment);
    if (!note.empty()) {
        spdlog::info("{}: {}", scene.source, note);
    }
    return std::make_unique<Pipeline>(std::make_unique<Scene>(std::move(scene)), settings, camera,
                                      pool);
}

void LiveSession::replace(std::unique_ptr<Pipeline> pipeline, RenderSettings settings) {
    pipeline_ = std::move(pipeline);
    settings_ = settings;
    batchTraced_ = imageGathered_ = false;
    pass_ = photons_ = 0;
    for (auto& [id, tool] : tools_) {
        tool.consumer = makeConsumer(tool);
    }
}

const Scene& LiveSession::scene() const {
    return *pipeline_->scene;
}

std::shared_ptr<const Scene> LiveSession::sharedScene() const {
    return pipeline_->scene;
}

const SppmRenderer& LiveSession::renderer() const {
    return pipeline_->renderer;
}

void LiveSession::trace(const std::atomic<bool>* viewChanging) {
    const auto start = std::chrono::steady_clock::now();
    pipeline_->tracer.tracer->trace(static_cast<uint32_t>(pass_), settings_.photonsPerIteration,
                                    batch_, viewChanging);
    traceSeconds_ = secondsSince(start);
    batchTraced_ = true;
    const auto gatherStart = std::chrono::steady_clock::now();
    imageGathered_ = pipeline_->renderer.gatherPass(batch_, pool_, viewChanging);
    gatherSeconds_ = secondsSince(gatherStart);
}

IterationStats LiveSession::consume(bool image) {
    if (!batchTraced_) {
        throw std::logic_error("LiveSession::consume without a traced pass");
    }
    IterationStats stats;
    stats.traceSeconds = traceSeconds_;
    stats.photons = batch_.photonCount;
    stats.segments = batch_.segmentCount();
    stats.radius = pipeline_->renderer.currentRadius();
    const auto start = std::chrono::steady_clock::now();
    if (image && imageGathered_) {
        pipeline_->renderer.commitPass();
    } else if (image) {
        pipeline_->renderer.consume(batch_, pool_);
    }
    imageGathered_ = false;
    for (auto& [id, tool] : tools_) {
        tool.consumer->consume(batch_, pool_);
        if (auto* field = dynamic_cast<ParticleField*>(tool.consumer.get())) {
            field->step();
        }
    }
    stats.gatherSeconds = gatherSeconds_ + secondsSince(start);
    gatherSeconds_ = 0;
    ++pass_;
    photons_ += batch_.photonCount;
    return stats;
}

void LiveSession::setCamera(const Camera& camera, FirstLook look) {
    camera_ = camera;
    pipeline_->renderer.setCamera(camera);
    imageGathered_ = false; // estimates for the old view
    if (!batchTraced_) {
        return;
    }
    if (look == FirstLook::Preview) {
        pipeline_->renderer.preview(batch_, pool_, kPreviewStride);
    } else if (look == FirstLook::Full) {
        pipeline_->renderer.consume(batch_, pool_);
    }
}

std::unique_ptr<SegmentConsumer> LiveSession::makeConsumer(const Tool& tool) const {
    if (const auto* p = std::get_if<ProbeDefinition>(&tool.definition)) {
        return std::make_unique<Probe>(p->shape, p->selection, p->resolution);
    }
    if (const auto* v = std::get_if<VolumeDefinition>(&tool.definition)) {
        return std::make_unique<Volume>(v->box, v->settings, v->selection);
    }
    const auto& e = std::get<EmitterDefinition>(tool.definition);
    return std::make_unique<ParticleField>(pipeline_->accel, e.emitter, e.selection);
}

uint32_t LiveSession::add(Tool tool) {
    tool.consumer = makeConsumer(tool); // throws std::invalid_argument before anything changes
    const uint32_t id = nextToolId_++;
    tools_.emplace(id, std::move(tool));
    return id;
}

uint32_t LiveSession::addTool(ToolDefinition definition) {
    return add({std::move(definition), nullptr});
}

void LiveSession::updateTool(uint32_t id, ToolDefinition definition) {
    auto it = tools_.find(id);
    if (it == tools_.end() || it->second.definition.index() != definition.index()) {
        throw std::out_of_range("no " + std::string(toolKindName(ToolKind(definition.index()))) +
                                " " + std::to_string(id) + " in this session");
    }
    Tool tool{std::move(definition), nullptr};
    tool.consumer = makeConsumer(tool);
    it->second = std::move(tool);
}

bool LiveSession::removeTool(uint32_t id) {
    return tools_.erase(id) > 0;
}

std::map<uint32_t, ToolKind> LiveSession::tools() const {
    std::map<uint32_t, ToolKind> out;
    for (const auto& [id, tool] : tools_) {
        out[id] = ToolKind(tool.definition.index());
    }
    return out;
}

const Probe* LiveSession::probe(uint32_t id) const {
    auto it = tools_.find(id);
    return it == tools_.end() ? nullptr : dynamic_cast<const Probe*>(it->second.consumer.get());
}

const Volume* LiveSession::volume(uint32_t id) const {
    auto it = tools_.find(id);
    return it == tools_.end() ? nullptr : dynamic_cast<const Volume*>(it->second.consumer.get());
}

const ParticleField* LiveSession::emitter(uint32_t id) const {
    auto it = tools_.find(id);
    return it == tools_.end() ? nullptr
                              : dynamic_cast<const ParticleField*>(it->second.consumer.get());
}

uint64_t LiveSession::estimatedBytes(const RenderSettings& settings, uint32_t excluding) const {
    uint64_t bytes = estimatedRenderBytes(settings);
    for (const auto& [id, tool] : tools_) {
        if (id != excluding) {
            bytes += std::visit([&](const auto& d) { return estimatedToolBytes(d, settings); },
                                tool.definition);
        }
    }
    return bytes;
}

} // namespace ls
