// `lightscope probe`; see probe_command.h.
#include "probe_command.h"

#include "accel/accel.h"
#include "core/thread_pool.h"
#include "core/units.h"
#include "device/device_spec.h"
#include "device/tracer_backend.h"
#include "device_option.h"
#include "image/image_io.h"
#include "inspect/probe_export.h"
#include "inspect/probe_gltf.h"
#include "number_list.h"
#include "progress.h"
#include "scene_source.h"
#include "selection_options.h"
#include "text_file.h"

#include <cstdio>
#include <memory>
#include <spdlog/spdlog.h>

namespace ls::cli {

namespace {

struct ProbeOptions {
    SceneSource scene;
    std::string sphere, disc;
    SelectionOptions selection;
    uint64_t photons = 300000;
    int resolution = 128;
    float epsilon = 0.1f;
    std::string by = "interaction";
    uint64_t seed = 1;
    unsigned threads = 0;
    std::string devices = "cpu";
    std::string output = "probe";
    float plotScale = 0;
    int plotSubdivisions = 4;
};

ProbeShape parseShape(const ProbeOptions& o) {
    if (!o.sphere.empty()) {
        const auto v = numberList(o.sphere, "--sphere", 4);
        return SphereProbe{{v[0], v[1], v[2]}, v[3]};
    }
    std::string side = "front";
    const auto v = numberList(o.disc, "--disc", 7, &side);
    const DiscSide sides[] = {DiscSide::Front, DiscSide::Back, DiscSide::Both};
    const char* names[] = {"front", "back", "both"};
    for (int i = 0; i < 3; ++i) {
        if (side == names[i]) {
            return DiscProbe{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6], sides[i]};
        }
    }
    throw std::runtime_error("--disc: side must be front, back or both, got '" + side + "'");
}

int runProbe(const ProbeOptions& o) {
    const Scene scene = loadScene(o.scene);
    const Selection selection = makeSelection(o.selection, scene);
    Probe probe(parseShape(o), selection, o.resolution);
    ThreadPool pool(o.threads);
    const Accel accel(scene);
    TraceSettings trace;
    trace.seed = o.seed;
    const TracerBackend backend = makePhotonTracer(accel, pool, trace, parseDeviceSpec(o.devices));
    PhotonTracer& tracer = *backend.tracer;

    constexpr uint64_t kPerPass = 1'000'000; // bounds the memory of one pass
    const uint64_t passes = (o.photons + kPerPass - 1) / kPerPass;
    Progress progress("probe");
    SegmentBatch batch;
    for (uint64_t p = 0; p < passes; ++p) {
        tracer.trace(uint32_t(p), std::min(kPerPass, o.photons - p * kPerPass), batch);
        probe.consume(batch, pool);
        progress.update(double(p + 1) / double(passes), "pass " + std::to_string(p + 1));
    }
    progress.finish();

    const LightPathSettings pathSettings{
        o.by == "object" ? ClusterBy::Object : ClusterBy::Interaction, o.epsilon};
    const std::vector<LightPath> paths = clusterLightPaths(probe, pathSettings);
    std::vector<Rgb> radiance(probe.layout().texelCount());
    for (uint32_t t = 0; t < radiance.size(); ++t) {
        radiance[t] = probe.radiance(t);
    }
    const ImageMetadata metadata = {{"lightscope:probe", "cube map cross: +Y / -X +Z +X -Z / -Y"},
                                    {"lightscope:selection", selection.description()},
                                    {"lightscope:photons", std::to_string(probe.photonsEmitted())}};
    writeImage(o.output + "-cubemap.exr", cubeMapCross(probe.layout(), radiance), {}, metadata);
    writeTextFile(o.output + "-paths.json", lightPathsJson(probe, paths, scene));
    const float scale =
        o.plotScale > 0 ? o.plotScale : automaticPlotScale(probe, o.plotSubdivisions);
    sphericalPlotGltf(makeSphericalPlot(probe, {o.plotSubdivisions, scale}))
        .writeFile(o.output + "-plot.glb");
    const float arrowRadius = 0.05f * std::max(1e-3f, scene.bounds.diagonal());
    lightPathArrowsGltf(paths, arrowRadius).writeFile(o.output + "-paths.glb");

    const Rgb flux = probe.totalFlux(), irradiance = probe.irradiance();
    std::printf("probe %s, selection %s, %llu photons\n", o.sphere.empty() ? "disc" : "sphere",
                selection.description().c_str(),
                static_cast<unsigned long long>(probe.photonsEmitted()));
    std::printf("total flux %.4g W (%.4g lm); %s %.4g W/m^2 (%.4g lx)\n", double(average(flux)),
                double(luminance(flux) * kLumensPerWatt),
                probe.irradianceIsScalar()
                    ? "scalar irradiance (fluence rate, flux over pi r^2; a flat meter reads half "
                      "of it under a uniform hemisphere)"
                    : "irradiance of the gathered side(s)",
                double(average(irradiance)), double(luminance(irradiance) * kLumensPerWatt));
    for (size_t i = 0; i < paths.size() && i < 5; ++i) {
        std::printf("  %s\n", describeLightPath(paths[i], scene).c_str());
    }
    std::printf("wrote %s-cubemap.exr (radiance, W/(m^2 sr)), %s-paths.json, %s-paths.glb (arrows) "
                "and %s-plot.glb (spherical plot, %.3g m per W/(m^2 sr))\n",
                o.output.c_str(), o.output.c_str(), o.output.c_str(), o.output.c_str(),
                double(scale));
    return 0;
}

} // namespace

void addProbeCommand(CLI::App& app, int& exitCode) {
    auto o = std::make_shared<ProbeOptions>();
    CLI::App* cmd =
        app.add_subcommand("probe", "Place a light probe and report where its light comes from");
    o->scene.addOptions(*cmd);
    auto* sphere = cmd->add_option("--sphere", o->sphere, "Sphere probe: x,y,z,r (metres)");
    auto* disc = cmd->add_option("--disc", o->disc,
                                 "Disc probe: x,y,z,nx,ny,nz,r[,front|back|both] (metres; side "
                                 "front = light arriving on the normal's side; default front)");
    sphere->excludes(disc);
    addSelectionOptions(*cmd, o->selection, "");
    cmd->add_option("-p,--photons", o->photons, "Photons to emit")
        ->capture_default_str()
        ->check(CLI::Range(uint64_t(1), uint64_t(1) << 36));
    cmd->add_option("--resolution", o->resolution, "Cube map texels per face edge (8 to 512)")
        ->capture_default_str()
        ->check(CLI::Range(8, 512));
    cmd->add_option("--epsilon", o->epsilon,
                    "Light paths below this share of the flux are dropped, [0, 1)")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 0.999f));
    cmd->add_option("--by", o->by, "Cluster light paths by last 'interaction' type or by 'object'")
        ->capture_default_str()
        ->check(CLI::IsMember({"interaction", "object"}));
    cmd->add_option("-s,--seed", o->seed, "Random seed")->capture_default_str();
    cmd->add_option("-j,--threads", o->threads, "Worker threads (0 = one per core)")
        ->capture_default_str();
    addDevicesOption(*cmd, o->devices);
    cmd->add_option(
           "--plot-scale", o->plotScale,
           "Spherical plot displacement (m per W/(m^2 sr)); 0 = longest spike ten probe radii")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--plot-subdivisions", o->plotSubdivisions,
                    "Spherical plot geodesic level: 20 x 4^N triangles")
        ->capture_default_str()
        ->check(CLI::Range(0, 7));
    cmd->add_option("-o,--output", o->output,
                    "Output prefix: PREFIX-cubemap.exr, PREFIX-paths.json, PREFIX-paths.glb, "
                    "PREFIX-plot.glb")
        ->capture_default_str();
    cmd->callback([o, &exitCode] {
        if (o->sphere.empty() && o->disc.empty()) {
            throw std::runtime_error(
                "probe: give --sphere x,y,z,r or --disc x,y,z,nx,ny,nz,r[,side]");
        }
        exitCode = runProbe(*o);
    });
}

} // namespace ls::cli
