// `lightscope probes`, `volumes` and `emitters`; see tools_commands.h.
#include "tools_commands.h"

#include "enum_words.h"
#include "inspect/volume_export.h"
#include "number_list.h"
#include "remote_connection.h"
#include "remote_format.h"
#include "text_file.h"

#include <bit>
#include <cstdio>

namespace ls::cli {

namespace {

static_assert(std::endian::native == std::endian::little, "raw files are written little-endian");

struct ToolTarget {
    std::string session;
    uint32_t tool = 0;
};

pb::ToolRef toolRef(const ToolTarget& t) {
    pb::ToolRef ref;
    ref.set_session_id(t.session);
    ref.set_tool_id(t.tool);
    return ref;
}

// `GROUP NAME SESSION ID` running `body` on the tool.
CLI::App* addToolCommand(CLI::App& group, const std::string& name, const std::string& help,
                         int& exitCode, std::function<int(Remote&, const ToolTarget&)> body) {
    auto target = std::make_shared<ToolTarget>();
    CLI::App* cmd = addRemoteCommand(group, name, help, exitCode,
                                     [target, body](Remote& r) { return body(r, *target); });
    cmd->add_option("session", target->session, "Session id")->required();
    cmd->add_option("id", target->tool, "Tool id")->required();
    return cmd;
}

// `GROUP add SESSION ...`: `request(session)` builds the call, whose ToolInfo is printed.
CLI::App* addAddCommand(CLI::App& group, const std::string& help, int& exitCode,
                        std::function<pb::ToolInfo(Remote&, const std::string&)> request) {
    auto session = std::make_shared<std::string>();
    CLI::App* cmd =
        addRemoteCommand(group, "add", help, exitCode, [session, request](Remote& remote) {
            const pb::ToolInfo tool = request(remote, *session);
            std::printf("%s %u added to session %s\n", enumWord(tool.kind()).c_str(),
                        tool.tool_id(), session->c_str());
            return 0;
        });
    cmd->add_option("session", *session, "Session id")->required();
    return cmd;
}

void addRemoveCommand(CLI::App& group, const std::string& kind, int& exitCode) {
    addToolCommand(group, "remove", "Remove a " + kind + " from a session", exitCode,
                   [kind](Remote& remote, const ToolTarget& t) {
                       remote.call(&pb::SessionService::Stub::RemoveTool, toolRef(t));
                       std::printf("removed %s %u from session %s\n", kind.c_str(), t.tool,
                                   t.session.c_str());
                       return 0;
                   });
}

std::vector<double> rgbJson(const pb::Rgb& c) {
    return {c.r(), c.g(), c.b()};
}
double meanRgb(const pb::Rgb& c) {
    return (double(c.r()) + c.g() + c.b()) / 3;
}
std::vector<double> vecJson(const pb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

// PREFIX.raw (the float32 payload as sent) and PREFIX-counts.raw (uint32 per texel or voxel).
void writeRawPair(const std::string& prefix, const std::string& payload,
                  const google::protobuf::RepeatedField<uint32_t>& counts) {
    writeBinaryFile(prefix + ".raw", payload);
    writeBinaryFile(prefix + "-counts.raw",
                    std::string_view(reinterpret_cast<const char*>(counts.data()),
                                     size_t(counts.size()) * sizeof(uint32_t)));
}

void checkPayload(const std::string& what, size_t bytes, size_t expected) {
    if (bytes != expected) {
        throw std::runtime_error(what + ": the server sent " + std::to_string(bytes) +
                                 " bytes, expected " + std::to_string(expected));
    }
}

// ---- probes ----

struct ProbeOptions {
    std::string sphere, disc;
    SelectionOptions selection;
    uint32_t resolution = 0;
};

pb::ProbeDefinition probeDefinition(const ProbeOptions& o) {
    pb::ProbeDefinition probe;
    if (!o.sphere.empty()) {
        const auto v = numberList(o.sphere, "--sphere", 4);
        *probe.mutable_sphere()->mutable_centre() = vec3(v, 0);
        probe.mutable_sphere()->set_radius(v[3]);
    } else if (!o.disc.empty()) {
        std::string side; // empty: front
        const auto v = numberList(o.disc, "--disc", 7, &side);
        pb::DiscShape& disc = *probe.mutable_disc();
        *disc.mutable_centre() = vec3(v, 0);
        *disc.mutable_normal() = vec3(v, 3);
        disc.set_radius(v[6]);
        disc.set_side(enumValue<pb::DiscSide>(side, "--disc side"));
    } else {
        throw std::runtime_error("probes add: give --sphere x,y,z,r or --disc "
                                 "x,y,z,nx,ny,nz,r[,side]");
    }
    *probe.mutable_selection() = selectionProto(o.selection);
    probe.set_resolution(o.resolution);
    return probe;
}

// The description without the rounded share some servers put first ("38 % lamp -> probe"): the
// share is printed in its own column.
std::string withoutShare(const std::string& description) {
    const auto percent = description.find(" % ");
    if (percent != std::string::npos && percent > 0 &&
        description.find_first_not_of("0123456789.") == percent) {
        return description.substr(percent + 3);
    }
    return description;
}

struct PathOptions {
    float epsilon = 0.1f;
    bool epsilonGiven = false;
    std::string by = "interaction";
};

int printPaths(Remote& remote, const ToolTarget& t, const PathOptions& o) {
    pb::QueryLightPathsRequest request;
    request.set_session_id(t.session);
    request.set_tool_id(t.tool);
    if (o.epsilonGiven) {
        request.set_epsilon(o.epsilon);
    }
    request.set_cluster_by(enumValue<pb::ClusterBy>(o.by, "--by"));
    const auto paths = remote.call(&pb::SessionService::Stub::QueryLightPaths, request);
    std::printf("probe %u at iteration %llu: %d light paths (clustered by %s, each at least "
                "%.3g %% of the probe's luminous flux)\n",
                t.tool, static_cast<unsigned long long>(paths.iteration()), paths.paths_size(),
                o.by.c_str(), 100.0 * double(o.epsilonGiven ? o.epsilon : 0.1f));
    for (const pb::LightPath& p : paths.paths()) {
        std::printf("  %6.2f %%  %10.4g W per pass  %s\n", 100.0 * double(p.share()),
                    meanRgb(p.flux()), withoutShare(p.description()).c_str());
    }
    return 0;
}

int exportProbe(Remote& remote, const ToolTarget& t, const std::string& prefix) {
    const auto u = remote.call(&pb::SessionService::Stub::ExportProbe, toolRef(t));
    const size_t texels = 6 * size_t(u.resolution()) * u.resolution();
    checkPayload("probe radiance", u.radiance().size(), texels * 3 * sizeof(float));
    checkPayload("probe counts", size_t(u.counts_size()), texels);
    writeRawPair(prefix, u.radiance(), u.counts());
    const bool scalar = u.irradiance_kind() == pb::IRRADIANCE_KIND_SCALAR;
    const nlohmann::json json = {
        {"format", "lightscope probe cube map, raw float32"},
        {"file", fileName(prefix + ".raw")},
        {"counts_file", fileName(prefix + "-counts.raw")},
        {"counts_data_type", "uint32"},
        {"resolution", u.resolution()},
        {"dims", {u.resolution(), u.resolution(), 6}},
        {"components", 3},
        {"data_type", "float32"},
        {"byte_order", "little-endian"},
        {"faces", {"+X", "-X", "+Y", "-Y", "+Z", "-Z"}},
        {"order", "texel index (face x N + j) x N + i (OpenGL cube-map faces, i along u, j along "
                  "v); RGB interleaved per texel"},
        {"quantity", "radiance arriving at the probe, averaged over passes (linear Rec.709 RGB)"},
        {"units",
         {{"radiance", "W/(m^2 sr)"},
          {"flux", "W per pass"},
          {"irradiance", "W/m^2"},
          {"illuminance", "lx"}}},
        {"irradiance_kind", scalar ? "scalar (fluence rate: flux over pi r^2)"
                                   : "planar (the disc's gathered side(s))"},
        {"session", t.session},
        {"tool_id", u.tool_id()},
        {"iteration", u.iteration()},
        {"photons_emitted", u.photons_emitted()},
        {"total_flux_W_per_pass", rgbJson(u.total_flux())},
        {"irradiance_W_per_m2", rgbJson(u.irradiance())},
        {"illuminance_lux", u.illuminance_lux()}};
    writeTextFile(prefix + ".json", json.dump(2));
    std::printf("probe %u at iteration %llu, %s photons: total flux %.4g W per pass, %s %.4g lx\n",
                u.tool_id(), static_cast<unsigned long long>(u.iteration()),
                formatCount(double(u.photons_emitted())).c_str(), meanRgb(u.total_flux()),
                scalar ? "scalar illuminance" : "illuminance", u.illuminance_lux());
    std::printf("wrote %s.raw (%ux%u x 6 faces, float32 RGB radiance, W/(m^2 sr)), %s-counts.raw "
                "(uint32 photons per texel) and %s.json\n",
                prefix.c_str(), u.resolution(), u.resolution(), prefix.c_str(), prefix.c_str());
    return 0;
}

void addProbesCommands(CLI::App& app, int& exitCode) {
    CLI::App* group = app.add_subcommand("probes", "Light probes of a session on the server");
    group->require_subcommand(1);

    auto o = std::make_shared<ProbeOptions>();
    CLI::App* add =
        addAddCommand(*group, "Place a light probe (prints its tool id)", exitCode,
                      [o](Remote& remote, const std::string& session) {
                          pb::AddProbeRequest request;
                          request.set_session_id(session);
                          *request.mutable_probe() = probeDefinition(*o);
                          return remote.call(&pb::SessionService::Stub::AddProbe, request);
                      });
    auto* sphere = add->add_option("--sphere", o->sphere, "Sphere probe: x,y,z,r (metres)");
    add->add_option("--disc", o->disc,
                    "Disc probe: x,y,z,nx,ny,nz,r[,front|back|both] (metres; default front)")
        ->excludes(sphere);
    addSelectionOptions(*add, o->selection, "");
    add->add_option("--resolution", o->resolution,
                    "Cube map texels per face edge, 8 to 512 (0 = 32)")
        ->capture_default_str();

    addRemoveCommand(*group, "probe", exitCode);

    auto p = std::make_shared<PathOptions>();
    CLI::App* paths = addToolCommand(
        *group, "paths", "The light paths reaching a probe, by share of its luminous flux",
        exitCode, [p](Remote& remote, const ToolTarget& t) { return printPaths(remote, t, *p); });
    paths
        ->add_option_function<float>(
            "--epsilon",
            [p](float e) {
                p->epsilon = e;
                p->epsilonGiven = true;
            },
            "Paths below this share of the flux are merged away, [0, 1) (default 0.1)")
        ->check(CLI::Range(0.0f, 0.999f));
    paths->add_option("--by", p->by, "Cluster by last 'interaction' type or by 'object'")
        ->capture_default_str()
        ->check(CLI::IsMember(enumWords<pb::ClusterBy>()));

    auto prefix = std::make_shared<std::string>("probe");
    CLI::App* exp = addToolCommand(
        *group, "export", "Write a probe's cube map (float32) and totals", exitCode,
        [prefix](Remote& remote, const ToolTarget& t) { return exportProbe(remote, t, *prefix); });
    exp->add_option("-o,--output", *prefix,
                    "Output prefix: PREFIX.raw, PREFIX-counts.raw, PREFIX.json")
        ->capture_default_str();
}

// ---- volumes ----

struct VolumeOptions {
    std::string box;
    uint32_t resolution = 0;
    float density = 0;
    SelectionOptions selection;
};

pb::VolumeDefinition volumeDefinition(const VolumeOptions& o) {
    pb::VolumeDefinition volume;
    if (!o.box.empty()) {
        const auto v = numberList(o.box, "--box", {6, 12});
        *volume.mutable_centre() = vec3(v, 0);
        *volume.mutable_half_extent() = vec3(v, 3);
        if (v.size() == 12) {
            *volume.mutable_axis_x() = vec3(v, 6);
            *volume.mutable_axis_y() = vec3(v, 9);
        }
    }
    volume.set_resolution(o.resolution);
    volume.set_density(o.density);
    *volume.mutable_selection() = selectionProto(o.selection);
    return volume;
}

int exportVolume(Remote& remote, const ToolTarget& t, const std::string& prefix) {
    const auto u = remote.call(&pb::SessionService::Stub::ExportVolume, toolRef(t));
    const uint32_t n = u.resolution();
    const size_t voxels = size_t(n) * n * n;
    checkPayload("volume radiance", u.radiance().size(), voxels * 3 * sizeof(float));
    checkPayload("volume counts", size_t(u.counts_size()), voxels);
    writeRawPair(prefix, u.radiance(), u.counts());
    const auto voxelSize = [&](float half) { return 2.0 * half / n; };
    nlohmann::json json = rawVolumeLayout(int(n), fileName(prefix + ".raw"));
    json.update({{"counts_file", fileName(prefix + "-counts.raw")},
                 {"counts_data_type", "uint32"},
                 {"box",
                  {{"centre_m", vecJson(u.centre())},
                   {"axes", {vecJson(u.axis_x()), vecJson(u.axis_y()), vecJson(u.axis_z())}},
                   {"half_extent_m", vecJson(u.half_extent())}}},
                 {"voxel_size_m",
                  {voxelSize(u.half_extent().x()), voxelSize(u.half_extent().y()),
                   voxelSize(u.half_extent().z())}},
                 {"session", t.session},
                 {"tool_id", u.tool_id()},
                 {"iteration", u.iteration()},
                 {"max_radiance", u.max_radiance()},
                 {"max_radiance_note", "the largest channel value in the grid"}});
    writeTextFile(prefix + ".json", json.dump(2));
    std::printf("volume %u at iteration %llu: %u^3 voxels, largest radiance %.4g W/(m^2 sr m)\n",
                u.tool_id(), static_cast<unsigned long long>(u.iteration()), n,
                double(u.max_radiance()));
    std::printf("wrote %s.raw (float32 RGB radiance, W/(m^2 sr m), %s), %s-counts.raw (uint32 "
                "photon segments per voxel) and %s.json\n",
                prefix.c_str(), formatBytes(u.radiance().size()).c_str(), prefix.c_str(),
                prefix.c_str());
    return 0;
}

void addVolumesCommands(CLI::App& app, int& exitCode) {
    CLI::App* group = app.add_subcommand("volumes", "Participating-media volumes of a session");
    group->require_subcommand(1);

    auto o = std::make_shared<VolumeOptions>();
    CLI::App* add = addAddCommand(
        *group, "Add a volume that shows light scattered in a box (prints its tool id)", exitCode,
        [o](Remote& remote, const std::string& session) {
            pb::AddVolumeRequest request;
            request.set_session_id(session);
            *request.mutable_volume() = volumeDefinition(*o);
            return remote.call(&pb::SessionService::Stub::AddVolume, request);
        });
    add->add_option("--box", o->box,
                    "Box cx,cy,cz,hx,hy,hz[,ax,ay,az,bx,by,bz]: centre and half extents (m), "
                    "optionally its x and y axes (default: the scene bounds)");
    add->add_option("--res", o->resolution, "Voxels per edge, 32 to the server limit (0 = 64)")
        ->capture_default_str();
    add->add_option("--density", o->density, "Scattering coefficient (1/m; 0 = 1)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    addSelectionOptions(*add, o->selection, "");

    addRemoveCommand(*group, "volume", exitCode);

    auto prefix = std::make_shared<std::string>("volume");
    CLI::App* exp = addToolCommand(
        *group, "export", "Write a volume's grid (float32) with a JSON sidecar", exitCode,
        [prefix](Remote& remote, const ToolTarget& t) { return exportVolume(remote, t, *prefix); });
    exp->add_option("-o,--output", *prefix,
                    "Output prefix: PREFIX.raw, PREFIX-counts.raw, PREFIX.json")
        ->capture_default_str();
}

// ---- emitters ----

struct EmitterOptions {
    std::string emitter;
    pb::EmitterDefinition definition;
    SelectionOptions selection;
};

void addEmittersCommands(CLI::App& app, int& exitCode) {
    CLI::App* group = app.add_subcommand("emitters", "Particle emitters of a session");
    group->require_subcommand(1);

    auto o = std::make_shared<EmitterOptions>();
    CLI::App* add = addAddCommand(
        *group, "Add a particle emitter whose particles drift with the light (prints its tool id)",
        exitCode, [o](Remote& remote, const std::string& session) {
            const auto v = numberList(o->emitter, "--emitter", 4);
            pb::AddEmitterRequest request;
            request.set_session_id(session);
            pb::EmitterDefinition& e = *request.mutable_emitter();
            e = o->definition;
            *e.mutable_centre() = vec3(v, 0);
            e.set_radius(v[3]);
            *e.mutable_selection() = selectionProto(o->selection);
            return remote.call(&pb::SessionService::Stub::AddEmitter, request);
        });
    add->add_option("--emitter", o->emitter, "Spawn sphere x,y,z,r (metres)")->required();
    pb::EmitterDefinition* d = &o->definition;
    add->add_option_function<float>(
        "--spawn", [d](float v) { d->set_spawn_per_step(v); }, "Particles per step (0 = 10)");
    add->add_option_function<uint32_t>(
        "--lifetime", [d](uint32_t v) { d->set_lifetime_steps(v); }, "Steps (0 = 100)");
    add->add_option_function<float>(
        "--speed", [d](float v) { d->set_speed(v); }, "m per step (0 = 2 % of the scene diagonal)");
    add->add_option_function<uint32_t>(
        "--trail", [d](uint32_t v) { d->set_trail_length(v); }, "Trail positions kept (0 = 32)");
    add->add_option_function<float>(
        "--particle-radius", [d](float v) { d->set_particle_radius(v); },
        "m (0 = 2 % of the scene diagonal)");
    add->add_option_function<uint32_t>(
        "--max-particles", [d](uint32_t v) { d->set_max_particles(v); },
        "At most this many alive (0 = 1000, at most the server limit)");
    add->add_flag_function(
        "--attract", [d](int64_t n) { d->set_attract(n > 0); },
        "Move towards the light sources instead of with the light");
    add->add_flag_function(
        "--follow-reflections", [d](int64_t n) { d->set_follow_reflections(n > 0); },
        "Follow the light after reflections too");
    addSelectionOptions(*add, o->selection, "");

    addRemoveCommand(*group, "emitter", exitCode);
}

} // namespace

void addToolsCommands(CLI::App& app, int& exitCode) {
    addProbesCommands(app, exitCode);
    addVolumesCommands(app, exitCode);
    addEmittersCommands(app, exitCode);
}

} // namespace ls::cli
