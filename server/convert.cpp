// API <-> engine conversions with validation; see convert.h.
#include "server/convert.h"

#include "server/api_error.h"
#include "session/memory_estimate.h"
#include "trace/light_sampler.h"

#include <algorithm>
#include <cmath>

namespace ls::server {

namespace {

float finite(float v, const std::string& field) {
    if (!std::isfinite(v)) {
        throw invalidArgument(field, "must be a finite number");
    }
    return v;
}

float positive(float v, const std::string& field) {
    if (!(finite(v, field) > 0)) {
        throw invalidArgument(field, "must be > 0");
    }
    return v;
}

// A zero field takes the default; anything else must lie in [lo, hi].
template <class T> T defaulted(T v, T fallback, T lo, T hi, const std::string& field) {
    if constexpr (std::is_floating_point_v<T>) {
        finite(v, field);
    }
    if (v == T(0)) {
        return fallback;
    }
    if (!(v >= lo && v <= hi)) {
        throw invalidArgument(field, "must be in [" + std::to_string(lo) + ", " +
                                         std::to_string(hi) + "] (0 for the default)");
    }
    return v;
}

// One row per API enum value but UNSPECIFIED: each table serves both directions.
template <class Api, class Engine> struct EnumPair {
    Api api;
    Engine engine;
};

template <class Api, class Engine, size_t N>
Engine fromProto(const EnumPair<Api, Engine> (&table)[N], Api value, Engine unspecified,
                 const std::string& field) {
    if (int(value) == 0) {
        return unspecified;
    }
    for (const auto& row : table) {
        if (row.api == value) {
            return row.engine;
        }
    }
    throw invalidArgument(field, "unknown value " + std::to_string(int(value)));
}

template <class Api, class Engine, size_t N>
Api toProto(const EnumPair<Api, Engine> (&table)[N], Engine value) {
    for (const auto& row : table) {
        if (row.engine == value) {
            return row.api;
        }
    }
    throw std::logic_error("an engine enum value without an API value");
}

constexpr EnumPair<pb::FrameKind, bool> kFrameKinds[] = {
    {pb::FRAME_KIND_BEAUTY, false},
    {pb::FRAME_KIND_FALSE_COLOUR, true},
};

constexpr EnumPair<pb::FrameEncoding, ImageEncoding> kEncodings[] = {
    {pb::FRAME_ENCODING_PNG, ImageEncoding::Png},
    {pb::FRAME_ENCODING_JPEG, ImageEncoding::Jpeg},
    {pb::FRAME_ENCODING_HALF, ImageEncoding::Half},
};

constexpr EnumPair<pb::FalseColourQuantity, FalseColourQuantity> kQuantities[] = {
    {pb::FALSE_COLOUR_QUANTITY_ILLUMINANCE, FalseColourQuantity::Illuminance},
    {pb::FALSE_COLOUR_QUANTITY_LUMINANCE, FalseColourQuantity::Luminance},
    {pb::FALSE_COLOUR_QUANTITY_RGB_MEAN, FalseColourQuantity::RgbMean},
};

constexpr EnumPair<pb::ColourMap, ColourMapId> kColourMaps[] = {
    {pb::COLOUR_MAP_RAINBOW, ColourMapId::Rainbow},
    {pb::COLOUR_MAP_HEATED_BODY, ColourMapId::HeatedBody},
    {pb::COLOUR_MAP_LOCS, ColourMapId::Locs},
    {pb::COLOUR_MAP_HUE, ColourMapId::Hue},
    {pb::COLOUR_MAP_VIRIDIS, ColourMapId::Viridis},
    {pb::COLOUR_MAP_TURBO, ColourMapId::Turbo},
};

constexpr EnumPair<pb::ClusterBy, ClusterBy> kClusterBy[] = {
    {pb::CLUSTER_BY_INTERACTION, ClusterBy::Interaction},
    {pb::CLUSTER_BY_OBJECT, ClusterBy::Object},
};

constexpr EnumPair<pb::SelectionPreset, SelectionPreset> kPresets[] = {
    {pb::SELECTION_PRESET_ALL, SelectionPreset::All},
    {pb::SELECTION_PRESET_DIRECT, SelectionPreset::Direct},
    {pb::SELECTION_PRESET_INDIRECT, SelectionPreset::Indirect},
    {pb::SELECTION_PRESET_DIFFUSE, SelectionPreset::Diffuse},
    {pb::SELECTION_PRESET_SPECULAR, SelectionPreset::Specular},
    {pb::SELECTION_PRESET_CAUSTIC, SelectionPreset::Caustic},
};

constexpr EnumPair<pb::DiscSide, DiscSide> kDiscSides[] = {
    {pb::DISC_SIDE_FRONT, DiscSide::Front},
    {pb::DISC_SIDE_BACK, DiscSide::Back},
    {pb::DISC_SIDE_BOTH, DiscSide::Both},
};

constexpr EnumPair<pb::LightType, LightType> kLightTypes[] = {
    {pb::LIGHT_TYPE_POINT, LightType::Point},
    {pb::LIGHT_TYPE_SPOT, LightType::Spot},
    {pb::LIGHT_TYPE_DIRECTIONAL, LightType::Directional},
    {pb::LIGHT_TYPE_EMISSIVE, LightType::Emissive},
    {pb::LIGHT_TYPE_ENVIRONMENT, LightType::Environment},
};

constexpr EnumPair<pb::EnvironmentKind, EnvironmentSetting::Kind> kEnvironmentKinds[] = {
    {pb::ENVIRONMENT_KIND_NONE, EnvironmentSetting::Kind::None},
    {pb::ENVIRONMENT_KIND_COLOUR, EnvironmentSetting::Kind::Colour},
    {pb::ENVIRONMENT_KIND_MAP, EnvironmentSetting::Kind::File},
};

constexpr EnumPair<pb::InteractionEvent, Event> kEvents[] = {
    {pb::INTERACTION_EVENT_EMISSION, Event::Emission},
    {pb::INTERACTION_EVENT_DIFFUSE, Event::Diffuse},
    {pb::INTERACTION_EVENT_GLOSSY, Event::Glossy},
    {pb::INTERACTION_EVENT_SPECULAR, Event::Specular},
    {pb::INTERACTION_EVENT_TRANSMISSION, Event::Transmission},
    {pb::INTERACTION_EVENT_PROBE, Event::None},
};

constexpr EnumPair<pb::ToolKind, ToolKind> kToolKinds[] = {
    {pb::TOOL_KIND_PROBE, ToolKind::Probe},
    {pb::TOOL_KIND_VOLUME, ToolKind::Volume},
    {pb::TOOL_KIND_EMITTER, ToolKind::Emitter},
};

} // namespace

Vec3 fromProto(const pb::Vec3& v, const std::string& field) {
    return {finite(v.x(), field + ".x"), finite(v.y(), field + ".y"), finite(v.z(), field + ".z")};
}

Rgb fromProto(const pb::Rgb& v, const std::string& field) {
    return {finite(v.r(), field + ".r"), finite(v.g(), field + ".g"), finite(v.b(), field + ".b")};
}

void toProto(Vec3 v, pb::Vec3& out) {
    out.set_x(v.x), out.set_y(v.y), out.set_z(v.z);
}

void toProto(Rgb v, pb::Rgb& out) {
    out.set_r(v.x), out.set_g(v.y), out.set_b(v.z);
}

Camera cameraFromProto(const pb::Camera& c, const std::string& field) {
    Camera camera;
    camera.position = fromProto(c.position(), field + ".position");
    const Vec3 forward = fromProto(c.forward(), field + ".forward");
    const Vec3 up = fromProto(c.up(), field + ".up");
    if (!(length(forward) > 0)) {
        throw invalidArgument(field + ".forward", "must be a non-zero vector");
    }
    camera.forward = normalize(forward);
    const Vec3 side = cross(camera.forward, up);
    if (!(length(side) > 1e-6f)) {
        throw invalidArgument(field + ".up", "must be non-zero and not parallel to forward");
    }
    camera.up = normalize(cross(side, camera.forward));
    camera.yfov = defaulted(c.vertical_fov_radians(), camera.yfov, 1e-3f, 3.1f,
                            field + ".vertical_fov_radians");
    return camera;
}

void toProto(const Camera& camera, pb::Camera& out) {
    toProto(camera.position, *out.mutable_position());
    toProto(camera.forward, *out.mutable_forward());
    toProto(camera.up, *out.mutable_up());
    out.set_vertical_fov_radians(camera.yfov);
}

namespace {

EnvironmentSetting environmentFromProto(const pb::EnvironmentSettings& e,
                                        const SceneFileLookup& sceneFile) {
    EnvironmentSetting out;
    out.kind = fromProto(kEnvironmentKinds, e.kind(), EnvironmentSetting::Kind::Automatic,
                         "settings.environment.kind");
    if (out.kind == EnvironmentSetting::Kind::File) {
        if (e.map_file().empty()) {
            throw invalidArgument("settings.environment.map_file", "is required for kind MAP");
        }
        out.file = sceneFile(e.map_file());
        out.fileName = e.map_file(); // messages name the file as uploaded, not where it is kept
    } else if (!e.map_file().empty()) {
        throw invalidArgument("settings.environment.map_file", "is for kind MAP only");
    }
    if (e.has_colour()) {
        out.colour = server::fromProto(e.colour(), "settings.environment.colour");
        if (std::min({out.colour.x, out.colour.y, out.colour.z}) < 0) {
            throw invalidArgument("settings.environment.colour", "must be >= 0 (cd/m^2)");
        }
    }
    out.strength = e.has_strength() ? finite(e.strength(), "settings.environment.strength") : 1.0f;
    if (out.strength < 0) {
        throw invalidArgument("settings.environment.strength", "must be >= 0");
    }
    out.rotationDegrees = finite(e.rotation_degrees(), "settings.environment.rotation_degrees");
    return out;
}

} // namespace

SceneFileLookup mapLookup(const SceneStore& store, const std::string& sceneId) {
    return [&store, sceneId](const std::string& path) {
        return store.sceneFile(sceneId, path, "settings.environment.map_file").string();
    };
}

std::pair<RenderSettings, pb::RenderSettings> settingsFromProto(const pb::RenderSettings& s,
                                                                const Scene& scene,
                                                                const Limits& limits,
                                                                const SceneFileLookup& sceneFile) {
    pb::RenderSettings filled = s;
    filled.set_width(defaulted<uint32_t>(s.width(), 512, 16, 4096, "settings.width"));
    filled.set_height(defaulted<uint32_t>(s.height(), 512, 16, 4096, "settings.height"));
    filled.set_photons_per_iteration(defaulted<uint64_t>(s.photons_per_iteration(), 200000, 1000,
                                                         limits.maxPhotonsPerIteration,
                                                         "settings.photons_per_iteration"));
    filled.set_max_depth(defaulted<uint32_t>(s.max_depth(), 16, 1, 64, "settings.max_depth"));
    filled.set_alpha(defaulted(s.alpha(), 2.0f / 3.0f, 1e-3f, 0.999f, "settings.alpha"));
    finite(s.initial_radius(), "settings.initial_radius");
    if (s.initial_radius() < 0) {
        throw invalidArgument("settings.initial_radius", "must be >= 0 (0 = automatic)");
    }
    filled.set_seed(s.seed() == 0 ? 1 : s.seed());
    RenderSettings engine;
    engine.sppm.width = int(filled.width());
    engine.sppm.height = int(filled.height());
    engine.sppm.alpha = filled.alpha();
    engine.sppm.initialRadius = filled.initial_radius();
    engine.sppm.seed = filled.seed();
    engine.sppm.selection = selectionFromProto(s.selection(), scene, "settings.selection");
    engine.trace.seed = filled.seed();
    engine.trace.maxDepth = int(filled.max_depth());
    engine.photonsPerIteration = filled.photons_per_iteration();
    engine.environment = environmentFromProto(s.environment(), sceneFile);
    pb::EnvironmentSettings& environment = *filled.mutable_environment();
    environment.set_strength(engine.environment.strength);
    toProto(engine.environment.colour, *environment.mutable_colour());
    checkSessionMemory(estimatedRenderBytes(engine), limits.maxSessionMemoryBytes, "settings");
    return {engine, filled};
}

Selection selectionFromProto(const pb::Selection& s, const Scene& scene, const std::string& field) {
    if (s.preset() != pb::SELECTION_PRESET_UNSPECIFIED && !s.expression().empty()) {
        throw invalidArgument(field, "give a preset or an expression, not both");
    }
    if (s.expression().empty()) {
        return Selection::preset(
            fromProto(kPresets, s.preset(), SelectionPreset::All, field + ".preset"));
    }
    try {
        return Selection::expression(s.expression(), scene);
    } catch (const std::invalid_argument& e) {
        throw invalidArgument(field, e.what());
    }
}

ProbeDefinition probeFromProto(const pb::ProbeDefinition& p, const Scene& scene) {
    ProbeDefinition d;
    if (p.has_sphere()) {
        SphereProbe sphere;
        sphere.centre = fromProto(p.sphere().centre(), "probe.sphere.centre");
        sphere.radius = positive(p.sphere().radius(), "probe.sphere.radius");
        d.shape = sphere;
    } else if (p.has_disc()) {
        DiscProbe disc;
        disc.centre = fromProto(p.disc().centre(), "probe.disc.centre");
        const Vec3 n = fromProto(p.disc().normal(), "probe.disc.normal");
        if (!(length(n) > 0)) {
            throw invalidArgument("probe.disc.normal", "must be a non-zero vector");
        }
        disc.normal = normalize(n);
        disc.radius = positive(p.disc().radius(), "probe.disc.radius");
        disc.side = fromProto(kDiscSides, p.disc().side(), DiscSide::Front, "probe.disc.side");
        d.shape = disc;
    } else {
        throw invalidArgument("probe.shape", "give a sphere or a disc");
    }
    d.selection = selectionFromProto(p.selection(), scene, "probe.selection");
    d.resolution = int(defaulted<uint32_t>(p.resolution(), 32, CubeMapLayout::kMinResolution,
                                           CubeMapLayout::kMaxResolution, "probe.resolution"));
    return d;
}

VolumeDefinition volumeFromProto(const pb::VolumeDefinition& v, const Scene& scene,
                                 const Limits& limits) {
    VolumeDefinition d;
    const bool wholeScene = !v.has_half_extent();
    d.box.centre = wholeScene && !v.has_centre() ? scene.bounds.centre()
                                                 : fromProto(v.centre(), "volume.centre");
    d.box.halfExtent = wholeScene ? scene.bounds.extent() * 0.5f
                                  : fromProto(v.half_extent(), "volume.half_extent");
    if (!(d.box.halfExtent.x > 0 && d.box.halfExtent.y > 0 && d.box.halfExtent.z > 0)) {
        throw invalidArgument("volume.half_extent", "must be > 0 on every axis");
    }
    if (v.has_axis_x() || v.has_axis_y()) {
        const Vec3 x = fromProto(v.axis_x(), "volume.axis_x");
        const Vec3 y = fromProto(v.axis_y(), "volume.axis_y");
        if (!(length(x) > 0) || !(length(cross(x, y)) > 1e-6f)) {
            throw invalidArgument("volume.axis_y", "axes must be non-zero and not parallel");
        }
        d.box.axes[0] = normalize(x);
        d.box.axes[2] = normalize(cross(d.box.axes[0], y));
        d.box.axes[1] = cross(d.box.axes[2], d.box.axes[0]);
    }
    const uint32_t res = v.resolution() == 0 ? 64 : v.resolution();
    if (res > limits.maxVolumeResolution) {
        throw limitExceeded("--max-volume-resolution", limits.maxVolumeResolution,
                            "volume.resolution " + std::to_string(res));
    }
    d.settings.resolution = int(defaulted<uint32_t>(res, 64, Volume::kMinResolution,
                                                    Volume::kMaxResolution, "volume.resolution"));
    d.settings.density = defaulted(v.density(), 1.0f, 1e-9f, 1e9f, "volume.density");
    d.selection = selectionFromProto(v.selection(), scene, "volume.selection");
    return d;
}

EmitterDefinition emitterFromProto(const pb::EmitterDefinition& e, const Scene& scene,
                                   const Limits& limits) {
    EmitterDefinition d;
    ParticleEmitter& p = d.emitter;
    const float diagonal = std::max(1e-3f, scene.bounds.diagonal());
    p.centre = fromProto(e.centre(), "emitter.centre");
    p.radius = positive(e.radius(), "emitter.radius");
    p.spawnPerStep = defaulted(e.spawn_per_step(), 10.0f, 1e-6f, 1e6f, "emitter.spawn_per_step");
    p.lifetime =
        int(defaulted<uint32_t>(e.lifetime_steps(), 100, 1, 1000000, "emitter.lifetime_steps"));
    p.speed = defaulted(e.speed(), 0.02f * diagonal, 1e-9f, 1e9f, "emitter.speed");
    p.trailLength = int(defaulted<uint32_t>(e.trail_length(), 32, 1, 1024, "emitter.trail_length"));
    p.particleRadius =
        defaulted(e.particle_radius(), 0.02f * diagonal, 1e-9f, 1e9f, "emitter.particle_radius");
    const uint32_t max = e.max_particles() == 0 ? 1000 : e.max_particles();
    if (max > limits.maxParticles) {
        throw limitExceeded("--max-particles", limits.maxParticles,
                            "emitter.max_particles " + std::to_string(max));
    }
    p.maxParticles = int(max);
    p.attract = e.attract();
    p.followReflections = e.follow_reflections();
    d.selection = selectionFromProto(e.selection(), scene, "emitter.selection");
    return d;
}

SceneEdits editsFromProto(const pb::EditSceneRequest& r) {
    SceneEdits edits;
    for (int i = 0; i < r.transforms_size(); ++i) {
        const auto& t = r.transforms(i);
        if (t.matrix_size() != 16) {
            throw invalidArgument("transforms[" + std::to_string(i) + "].matrix",
                                  "needs 16 values (column-major 4x4)");
        }
        ObjectTransformEdit e;
        e.object = t.object_id();
        std::copy(t.matrix().begin(), t.matrix().end(), e.matrix);
        edits.transforms.push_back(e);
    }
    for (int i = 0; i < r.materials_size(); ++i) {
        const auto& m = r.materials(i);
        const std::string f = "materials[" + std::to_string(i) + "]";
        MaterialEdit e;
        e.material = m.material_id();
        if (m.has_base_color())
            e.baseColor = fromProto(m.base_color(), f + ".base_color");
        if (m.has_metallic())
            e.metallic = m.metallic();
        if (m.has_roughness())
            e.roughness = m.roughness();
        if (m.has_transmission())
            e.transmission = m.transmission();
        if (m.has_ior())
            e.ior = m.ior();
        if (m.has_emission())
            e.emission = fromProto(m.emission(), f + ".emission");
        if (m.has_specular())
            e.specular = m.specular();
        if (m.has_specular_color())
            e.specularColor = fromProto(m.specular_color(), f + ".specular_color");
        if (m.has_clearcoat())
            e.clearcoat = m.clearcoat();
        if (m.has_clearcoat_roughness())
            e.clearcoatRoughness = m.clearcoat_roughness();
        if (m.has_anisotropy_strength())
            e.anisotropyStrength = m.anisotropy_strength();
        if (m.has_anisotropy_rotation_radians())
            e.anisotropyRotation = m.anisotropy_rotation_radians();
        if (m.has_attenuation())
            e.attenuation = fromProto(m.attenuation(), f + ".attenuation");
        edits.materials.push_back(e);
    }
    for (int i = 0; i < r.lights_size(); ++i) {
        const auto& l = r.lights(i);
        const std::string f = "lights[" + std::to_string(i) + "]";
        LightEdit e;
        e.light = l.light_id();
        if (l.has_color())
            e.colour = fromProto(l.color(), f + ".color");
        if (l.has_intensity())
            e.intensity = l.intensity();
        if (l.has_inner_cone_radians())
            e.innerConeAngle = l.inner_cone_radians();
        if (l.has_outer_cone_radians())
            e.outerConeAngle = l.outer_cone_radians();
        edits.lights.push_back(e);
    }
    return edits;
}

bool falseColourFromProto(pb::FrameKind kind, const std::string& field) {
    return fromProto(kFrameKinds, kind, false, field);
}

ImageEncoding encodingFromProto(pb::FrameEncoding encoding, const std::string& field) {
    return fromProto(kEncodings, encoding, ImageEncoding::Png, field);
}

FalseColourQuantity quantityFromProto(pb::FalseColourQuantity quantity, const std::string& field) {
    return fromProto(kQuantities, quantity, FalseColourQuantity::Illuminance, field);
}

ColourMapId colourMapFromProto(pb::ColourMap map, const std::string& field) {
    return fromProto(kColourMaps, map, ColourMapId::Viridis, field);
}

ClusterBy clusterByFromProto(pb::ClusterBy by, const std::string& field) {
    return fromProto(kClusterBy, by, ClusterBy::Interaction, field);
}

pb::FrameEncoding toProto(ImageEncoding encoding) {
    return toProto(kEncodings, encoding);
}

pb::LightType toProto(LightType type) {
    return toProto(kLightTypes, type);
}

pb::InteractionEvent toProto(Event event) {
    return toProto(kEvents, event);
}

pb::ToolKind toProto(ToolKind kind) {
    return toProto(kToolKinds, kind);
}

pb::SceneInfo sceneSummary(const Scene& scene) {
    pb::SceneInfo out;
    out.set_triangles(scene.triangleCount());
    toProto(scene.bounds.lo, *out.mutable_bounds_min());
    toProto(scene.bounds.hi, *out.mutable_bounds_max());
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        pb::SceneObject* obj = out.add_objects();
        obj->set_id(uint32_t(i));
        obj->set_name(o.name);
        uint64_t triangles = 0;
        for (uint32_t shape : o.shapes) {
            triangles += scene.shapes[shape].triangleCount();
        }
        obj->set_triangles(triangles);
        if (!o.shapes.empty()) {
            obj->set_material(scene.shapes[o.shapes.front()].material);
        }
        if (o.light != kNoId) {
            obj->set_light(o.light);
        }
    }
    const LightSampler sampler(scene);
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        pb::SceneLight* light = out.add_lights();
        light->set_id(uint32_t(i));
        light->set_name(l.name);
        light->set_type(toProto(l.type));
        if (l.type != LightType::Emissive) {
            toProto(l.intensity, *light->mutable_intensity());
        }
        toProto(l.position, *light->mutable_position());
        toProto(l.direction, *light->mutable_direction());
        light->set_inner_cone_radians(l.innerConeAngle);
        light->set_outer_cone_radians(l.outerConeAngle);
        light->set_power_watts(double(luminance(sampler.lightPower(LightId(i)))));
    }
    for (size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& m = scene.materials[i];
        pb::SceneMaterial* mat = out.add_materials();
        mat->set_id(uint32_t(i));
        mat->set_name(m.name);
        toProto(m.baseColor, *mat->mutable_base_color());
        mat->set_metallic(m.metallic);
        mat->set_roughness(m.roughness);
        mat->set_transmission(m.transmission);
        mat->set_ior(m.ior);
        toProto(m.emission, *mat->mutable_emission());
        mat->set_specular(m.specular);
        toProto(m.specularColor, *mat->mutable_specular_color());
        mat->set_clearcoat(m.clearcoat);
        mat->set_clearcoat_roughness(m.clearcoatRoughness);
        mat->set_anisotropy_strength(m.anisotropyStrength);
        mat->set_anisotropy_rotation_radians(m.anisotropyRotation);
        toProto(m.attenuation, *mat->mutable_attenuation());
        mat->set_thin_walled(m.thinWalled);
    }
    for (const Camera& c : scene.cameras) {
        pb::SceneCamera* cam = out.add_cameras();
        cam->set_name(c.name);
        toProto(c, *cam->mutable_camera());
    }
    for (const std::string& w : scene.warnings) {
        out.add_warnings(w);
    }
    return out;
}

void toProto(const StoredScene& s, pb::SceneInfo& out) {
    out = *s.summary;
    out.set_scene_id(s.id);
    out.set_name(s.name);
    out.clear_files();
    for (const StoredFile& f : s.files) {
        pb::UploadFile* file = out.add_files();
        file->set_path(f.path);
        file->set_size(f.size);
        file->set_sha256(f.sha256);
    }
    out.set_uploaded_unix_seconds(s.uploadedUnixSeconds);
}

void toProto(const SessionProgress& p, uint64_t sceneVersion, pb::Progress& out) {
    out.set_iteration(p.iteration);
    out.set_photons(p.photons);
    out.set_photons_per_second(p.photonsPerSecond);
    out.set_radius(p.radius);
    out.set_elapsed_seconds(p.elapsedSeconds);
    out.set_scene_version(sceneVersion);
}

} // namespace ls::server
