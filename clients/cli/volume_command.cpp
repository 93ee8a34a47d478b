// `lightscope volume`; see volume_command.h.
#include "volume_command.h"

#include "accel/accel.h"
#include "camera_options.h"
#include "core/thread_pool.h"
#include "device/device_spec.h"
#include "device/tracer_backend.h"
#include "device_option.h"
#include "image/image_io.h"
#include "inspect/volume_preview.h"
#include "inspect/volume_vdb.h"
#include "number_list.h"
#include "photon_passes.h"
#include "progress.h"
#include "scene_source.h"
#include "selection_options.h"
#include "text_file.h"

#include <cstdio>
#include <memory>
#include <spdlog/spdlog.h>

namespace ls::cli {

namespace {

struct VolumeOptions {
    SceneSource scene;
    std::string box; // empty: the scene bounds
    int resolution = 64;
    float density = 1.0f;
    SelectionOptions selection;
    CameraOptions view;
    uint64_t photons = 250000;
    int passes = 8;
    uint64_t seed = 1;
    unsigned threads = 0;
    std::string devices = "cpu";
    std::string preview = "512x512";
    std::string output = "volume";
};

// cx,cy,cz,hx,hy,hz[,ax,ay,az,bx,by,bz]: the third axis is a x b; axes are normalised, and the
// Volume refuses them unless they are orthogonal.
VolumeBox parseBox(const std::string& text) {
    const std::vector<float> v = numberList(text, "--box", {6, 12});
    VolumeBox box;
    box.centre = {v[0], v[1], v[2]};
    box.halfExtent = {v[3], v[4], v[5]};
    if (v.size() == 12) {
        box.axes[0] = normalize(Vec3{v[6], v[7], v[8]});
        box.axes[1] = normalize(Vec3{v[9], v[10], v[11]});
        box.axes[2] = normalize(cross(box.axes[0], box.axes[1]));
    }
    return box;
}

// The scene bounds, each half extent at least 0.1 % of the diagonal (flat scenes).
VolumeBox sceneBox(const Scene& scene) {
    VolumeBox box;
    box.centre = scene.bounds.centre();
    const float least = std::max(1e-6f, 1e-3f * scene.bounds.diagonal());
    const Vec3 half = scene.bounds.extent() * 0.5f;
    box.halfExtent = {std::max(half.x, least), std::max(half.y, least), std::max(half.z, least)};
    return box;
}

// Selected segments of a pass that pass through the box.
uint64_t countCrossings(const SegmentBatch& batch, const Selection& selection,
                        const VolumeFrame& frame, ThreadPool& pool) {
    std::vector<uint64_t> perBlock(batch.blocks.size(), 0);
    pool.parallelFor(batch.blocks.size(), [&](size_t b, unsigned) {
        batch.blocks[b].forEachSegment([&](const Segment& s) {
            perBlock[b] += selection.accepts(s) && frame.crosses(s.start(), s.end()) ? 1 : 0;
        });
    });
    uint64_t total = 0;
    for (uint64_t n : perBlock) {
        total += n;
    }
    return total;
}

std::string fileName(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

int runVolume(const VolumeOptions& o) {
    const Scene scene = loadScene(o.scene);
    for (const auto& w : scene.warnings) {
        spdlog::warn("{}: {}", scene.source, w);
    }
    const Selection selection = makeSelection(o.selection, scene);
    const ImageSize previewSize = imageSize(o.preview, "--preview");
    const VolumeBox box = o.box.empty() ? sceneBox(scene) : parseBox(o.box);
    Volume volume(box, {o.resolution, o.density}, selection);
    const ChosenView view = chooseView(o.view, scene); // after the checks of the box
    std::printf("%s\n", view.description.c_str());
    const VolumeFrame frame(box, volume);

    ThreadPool pool(o.threads);
    const Accel accel(scene);
    TraceSettings trace;
    trace.seed = o.seed;
    const TracerBackend backend = makePhotonTracer(accel, pool, trace, parseDeviceSpec(o.devices));
    uint64_t crossings = 0;
    const PassStats stats = runPhotonPasses(
        *backend.tracer, o.passes, o.photons, "volume", [&](const SegmentBatch& batch, int) {
            volume.consume(batch, pool);
            crossings += countCrossings(batch, selection, frame, pool);
        });

    const VolumeExportInfo info{box, o.density, o.photons, selection.description(), scene.source};
    writeVolumeVdb(o.output + ".vdb", volume, info);
    writeVolumeRaw(o.output + ".raw", volume);
    writeTextFile(o.output + ".json", volumeRawJson(volume, info, fileName(o.output + ".raw")));
    const Image preview = renderVolumePreview(volume, box, view.camera,
                                              {previewSize.width, previewSize.height, 2}, pool);
    const ToneMap toneMap{automaticExposure(preview)};
    writeImage(o.output + "-preview.png", preview, toneMap,
               {{"lightscope:volume", "emission-only ray march of the voxel radiance"},
                {"lightscope:selection", selection.description()}});

    const VolumeSummary s = summarizeVolume(volume);
    const Vec3 voxel = frame.voxelSize();
    std::printf("volume %dx%dx%d voxels of %.3g x %.3g x %.3g mm, density %.3g 1/m, selection %s\n",
                o.resolution, o.resolution, o.resolution, 1e3 * double(voxel.x),
                1e3 * double(voxel.y), 1e3 * double(voxel.z), double(o.density),
                selection.description().c_str());
    std::printf("%llu photons in %d passes (%s), %llu selected segments through the box (%.1f %% "
                "of %llu segments), %zu of %zu voxels lit\n",
                static_cast<unsigned long long>(stats.photons), o.passes,
                formatDuration(stats.seconds).c_str(), static_cast<unsigned long long>(crossings),
                100.0 * double(crossings) / double(std::max<uint64_t>(1, stats.segments)),
                static_cast<unsigned long long>(stats.segments), s.litVoxels,
                size_t(o.resolution) * size_t(o.resolution) * size_t(o.resolution));
    std::printf("deposited (flux x density x length) %.4g W per pass (RGB %.4g, %.4g, %.4g W); "
                "peak voxel radiance %.4g W/(m^2 sr m) (luminance)\n",
                double(luminance(s.depositedPerPass)), double(s.depositedPerPass.x),
                double(s.depositedPerPass.y), double(s.depositedPerPass.z), double(s.peakRadiance));
    std::printf("wrote %s.vdb (grids density, radiance, count), %s.raw + %s.json (float32 RGB "
                "radiance, W/(m^2 sr m)), %s-preview.png (%dx%d px, exposure %+.2f EV)\n",
                o.output.c_str(), o.output.c_str(), o.output.c_str(), o.output.c_str(),
                previewSize.width, previewSize.height, double(toneMap.exposure));
    return 0;
}

} // namespace

void addVolumeCommand(CLI::App& app, int& exitCode) {
    auto o = std::make_shared<VolumeOptions>();
    CLI::App* cmd = app.add_subcommand(
        "volume", "Voxelise the light in a box of the scene (OpenVDB, raw float grid, preview)");
    o->scene.addOptions(*cmd);
    cmd->add_option("--box", o->box,
                    "Box: cx,cy,cz,hx,hy,hz (centre and half extents, metres, world axes) or "
                    "cx,cy,cz,hx,hy,hz,ax,ay,az,bx,by,bz (hx along axis a, hy along b, hz along "
                    "a x b; a and b orthogonal); default: the scene bounds");
    cmd->add_option("--res", o->resolution,
                    "Voxels per box edge (" + std::to_string(Volume::kMinResolution) + " to " +
                        std::to_string(Volume::kMaxResolution) + ")")
        ->capture_default_str();
    cmd->add_option("--density", o->density,
                    "Scattering coefficient of the imagined medium (1/m): each segment deposits "
                    "flux x density x the length it spends in a voxel")
        ->capture_default_str();
    addSelectionOptions(*cmd, o->selection, " of the photons deposited");
    addCameraOptions(*cmd, o->view);
    cmd->add_option("-p,--photons", o->photons,
                    "Photons emitted per pass (a pass holds about 200 bytes per photon)")
        ->capture_default_str()
        ->check(CLI::Range(uint64_t(1), uint64_t(50'000'000)));
    cmd->add_option("-n,--passes", o->passes, "Photon passes; the volume is their average")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000000));
    cmd->add_option("-s,--seed", o->seed, "Random seed; same seed and settings, same files")
        ->capture_default_str();
    cmd->add_option("-j,--threads", o->threads, "Worker threads (0 = one per core)")
        ->capture_default_str();
    addDevicesOption(*cmd, o->devices);
    cmd->add_option(
           "--preview", o->preview,
           "Preview image size WIDTHxHEIGHT (pixels, 2 x 2 rays each), seen from the scene camera")
        ->capture_default_str();
    cmd->add_option("-o,--output", o->output,
                    "Output prefix: PREFIX.vdb, PREFIX.raw, PREFIX.json, PREFIX-preview.png")
        ->capture_default_str();
    cmd->callback([o, &exitCode] { exitCode = runVolume(*o); });
}

} // namespace ls::cli
