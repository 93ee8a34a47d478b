// `lightscope render`; see render_command.h.
#include "render_command.h"

#include "camera_options.h"
#include "core/thread_pool.h"
#include "device/device_spec.h"
#include "device_option.h"
#include "false_colour_output.h"
#include "image/image_io.h"
#include "number_list.h"
#include "progress.h"
#include "scene/scene_environment.h"
#include "scene_source.h"
#include "selection_options.h"
#include "sppm/render_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <spdlog/spdlog.h>

namespace ls::cli {

namespace {

struct RenderOptions {
    SceneSource scene;
    std::vector<std::string> outputs{"lightscope-render.png"};
    int width = 512;
    int height = 512;
    int iterations = 64;
    double timeBudget = 0;
    uint64_t photons = 200000;
    uint64_t seed = 1;
    unsigned threads = 0;
    std::string devices = "cpu";
    std::string exposure = "auto";
    int maxDepth = 16;
    float radius = 0;
    float alpha = 2.0f / 3.0f;
    SelectionOptions selection;
    CameraOptions view;
    FalseColourOptions falseColour; // scalar empty: a beauty render
};

std::string millions(double perSecond) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f M", perSecond * 1e-6);
    return text;
}

float parseExposure(const std::string& text) {
    size_t used = 0;
    float ev = 0;
    try {
        ev = std::stof(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(ev)) {
        throw std::runtime_error("--exposure: expected a number of EV or 'auto', got '" + text +
                                 "'");
    }
    return ev;
}

// The image size: as given, except that a camera with an aspect ratio sets the side not given.
ImageSize imageSizeFor(const Camera& camera, const RenderOptions& o, bool widthGiven,
                       bool heightGiven) {
    ImageSize size{o.width, o.height};
    if (camera.aspectRatio > 0 && !(widthGiven && heightGiven)) {
        if (heightGiven) {
            size.width =
                std::clamp(int(std::lround(float(o.height) * camera.aspectRatio)), 1, 16384);
        } else {
            size.height =
                std::clamp(int(std::lround(float(o.width) / camera.aspectRatio)), 1, 16384);
        }
    }
    return size;
}

int runRender(const RenderOptions& o, bool iterationsGiven, bool widthGiven, bool heightGiven) {
    const Scene scene = loadScene(o.scene);
    for (const auto& w : scene.warnings) {
        spdlog::warn("{}: {}", scene.source, w);
    }
    if (!hasOwnLights(scene) && !scene.environment.enabled()) {
        spdlog::warn("{}: the scene has no lights; the image will be black", scene.source);
    }
    const ChosenView view = chooseView(o.view, scene);
    const ImageSize size = imageSizeFor(view.camera, o, widthGiven, heightGiven);
    std::printf("%s\n", view.description.c_str());
    ThreadPool pool(o.threads);
    RenderSettings settings;
    settings.camera = view.camera;
    settings.sppm.width = size.width;
    settings.sppm.height = size.height;
    settings.sppm.alpha = o.alpha;
    settings.sppm.initialRadius = o.radius;
    settings.sppm.seed = o.seed;
    settings.trace.seed = o.seed;
    settings.trace.maxDepth = o.maxDepth;
    settings.photonsPerIteration = o.photons;
    settings.devices = parseDeviceSpec(o.devices);
    settings.sppm.selection = makeSelection(o.selection, scene);
    spdlog::info(
        "{}: {} objects, {} triangles, {} lights; {}x{} px, {} photons/iteration, {} threads",
        scene.source, scene.objects.size(), scene.triangleCount(), scene.lights.size(), size.width,
        size.height, o.photons, pool.size());
    RenderJob job(scene, settings, pool);

    const int maxIterations =
        (o.timeBudget > 0 && !iterationsGiven) ? std::numeric_limits<int>::max() : o.iterations;
    Progress progress("render");
    const auto start = std::chrono::steady_clock::now();
    double traceSeconds = 0, elapsed = 0;
    uint64_t photons = 0, segments = 0;
    for (int i = 0; i < maxIterations; ++i) {
        const IterationStats s = job.iterate();
        traceSeconds += s.traceSeconds;
        photons += s.photons;
        segments += s.segments;
        elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double byIterations = double(i + 1) / double(maxIterations);
        const double byTime = o.timeBudget > 0 ? elapsed / o.timeBudget : 0.0;
        char detail[128];
        std::snprintf(detail, sizeof detail, "iteration %d, radius %.2f mm, %s photons/s", i + 1,
                      1e3 * s.radius, millions(double(photons) / elapsed).c_str());
        progress.update(std::min(1.0, std::max(byIterations, byTime)), detail);
        if (o.timeBudget > 0 && elapsed >= o.timeBudget) {
            break;
        }
    }
    progress.finish();

    const Image image = job.image();
    ToneMap toneMap;
    toneMap.exposure = o.exposure == "auto" ? automaticExposure(image) : parseExposure(o.exposure);
    const ImageMetadata metadata = {
        {"lightscope:scene", scene.source},
        {"lightscope:iterations", std::to_string(job.renderer().iterations())},
        {"lightscope:photons", std::to_string(photons)},
        {"lightscope:seed", std::to_string(o.seed)},
    };
    for (const std::string& output : o.outputs) {
        if (!o.falseColour.scalar.empty()) {
            std::printf("%s\n", writeFalseColour(job.renderer(), o.falseColour, output).c_str());
        } else {
            writeImage(output, image, toneMap, metadata);
        }
        std::printf("wrote %s (%dx%d px, %d iterations, %.1f M photons, exposure %+.2f EV%s)\n",
                    output.c_str(), size.width, size.height, job.renderer().iterations(),
                    double(photons) * 1e-6, toneMap.exposure, o.exposure == "auto" ? ", auto" : "");
    }
    std::printf("time %s; tracing %s photons/s, %s segments/s (%s segments/s over the whole run)\n",
                formatDuration(elapsed).c_str(), millions(double(photons) / traceSeconds).c_str(),
                millions(double(segments) / traceSeconds).c_str(),
                millions(double(segments) / elapsed).c_str());
    return 0;
}

void addRenderLikeCommand(CLI::App& app, const char* name, const char* description,
                          bool falseColour, int& exitCode) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* cmd = app.add_subcommand(name, description);
    if (falseColour) {
        options->falseColour.scalar = "illuminance";
        options->outputs = {"lightscope-falsecolor.png"};
        cmd->add_option("--scalar", options->falseColour.scalar,
                        "What the colours show: 'illuminance' at the visible surface (lx, from the "
                        "photons there, like a light meter), 'luminance' of the pixel (cd/m^2) or "
                        "'mean' of its RGB (cd/m^2)")
            ->capture_default_str()
            ->check(CLI::IsMember({"illuminance", "luminance", "mean"}));
        cmd->add_option("--map", options->falseColour.map,
                        "Colour map: rainbow, heated-body, locs, hue, viridis, turbo")
            ->capture_default_str();
        cmd->add_option("--range", options->falseColour.range,
                        "'auto' (1st to 99th percentile) or MIN,MAX in the scalar's unit")
            ->capture_default_str();
        cmd->add_flag("--log", options->falseColour.logarithmic, "Logarithmic scale");
        cmd->add_option("--bands", options->falseColour.bands,
                        "Contour bands with dark edges (isolux lines); 0 = smooth")
            ->capture_default_str()
            ->check(CLI::Range(0, 64));
        cmd->add_option("--legend", options->falseColour.legend,
                        "'file': the legend (colour bar, values, unit) in OUTPUT-legend.png; "
                        "'beside': also composited at the right of the image")
            ->capture_default_str()
            ->check(CLI::IsMember({"file", "beside"}));
    }
    addSelectionOptions(*cmd, options->selection,
                        " of the photons shown (other than all, emission the camera sees "
                        "directly is left out)");
    options->scene.addOptions(*cmd);
    cmd->add_option("-o,--output", options->outputs,
                    "Output image, repeatable: .exr (linear radiance, W/(m^2 sr)) or .png/.jpg "
                    "(tone-mapped sRGB)")
        ->capture_default_str();
    addCameraOptions(*cmd, options->view);
    auto* width = cmd->add_option("-W,--width", options->width,
                                  "Image width (pixels); with a camera aspect ratio and no "
                                  "--height, the height follows from it")
                      ->capture_default_str()
                      ->check(CLI::Range(1, 16384));
    auto* height =
        cmd->add_option("-H,--height", options->height, "Image height (pixels); see --width")
            ->capture_default_str()
            ->check(CLI::Range(1, 16384));
    auto* iterations =
        cmd->add_option("-n,--iterations", options->iterations, "Iterations (photon passes) to run")
            ->capture_default_str()
            ->check(CLI::Range(1, 100000000));
    cmd->add_option("-t,--time", options->timeBudget,
                    "Time budget (seconds); with it the render stops when the time is up "
                    "(or at --iterations if that is also given); 0 = no budget")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("-p,--photons", options->photons,
                    "Photons emitted per iteration (a pass holds about 200 bytes per photon)")
        ->capture_default_str()
        ->check(CLI::Range(uint64_t(1), uint64_t(50'000'000)));
    cmd->add_option("-s,--seed", options->seed,
                    "Random seed; same seed and settings give the same image")
        ->capture_default_str();
    cmd->add_option("-j,--threads", options->threads,
                    "Worker threads, each pinned to a core (0 = one per core)")
        ->capture_default_str();
    addDevicesOption(*cmd, options->devices);
    cmd->add_option("-e,--exposure", options->exposure,
                    "PNG/JPEG exposure in EV (stops): 'auto' maps the 99th-percentile luminance "
                    "to 90 % white (the EV chosen is printed); 0 maps 1 cd/m^2 to white. Ignored "
                    "for EXR")
        ->capture_default_str();
    cmd->add_option("--max-depth", options->maxDepth,
                    "Maximum interactions per photon path and specular bounces per camera path")
        ->capture_default_str()
        ->check(CLI::Range(1, 250));
    cmd->add_option("--radius", options->radius,
                    "Initial gather radius r1 (metres); 0 = automatic from the surface area and "
                    "photon count")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--alpha", options->alpha, "SPPM radius reduction alpha in (0, 1)")
        ->capture_default_str()
        ->check(CLI::Range(0.01f, 0.99f));
    cmd->callback([options, iterations, width, height, &exitCode] {
        exitCode =
            runRender(*options, iterations->count() > 0, width->count() > 0, height->count() > 0);
    });
}

} // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
    addRenderLikeCommand(app, "render", "Render a scene with progressive photon mapping (SPPM)",
                         false, exitCode);
    addRenderLikeCommand(app, "falsecolor",
                         "Render a false-colour image (illuminance in lx or luminance in cd/m^2) "
                         "with its legend",
                         true, exitCode);
}

} // namespace ls::cli
