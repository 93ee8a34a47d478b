// `lightscope watch`; see watch_command.h. Files in the output folder:
//   frame-<iteration>.png | .jpg | .half   each frame as the server encoded it (half: raw
//                                          little-endian binary16 RGB, W/(m^2 sr), row 0 top)
//   frame-<iteration>.json                 size, encoding and (false colour) the legend; not
//                                          written for plain PNG/JPEG beauty frames
//   probe-<id>.json, paths-<id>.json, volume-<id>.json, particles-<id>.json
//                                          the latest result of each tool, replaced atomically
#include "watch_command.h"

#include "enum_words.h"
#include "number_list.h"
#include "progress.h"
#include "remote_connection.h"
#include "remote_format.h"
#include "text_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <unistd.h>

namespace ls::cli {

namespace {

namespace fs = std::filesystem;

struct WatchOptions {
    std::string session;
    std::string frames; // folder; subscribes to frames when set
    std::string output; // folder of the JSON results; default the frames folder, else "."
    std::string encoding = "png";
    std::string maxSize;
    float rate = 0;
    std::string falseColour, map, range;
    bool logarithmic = false;
    uint32_t bands = 0;
    std::optional<float> exposure;
    bool probes = false, paths = false, volumes = false, particles = false;
    std::optional<float> epsilon;
    std::string by;
    uint64_t untilIteration = 0, count = 0;
    double seconds = 0;
};

std::string extension(pb::FrameEncoding encoding) {
    return encoding == pb::FRAME_ENCODING_JPEG ? "jpg" : enumWord(encoding);
}

pb::WatchRequest watchRequest(const WatchOptions& o) {
    pb::WatchRequest r;
    r.set_session_id(o.session);
    r.set_progress(true);
    if (!o.frames.empty()) {
        pb::FrameSubscription& f = *r.mutable_frames();
        f.set_kind(o.falseColour.empty() ? pb::FRAME_KIND_BEAUTY : pb::FRAME_KIND_FALSE_COLOUR);
        f.set_encoding(enumValue<pb::FrameEncoding>(o.encoding, "--encoding"));
        if (!o.maxSize.empty()) {
            const ImageSize size = imageSize(o.maxSize, "--max-size");
            f.set_max_width(uint32_t(size.width));
            f.set_max_height(uint32_t(size.height));
        }
        f.set_max_rate_hz(o.rate);
        if (o.exposure) {
            f.set_exposure_ev(*o.exposure);
            f.set_fixed_exposure(true);
        }
        f.set_quantity(enumValue<pb::FalseColourQuantity>(o.falseColour, "--false-colour"));
        f.set_colour_map(enumValue<pb::ColourMap>(o.map, "--map"));
        if (!o.range.empty()) {
            const auto v = numberList(o.range, "--range", 2);
            f.set_range_min(v[0]);
            f.set_range_max(v[1]);
        }
        f.set_logarithmic(o.logarithmic);
        f.set_bands(o.bands);
    }
    if (o.probes) {
        r.mutable_probes()->set_max_rate_hz(o.rate);
    }
    if (o.paths) {
        r.mutable_light_paths()->set_max_rate_hz(o.rate);
        if (o.epsilon) {
            r.mutable_light_paths()->set_epsilon(*o.epsilon);
        }
        r.mutable_light_paths()->set_cluster_by(enumValue<pb::ClusterBy>(o.by, "--by"));
    }
    if (o.volumes) {
        r.mutable_volumes()->set_max_rate_hz(o.rate);
    }
    if (o.particles) {
        r.mutable_particles()->set_max_rate_hz(o.rate);
    }
    return r;
}

// A one-line status on stderr when no total is known (a session that runs on): rewritten in
// place on a terminal, a plain line every 5 s otherwise.
class StatusLine {
public:
    void update(const std::string& text) {
        const auto now = std::chrono::steady_clock::now();
        if (!terminal_ && now - last_ < std::chrono::seconds(5)) {
            return;
        }
        last_ = now;
        std::fprintf(stderr, terminal_ ? "\rwatch  %s   " : "watch  %s\n", text.c_str());
        std::fflush(stderr);
    }
    void finish() {
        if (terminal_) {
            std::fprintf(stderr, "\n");
        }
    }

private:
    bool terminal_ = isatty(fileno(stderr)) != 0;
    std::chrono::steady_clock::time_point last_{};
};

class Watcher {
public:
    Watcher(const WatchOptions& o, const pb::SessionInfo& session)
        : o_(o), folder_(!o.output.empty()   ? o.output
                         : !o.frames.empty() ? o.frames
                                             : "."),
          framesFolder_(o.frames), maxIterations_(session.settings().max_iterations()),
          progress_("watch") {
        // With --until-iteration, every result subscribed to must reach the iteration.
        if (!o.frames.empty()) {
            reached_["frame"] = 0;
        }
        for (const pb::ToolInfo& t : session.tools()) {
            const std::string id = std::to_string(t.tool_id());
            if (t.kind() == pb::TOOL_KIND_PROBE && o.probes) {
                reached_["probe-" + id] = 0;
            }
            if (t.kind() == pb::TOOL_KIND_PROBE && o.paths) {
                reached_["paths-" + id] = 0;
            }
            if (t.kind() == pb::TOOL_KIND_VOLUME && o.volumes) {
                reached_["volume-" + id] = 0;
            }
            if (t.kind() == pb::TOOL_KIND_EMITTER && o.particles) {
                reached_["particles-" + id] = 0;
            }
        }
        reached_["progress"] = 0;
        fs::create_directories(folder_);
        if (!o.frames.empty()) {
            fs::create_directories(framesFolder_);
        }
    }

    // Handles one event; true when the stop condition is met.
    bool handle(const pb::Event& e) {
        switch (e.event_case()) {
        case pb::Event::kProgress:
            onProgress(e.progress());
            break;
        case pb::Event::kFrame:
            onFrame(e.frame());
            break;
        case pb::Event::kProbe: {
            pb::ProbeUpdate u = e.probe();
            u.clear_radiance(); // only sent with a cube-map subscription
            saveResult("probe-" + std::to_string(u.tool_id()), u.iteration(), messageJson(u),
                       {{"total_flux", "W per pass"},
                        {"irradiance", "W/m^2"},
                        {"illuminance_lux", "lx"},
                        {"plot.positions", "m"}});
            break;
        }
        case pb::Event::kLightPaths: {
            const pb::LightPaths& p = e.light_paths();
            saveResult("paths-" + std::to_string(p.tool_id()), p.iteration(), messageJson(p),
                       {{"share", "fraction of the probe's luminous flux, (0, 1]"},
                        {"flux", "W per pass"},
                        {"points.position", "m"}});
            break;
        }
        case pb::Event::kVolume: {
            pb::VolumeUpdate u = e.volume();
            u.clear_radiance(); // the compressed grid: `lightscope volumes export` writes it
            saveResult("volume-" + std::to_string(u.tool_id()), u.iteration(), messageJson(u),
                       {{"max_radiance", "W/(m^2 sr m)"},
                        {"centre", "m"},
                        {"half_extent", "m"},
                        {"raw_bytes", "bytes"}});
            break;
        }
        case pb::Event::kParticles: {
            const pb::ParticleStates& p = e.particles();
            saveResult(
                "particles-" + std::to_string(p.tool_id()), p.iteration(), messageJson(p),
                {{"position", "m"}, {"velocity", "m per step"}, {"trail", "m"}, {"age", "steps"}});
            break;
        }
        case pb::Event::kSceneChanged:
            newline();
            std::fprintf(stderr, "watch: scene version %llu: %s (the accumulation restarts)\n",
                         static_cast<unsigned long long>(e.scene_changed().scene_version()),
                         enumWord(e.scene_changed().reason()).c_str());
            break;
        case pb::Event::kToolsChanged:
            newline();
            std::fprintf(stderr, "watch: the session's tools changed (tools version %llu)\n",
                         static_cast<unsigned long long>(e.tools_changed().tools_version()));
            break;
        case pb::Event::kError:
            newline();
            std::fprintf(stderr, "warning: server: %s\n", e.error().message().c_str());
            break;
        default:
            break;
        }
        show();
        return done();
    }

    bool timeUp() const { return o_.seconds > 0 && seconds() >= o_.seconds; }

    void finish() {
        if (total() > 0) {
            progress_.finish();
        } else {
            status_.finish();
        }
    }

    void summary(const std::string& how) const {
        std::printf("watched session %s for %.2f s (%s): iteration %llu, %s photons, %s "
                    "photons/s; %llu frames, %llu tool results",
                    o_.session.c_str(), seconds(), how.c_str(),
                    static_cast<unsigned long long>(last_.iteration()),
                    formatCount(double(last_.photons())).c_str(),
                    formatCount(last_.photons_per_second()).c_str(),
                    static_cast<unsigned long long>(frames_),
                    static_cast<unsigned long long>(results_));
        if (frames_ > 0) {
            std::printf(", frames in %s", framesFolder_.string().c_str());
        }
        if (results_ > 0) {
            std::printf(", results in %s", folder_.string().c_str());
        }
        std::printf("\n");
    }

private:
    void onProgress(const pb::Progress& p) {
        last_ = p;
        ++progressEvents_;
        reach("progress", p.iteration());
    }

    void onFrame(const pb::Frame& f) {
        const std::string base = "frame-" + std::to_string(f.iteration());
        writeBinaryFile((framesFolder_ / (base + "." + extension(f.encoding()))).string(),
                        f.data());
        if (f.encoding() == pb::FRAME_ENCODING_HALF || f.kind() == pb::FRAME_KIND_FALSE_COLOUR) {
            nlohmann::json meta = messageJson(f);
            meta.erase("data");
            meta.erase("legend_rgb");
            meta["legend_rgb"] = std::vector<uint8_t>(f.legend_rgb().begin(), f.legend_rgb().end());
            meta["units"] = {{"width", "px"},
                             {"height", "px"},
                             {"half", "W/(m^2 sr), linear RGB binary16, row 0 top"},
                             {"range", f.unit()}};
            writeTextFile((framesFolder_ / (base + ".json")).string(), meta.dump(2));
        }
        ++frames_;
        reach("frame", f.iteration());
    }

    // Replaces folder/<name>.json with the message and the units of its fields.
    void saveResult(const std::string& name, uint64_t iteration, nlohmann::json json,
                    const nlohmann::json& units) {
        json["units"] = units;
        const fs::path target = folder_ / (name + ".json"), temporary = folder_ / (name + ".tmp");
        writeTextFile(temporary.string(), json.dump(2));
        fs::rename(temporary, target);
        ++results_;
        reach(name, iteration);
    }

    void reach(const std::string& key, uint64_t iteration) {
        auto it = reached_.find(key);
        if (it == reached_.end()) {
            it = reached_.emplace(key, 0).first; // a tool added while watching
        }
        it->second = std::max(it->second, iteration);
    }

    bool done() const {
        if (o_.count > 0) {
            return counted() >= o_.count;
        }
        if (o_.untilIteration > 0) {
            for (const auto& [key, iteration] : reached_) {
                if (iteration < o_.untilIteration) {
                    return false;
                }
            }
            return true;
        }
        return timeUp();
    }

    // What --count counts: frames when subscribed, else tool results, else progress events.
    uint64_t counted() const {
        if (!o_.frames.empty()) {
            return frames_;
        }
        return (o_.probes || o_.paths || o_.volumes || o_.particles) ? results_ : progressEvents_;
    }

    // How far towards total() the watch is.
    double doneAmount() const {
        if (o_.count > 0) {
            return double(counted());
        }
        if (o_.seconds > 0) {
            return seconds();
        }
        return double(last_.iteration());
    }

    double total() const {
        return o_.untilIteration > 0 ? double(o_.untilIteration)
               : o_.count > 0        ? double(o_.count)
               : o_.seconds > 0      ? o_.seconds
                                     : double(maxIterations_);
    }

    void show() {
        char detail[256];
        std::snprintf(detail, sizeof detail,
                      "iteration %llu, %s photons, %s photons/s, radius %.4g m; frames saved: %llu",
                      static_cast<unsigned long long>(last_.iteration()),
                      formatCount(double(last_.photons())).c_str(),
                      formatCount(last_.photons_per_second()).c_str(), double(last_.radius()),
                      static_cast<unsigned long long>(frames_));
        if (detail == shown_) {
            return; // latest-wins streams resend states; say each one once
        }
        shown_ = detail;
        if (total() > 0) {
            progress_.update(std::min(1.0, doneAmount() / total()), detail);
        } else {
            status_.update(detail);
        }
    }

    void newline() const {
        if (isatty(fileno(stderr))) {
            std::fprintf(stderr, "\n");
        }
    }

    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

    const WatchOptions& o_;
    fs::path folder_, framesFolder_;
    uint32_t maxIterations_;
    std::map<std::string, uint64_t> reached_; // result -> highest iteration received
    pb::Progress last_;
    uint64_t frames_ = 0, results_ = 0, progressEvents_ = 0;
    Progress progress_;
    StatusLine status_;
    std::string shown_; // the last progress detail shown
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

int runWatch(Remote& remote, const WatchOptions& o) {
    pb::SessionRef ref;
    ref.set_session_id(o.session);
    const auto session = remote.call(&pb::SessionService::Stub::GetSession, ref);
    const uint32_t max = session.settings().max_iterations();
    if (o.untilIteration > 0 && max > 0 && o.untilIteration > max) {
        throw std::runtime_error("--until-iteration " + std::to_string(o.untilIteration) +
                                 ": the session stops at its max_iterations " +
                                 std::to_string(max));
    }
    const pb::WatchRequest request = watchRequest(o);
    Watcher watcher(o, session);
    const auto context = remote.context(std::chrono::seconds(0));
    if (o.seconds > 0) {
        context->set_deadline(std::chrono::system_clock::now() +
                              std::chrono::duration_cast<std::chrono::system_clock::duration>(
                                  std::chrono::duration<double>(o.seconds)));
    }
    auto reader = remote.sessions().Watch(context.get(), request);
    pb::Event event;
    bool met = false;
    while (!met && reader->Read(&event)) {
        met = watcher.handle(event);
    }
    if (met) {
        context->TryCancel();
    }
    const grpc::Status status = reader->Finish();
    watcher.finish();
    if (met) {
        watcher.summary("condition met");
        return 0;
    }
    if (status.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED && watcher.timeUp()) {
        watcher.summary(formatDuration(o.seconds) + " elapsed");
        return 0;
    }
    check(status);
    watcher.summary("the server ended the stream");
    return 0;
}

} // namespace

void addWatchCommand(CLI::App& app, int& exitCode) {
    auto o = std::make_shared<WatchOptions>();
    CLI::App* cmd = addRemoteCommand(
        app, "watch",
        "Follow a session: progress on stderr; frames and the latest tool results saved as files",
        exitCode, [o](Remote& remote) { return runWatch(remote, *o); });
    cmd->add_option("session", o->session, "Session id")->required();
    cmd->add_option("--frames", o->frames,
                    "Save each frame as DIR/frame-<iteration>.<png|jpg|half> (and the results)");
    cmd->add_option("-o,--output", o->output,
                    "Folder of the JSON results (default: the --frames DIR, else '.')");
    cmd->add_option("--encoding", o->encoding,
                    "png or jpeg (8-bit sRGB) or half (linear RGB binary16, W/(m^2 sr))")
        ->capture_default_str()
        ->check(CLI::IsMember(enumWords<pb::FrameEncoding>()));
    cmd->add_option("--max-size", o->maxSize,
                    "Largest frame WxH (pixels; default: the render size)");
    cmd->add_option("--rate", o->rate, "Most events per second per subscription (0 = server limit)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    auto* fc = cmd->add_option("--false-colour", o->falseColour,
                               "False-colour frames of illuminance (lx), luminance (cd/m^2) or "
                               "rgb_mean instead of the picture")
                   ->check(CLI::IsMember(enumWords<pb::FalseColourQuantity>()));
    cmd->add_option("--map", o->map,
                    "False-colour map: rainbow, heated_body, locs, hue, viridis (default), turbo")
        ->needs(fc)
        ->check(CLI::IsMember(enumWords<pb::ColourMap>()));
    cmd->add_option("--range", o->range, "False-colour range min,max (lx or cd/m^2; default auto)")
        ->needs(fc);
    cmd->add_flag("--log", o->logarithmic, "Logarithmic false-colour scale")->needs(fc);
    cmd->add_option("--bands", o->bands, "False-colour contour bands (0 = continuous)")->needs(fc);
    cmd->add_option_function<float>(
        "--exposure", [o](float ev) { o->exposure = ev; },
        "Fixed exposure of PNG/JPEG frames (EV on cd/m^2; default automatic)");
    cmd->add_flag("--probes", o->probes, "Save probe-<id>.json: each probe's totals");
    cmd->add_flag("--paths", o->paths, "Save paths-<id>.json: each probe's light paths");
    cmd->add_option_function<float>(
           "--epsilon", [o](float e) { o->epsilon = e; },
           "Light paths below this share of the flux are merged away, [0, 1) (default 0.1)")
        ->check(CLI::Range(0.0f, 0.999f));
    cmd->add_option("--by", o->by, "Cluster light paths by 'interaction' (default) or 'object'")
        ->check(CLI::IsMember(enumWords<pb::ClusterBy>()));
    cmd->add_flag("--volumes", o->volumes, "Save volume-<id>.json: each volume's state");
    cmd->add_flag("--particles", o->particles,
                  "Save particles-<id>.json: each emitter's particles");
    auto* until = cmd->add_option("--until-iteration", o->untilIteration,
                                  "Stop once everything subscribed reached this iteration")
                      ->check(CLI::PositiveNumber);
    auto* count = cmd->add_option("--count", o->count,
                                  "Stop after K frames (without --frames: K tool results)")
                      ->check(CLI::PositiveNumber);
    auto* seconds = cmd->add_option("--seconds", o->seconds, "Stop after T seconds")
                        ->check(CLI::PositiveNumber);
    until->excludes(count)->excludes(seconds);
    count->excludes(seconds);
}

} // namespace ls::cli
