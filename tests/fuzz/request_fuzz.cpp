// libFuzzer target for request handling: the first byte picks a request type, the rest is parsed
// as that protobuf message and handed to the server's validation and conversion code (convert.h,
// the Watch subscription check, scene edits) and on to the engine objects it would build, against
// the demo scene. Every outcome must be a clean status: INVALID_ARGUMENT, NOT_FOUND,
// RESOURCE_EXHAUSTED and so on. A crash, a sanitizer report or an INTERNAL status is a finding.
#include "scene/demo_scenes.h"
#include "scene/gltf_loader.h"
#include "server/call_guard.h"
#include "server/convert.h"
#include "server/watch_reactor.h"

#include <cstdio>
#include <cstdlib>
#include <google/protobuf/stubs/logging.h>

namespace {

using namespace ls;
using namespace ls::server;

const Scene& demo() {
    static const Scene scene = [] {
        const std::vector<uint8_t> glb = makeCornellBox(CornellLight::Area, 16, 8).toGlb();
        return loadGltfMemory(glb, "demo.glb");
    }();
    return scene;
}

const Accel& demoAccel() {
    static const Accel accel(demo());
    return accel;
}

Limits fuzzLimits() {
    Limits l;
    l.maxVolumeResolution = 48; // keep allocations small; the limit check itself is fuzzed
    l.maxParticles = 200;
    l.maxPhotonsPerIteration = 1'000'000;
    return l;
}

template <class Message> bool parse(Message& m, const uint8_t* data, size_t size) {
    return m.ParseFromArray(data, int(size));
}

void handle(uint8_t kind, const uint8_t* data, size_t size) {
    static const Limits limits = fuzzLimits();
    switch (kind % 8) {
    case 0: {
        pb::RenderSettings m;
        if (parse(m, data, size)) {
            // The demo scene has no files but its own: every map_file is refused.
            settingsFromProto(m, demo(), limits, [](const std::string& path) -> std::string {
                throw invalidArgument("settings.environment.map_file", "no file '" + path + "'");
            });
        }
        break;
    }
    case 1: {
        pb::ProbeDefinition m;
        if (parse(m, data, size)) {
            const ProbeDefinition d = probeFromProto(m, demo());
            Probe probe(d.shape, d.selection, d.resolution);
        }
        break;
    }
    case 2: {
        pb::VolumeDefinition m;
        if (parse(m, data, size)) {
            const VolumeDefinition d = volumeFromProto(m, demo(), limits);
            Volume volume(d.box, d.settings, d.selection);
        }
        break;
    }
    case 3: {
        pb::EmitterDefinition m;
        if (parse(m, data, size)) {
            const EmitterDefinition d = emitterFromProto(m, demo(), limits);
            ParticleField field(demoAccel(), d.emitter, d.selection);
            field.step();
        }
        break;
    }
    case 4: {
        pb::EditSceneRequest m;
        if (parse(m, data, size)) {
            editedScene(demo(), editsFromProto(m));
        }
        break;
    }
    case 5: {
        pb::WatchRequest m;
        if (parse(m, data, size)) {
            validateWatchRequest(m, limits);
        }
        break;
    }
    case 6: {
        pb::Camera m;
        if (parse(m, data, size)) {
            cameraFromProto(m, "camera");
        }
        break;
    }
    default: {
        pb::Selection m;
        if (parse(m, data, size)) {
            selectionFromProto(m, demo(), "selection");
        }
        break;
    }
    }
}

} // namespace

// Malformed strings are part of the game; protobuf's log line about each one is only noise.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    google::protobuf::SetLogHandler(
        [](google::protobuf::LogLevel, const char*, int, const std::string&) {});
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) {
        return 0;
    }
    try {
        handle(data[0], data + 1, size - 1);
    } catch (...) {
        const grpc::Status status = statusOf(std::current_exception());
        if (status.error_code() == grpc::StatusCode::INTERNAL ||
            status.error_code() == grpc::StatusCode::UNKNOWN) {
            std::fprintf(stderr, "request handling gave %d: %s\n", int(status.error_code()),
                         status.error_message().c_str());
            std::abort();
        }
    }
    return 0;
}
