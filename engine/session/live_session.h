// A live inspection session, the engine half of a server session: one scene, its photon tracer and
// SPPM image, and the probes, volumes and particle emitters fed by every photon pass. It owns the
// scene (edits change it) and rebuilds its pipeline after an edit, as the paper does after a scene
// change. Not thread-safe: the caller serialises access, except that trace() touches nothing that
// the read accessors expose, so readers may run while a pass is traced (see server/session.h).
#pragma once

#include "inspect/particles.h"
#include "inspect/probe.h"
#include "inspect/volume.h"
#include "sppm/render_job.h"

#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <variant>

namespace ls {

struct ProbeDefinition {
    ProbeShape shape;
    Selection selection;
    int resolution = 32; // texels per cube-map face edge
};

struct VolumeDefinition {
    VolumeBox box;
    VolumeSettings settings;
    Selection selection;
};

struct EmitterDefinition {
    ParticleEmitter emitter;
    Selection selection;
};

// Scene edits. A transform is a column-major 4x4 affine matrix applied in world space to the
// object's current geometry; optional fields leave the value as it is.
struct ObjectTransformEdit {
    ObjectId object = kNoId;
    float matrix[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};
struct MaterialEdit {
    MaterialId material = 0;
    std::optional<Rgb> baseColor;
    std::optional<float> metallic, roughness, transmission, ior;
    std::optional<Rgb> emission;
    std::optional<float> specular, clearcoat, clearcoatRoughness, anisotropyStrength,
        anisotropyRotation;
    std::optional<Rgb> specularColor, attenuation; // attenuation: 1/m
};
struct LightEdit {
    LightId light = kNoId;
    std::optional<Rgb> colour;      // keeps the intensity (the brightest channel's value)
    std::optional<float> intensity; // cd or lx
    std::optional<float> innerConeAngle, outerConeAngle;
};
struct SceneEdits {
    std::vector<ObjectTransformEdit> transforms;
    std::vector<MaterialEdit> materials;
    std::vector<LightEdit> lights;
};

// Applies edits to a copy of the scene; throws std::invalid_argument naming the bad field.
Scene editedScene(const Scene& scene, const SceneEdits& edits);

enum class ToolKind : uint8_t { Probe, Volume, Emitter };
// "probe", "volume", "emitter": for messages and records.
constexpr const char* toolKindName(ToolKind kind) {
    constexpr const char* kNames[] = {"probe", "volume", "emitter"};
    return kNames[size_t(kind)];
}
// A tool's definition; its index is its ToolKind.
using ToolDefinition = std::variant<ProbeDefinition, VolumeDefinition, EmitterDefinition>;

class LiveSession {
public:
    // The scene version, its accelerator, tracer and SPPM renderer.
    struct Pipeline {
        // First: the accelerator and everything after refer to it. Shared so that an event being
        // encoded off the session's lock can still name the scene's objects after an edit.
        std::shared_ptr<const Scene> scene;
        Accel accel;
        TracerBackend tracer; // Embree, or OpenCL with Embree as its fall back
        SppmRenderer renderer;
        Pipeline(std::unique_ptr<Scene> scene, const RenderSettings& settings, const Camera& camera,
                 ThreadPool& pool);
    };

    LiveSession(Scene scene, RenderSettings settings, std::optional<Camera> camera,
                ThreadPool& pool);
    ~LiveSession();

    // Traces the next photon pass into the session's batch and gathers the image's estimates of
    // it for the current camera (SppmRenderer::gatherPass), the bulk of a pass's work. Changes
    // nothing readers see. Once `viewChanging` is true (a camera change is on its way) the
    // photon pass may be cut short (PhotonTracer::trace) and the gather stops.
    void trace(const std::atomic<bool>* viewChanging = nullptr);
    // Adds the traced pass to the image (unless `image` is false: the view has changed since it
    // was traced; a gather that was abandoned is done again) and feeds it to every tool, steps
    // the particles. Returns the pass's statistics (trace and gather times included).
    IterationStats consume(bool image = true);

    // A camera change resets the image only. What the new view shows before its first pass is
    // consumed, from the last traced pass: nothing, a preview (SppmRenderer::preview, a sixteenth
    // of a pass's camera work: a view that renders on gets a first frame at once), or the pass
    // gathered again in full (a paused view's exact first iteration).
    enum class FirstLook : uint8_t { None, Preview, Full };
    static constexpr int kPreviewStride = 4; // pixels per preview pixel along each axis
    void setCamera(const Camera& camera, FirstLook look);
    // New settings or a new scene: a fresh pipeline and every accumulator reset. The pipeline is
    // built apart from the session so that a caller can build it off its lock (an accelerator
    // build takes seconds for millions of triangles) and swap it in with replace().
    static std::unique_ptr<Pipeline> buildPipeline(Scene scene, const RenderSettings& settings,
                                                   const Camera& camera, ThreadPool& pool);
    void replace(std::unique_ptr<Pipeline> pipeline, RenderSettings settings);

    // Adds a probe, volume or emitter; returns its id.
    uint32_t addTool(ToolDefinition definition);
    // Replaces a tool's definition under the same id, clearing what it gathered; throws
    // std::out_of_range when there is no tool `id` of the definition's kind.
    void updateTool(uint32_t id, ToolDefinition definition);
    // Returns false when there is no such tool.
    bool removeTool(uint32_t id);
    // The id the next tool gets. A session restored after a restart continues from its saved one,
    // so that ids of removed tools are not handed out again.
    uint32_t nextToolId() const { return nextToolId_; }
    void continueToolIdsFrom(uint32_t next) { nextToolId_ = std::max(nextToolId_, next); }

    const Scene& scene() const;
    std::shared_ptr<const Scene> sharedScene() const;
    // The memory this session would hold with `settings` and its tools, but for the tool
    // `excluding` (0: none) (session/memory_estimate.h).
    uint64_t estimatedBytes(const RenderSettings& settings, uint32_t excluding = 0) const;
    const RenderSettings& settings() const { return settings_; }
    const Camera& camera() const { return camera_; }
    const SppmRenderer& renderer() const;
    uint64_t pass() const { return pass_; }       // passes consumed since the last reset
    uint64_t photons() const { return photons_; } // photons consumed since the last reset
    std::map<uint32_t, ToolKind> tools() const;
    // nullptr when there is no such tool of that kind.
    const Probe* probe(uint32_t id) const;
    const Volume* volume(uint32_t id) const;
    const ParticleField* emitter(uint32_t id) const;

private:
    struct Tool {
        ToolDefinition definition;
        std::unique_ptr<SegmentConsumer> consumer;
    };
    std::unique_ptr<SegmentConsumer> makeConsumer(const Tool& tool) const;
    uint32_t add(Tool tool);

    ThreadPool& pool_;
    RenderSettings settings_;
    Camera camera_;
    std::unique_ptr<Pipeline> pipeline_;
    SegmentBatch batch_;
    bool batchTraced_ = false;   // batch_ holds a pass of the current pipeline
    bool imageGathered_ = false; // and the renderer holds its estimates for the current camera
    double traceSeconds_ = 0, gatherSeconds_ = 0;
    uint64_t pass_ = 0, photons_ = 0;
    std::map<uint32_t, Tool> tools_;
    uint32_t nextToolId_ = 1;
};

} // namespace ls
