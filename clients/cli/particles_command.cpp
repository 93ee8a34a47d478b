// `lightscope particles`; see particles_command.h.
#include "particles_command.h"

#include "accel/accel.h"
#include "camera_options.h"
#include "core/thread_pool.h"
#include "device/device_spec.h"
#include "device/tracer_backend.h"
#include "device_option.h"
#include "image/image_io.h"
#include "inspect/json_values.h"
#include "inspect/particle_preview.h"
#include "number_list.h"
#include "photon_passes.h"
#include "progress.h"
#include "scene_source.h"
#include "selection_options.h"
#include "sppm/render_job.h"
#include "text_file.h"

#include <cstdio>
#include <memory>
#include <spdlog/spdlog.h>

namespace ls::cli {

namespace {

struct ParticlesOptions {
    SceneSource scene;
    std::string emitter;
    int steps = 100;
    uint64_t photonsPerStep = 16000;
    SelectionOptions selection;
    CameraOptions view;
    ParticleEmitter settings; // centre and radius come from --emitter
    std::string preview = "512x512";
    int backgroundIterations = 4;
    unsigned threads = 0;
    std::string devices = "cpu";
    std::string output = "particles";
};

struct StepRecord {
    int step = 0;
    size_t alive = 0;
    uint32_t spawned = 0;
};

std::string particlesJson(const ParticlesOptions& o, const ParticleField& field,
                          const std::vector<StepRecord>& history, const Selection& selection,
                          const Scene& scene) {
    const ParticleEmitter& e = o.settings;
    nlohmann::json steps = nlohmann::json::array(), particles = nlohmann::json::array();
    for (const StepRecord& r : history) {
        steps.push_back({{"step", r.step}, {"alive", r.alive}, {"spawned", r.spawned}});
    }
    for (const Particle& p : field.particles()) {
        nlohmann::json trail = nlohmann::json::array();
        for (const Vec3& t : p.trail) {
            trail.push_back(jsonVec(t));
        }
        particles.push_back({{"id", p.id},
                             {"position", jsonVec(p.position)},
                             {"velocity", jsonVec(p.velocity)},
                             {"age", p.age},
                             {"trail", trail}});
    }
    const nlohmann::json json = {{"scene", scene.source},
                                 {"selection", selection.description()},
                                 {"units",
                                  {{"position", "m"},
                                   {"velocity", "m/step"},
                                   {"age", "steps"},
                                   {"radius", "m"},
                                   {"speed", "m/step"},
                                   {"lifetime", "steps"}}},
                                 {"steps", o.steps},
                                 {"photons_per_step", o.photonsPerStep},
                                 {"emitter",
                                  {{"centre", jsonVec(e.centre)},
                                   {"radius", jsonNumber(e.radius)},
                                   {"spawn_per_step", jsonNumber(e.spawnPerStep)},
                                   {"lifetime", e.lifetime},
                                   {"speed", jsonNumber(e.speed)},
                                   {"trail_length", e.trailLength},
                                   {"particle_radius", jsonNumber(e.particleRadius)},
                                   {"max_particles", e.maxParticles},
                                   {"attract", e.attract},
                                   {"follow_reflections", e.followReflections},
                                   {"seed", e.seed}}},
                                 {"spawned", field.spawned()},
                                 {"alive", field.particles().size()},
                                 {"history", steps},
                                 {"trail_order", "oldest first, the current position last"},
                                 {"particles", particles}};
    return json.dump();
}

// The scene from its camera by a short SPPM render (no iterations: black), with its exposure.
Image background(const Scene& scene, const Camera& camera, ImageSize size, int iterations,
                 uint64_t seed, ThreadPool& pool, float& exposure) {
    Image image(size.width, size.height);
    exposure = 0;
    if (iterations > 0) {
        RenderSettings settings;
        settings.camera = camera;
        settings.sppm.width = size.width;
        settings.sppm.height = size.height;
        settings.sppm.seed = settings.trace.seed = seed;
        settings.photonsPerIteration = 100000;
        RenderJob job(scene, settings, pool);
        for (int i = 0; i < iterations; ++i) {
            job.iterate();
        }
        image = job.image();
        exposure = automaticExposure(image);
    }
    return image;
}

int runParticles(ParticlesOptions o) {
    const Scene scene = loadScene(o.scene);
    for (const auto& w : scene.warnings) {
        spdlog::warn("{}: {}", scene.source, w);
    }
    const Selection selection = makeSelection(o.selection, scene);
    const ImageSize previewSize = imageSize(o.preview, "--preview");
    const std::vector<float> emitter = numberList(o.emitter, "--emitter", 4);
    o.settings.centre = {emitter[0], emitter[1], emitter[2]};
    o.settings.radius = emitter[3];

    ThreadPool pool(o.threads);
    const Accel accel(scene);
    ParticleField field(accel, o.settings, selection);
    const ChosenView view = chooseView(o.view, scene); // after the checks of the emitter
    std::printf("%s\n", view.description.c_str());
    TraceSettings trace;
    trace.seed = o.settings.seed;
    const TracerBackend backend = makePhotonTracer(accel, pool, trace, parseDeviceSpec(o.devices));
    std::vector<StepRecord> history;
    const PassStats stats = runPhotonPasses(
        *backend.tracer, o.steps, o.photonsPerStep, "particles",
        [&](const SegmentBatch& batch, int step) {
            field.consume(batch, pool);
            field.step();
            history.push_back({step + 1, field.particles().size(), field.spawned()});
        });

    writeTextFile(o.output + ".json", particlesJson(o, field, history, selection, scene));
    float exposure = 0;
    Image preview = background(scene, view.camera, previewSize, o.backgroundIterations,
                               o.settings.seed, pool, exposure);
    drawParticleTrails(preview, exposure, view.camera, field.particles());
    writeImage(o.output + "-preview.png", preview, ToneMap{exposure},
               {{"lightscope:particles", "particle trails over the scene"},
                {"lightscope:selection", selection.description()}});

    size_t moving = 0;
    double trailPoints = 0;
    for (const Particle& p : field.particles()) {
        moving += length(p.velocity) > 0 ? 1 : 0;
        trailPoints += double(p.trail.size());
    }
    const size_t alive = field.particles().size();
    std::printf("particles: %d steps of %llu photons (%.2f M photons, selection %s) in %s\n",
                o.steps, static_cast<unsigned long long>(o.photonsPerStep),
                1e-6 * double(stats.photons), selection.description().c_str(),
                formatDuration(stats.seconds).c_str());
    std::printf("%zu alive (%zu moving at %.3g m/step, %zu without light) of %u spawned; mean "
                "trail %.1f positions\n",
                alive, moving, double(o.settings.speed), alive - moving, field.spawned(),
                alive > 0 ? trailPoints / double(alive) : 0.0);
    std::printf("wrote %s.json (positions m, velocities m/step) and %s-preview.png (%dx%d px, "
                "%s, exposure %+.2f EV)\n",
                o.output.c_str(), o.output.c_str(), previewSize.width, previewSize.height,
                o.backgroundIterations > 0 ? "trails over an SPPM render" : "trails on black",
                double(exposure));
    return 0;
}

} // namespace

void addParticlesCommand(CLI::App& app, int& exitCode) {
    auto o = std::make_shared<ParticlesOptions>();
    ParticleEmitter& e = o->settings;
    CLI::App* cmd = app.add_subcommand(
        "particles", "Particles that drift with the light (flow of light), as JSON and a preview");
    o->scene.addOptions(*cmd);
    cmd->add_option("--emitter", o->emitter,
                    "Spawn sphere x,y,z,r (metres); particles start uniformly inside it")
        ->required();
    cmd->add_option("--steps", o->steps, "Steps to run; each traces a pass of photons")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000000));
    cmd->add_option("--photons-per-step", o->photonsPerStep, "Photons emitted per step")
        ->capture_default_str()
        ->check(CLI::Range(uint64_t(1), uint64_t(50'000'000)));
    addSelectionOptions(*cmd, o->selection, " of the photons the particles follow");
    addCameraOptions(*cmd, o->view);
    cmd->add_option("--spawn-rate", e.spawnPerStep, "Particles spawned per step (may be < 1)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--lifetime", e.lifetime, "Steps a particle lives")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--speed", e.speed, "Distance a lit particle moves per step (m/step)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--trail", e.trailLength, "Trail length: positions kept per particle")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--particle-radius", e.particleRadius,
                    "Radius of the sphere each particle gathers light in (m)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--max-particles", e.maxParticles, "Particles alive at once")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--attract", e.attract,
                  "Move against the light, towards its sources (default: with the light)");
    cmd->add_flag("--follow-reflections", e.followReflections,
                  "Mirror particles at surfaces instead of ending them there");
    cmd->add_option("-s,--seed", e.seed, "Random seed (spawning and photons)")
        ->capture_default_str();
    cmd->add_option("-j,--threads", o->threads, "Worker threads (0 = one per core)")
        ->capture_default_str();
    addDevicesOption(*cmd, o->devices);
    cmd->add_option("--preview", o->preview,
                    "Preview image size WIDTHxHEIGHT (pixels), seen from the scene camera")
        ->capture_default_str();
    cmd->add_option("--background-iterations", o->backgroundIterations,
                    "SPPM iterations (100000 photons each) of the scene behind the trails; 0 = "
                    "black background")
        ->capture_default_str()
        ->check(CLI::Range(0, 1000));
    cmd->add_option("-o,--output", o->output, "Output prefix: PREFIX.json, PREFIX-preview.png")
        ->capture_default_str();
    cmd->callback([o, &exitCode] { exitCode = runParticles(*o); });
}

} // namespace ls::cli
