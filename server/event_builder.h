// Builds the Watch stream's events from a session's live state: frames (beauty or false colour,
// PNG/JPEG/half, downsized), probe updates (half-float cube map, spherical-plot mesh), light
// paths, volume updates (log-quantised and zlib-compressed), particle states and progress. The
// same functions serve the unary export calls at full precision.
#pragma once

#include "inspect/light_paths.h"
#include "lightscope/v1/events.pb.h"
#include "lightscope/v1/sessions.pb.h"
#include "session/live_session.h"

#include <memory>
#include <optional>
#include <string>

namespace ls::server {

namespace pb = ::lightscope::v1;

// Throws std::invalid_argument (named fields) for bad subscription parameters; call once when a
// Watch starts so that the stream fails early.
void validateFrameSubscription(const pb::FrameSubscription& frames);
// Whether the frames are false colour (otherwise beauty).
bool isFalseColour(const pb::FrameSubscription& frames);

// What a frame needs from the live state, copied so that encoding runs off the session's lock:
// the radiance image, or the irradiance image for an illuminance false-colour frame.
struct FrameSource {
    Image image;
    uint64_t iteration = 0;
};
FrameSource frameSource(const LiveSession& live, const pb::FrameSubscription& frames);
pb::Frame buildFrame(FrameSource source, const pb::FrameSubscription& frames);

enum class Precision : uint8_t {
    Stream,
    Export
}; // half floats and no counts, or float32 with counts

// What a tool's events need from the live state, copied under the session's lock like a frame's
// source, so that the plots, clusters, quantisation and compression run off it. nullopt: the
// session has no such tool of that kind.
struct ProbeSource {
    uint32_t id = 0;
    uint64_t iteration = 0;
    Probe probe;                        // a copy of its accumulators
    std::shared_ptr<const Scene> scene; // the names light paths are described with
};
std::optional<ProbeSource> probeSource(const LiveSession& live, uint32_t id);
pb::ProbeUpdate buildProbeUpdate(const ProbeSource& source, const pb::ProbeSubscription& options,
                                 Precision precision);
pb::LightPaths buildLightPaths(const ProbeSource& source, std::optional<float> epsilon,
                               ClusterBy by);

struct VolumeSource {
    uint32_t id = 0;
    uint64_t iteration = 0;
    int resolution = 0;
    VolumeBox box;
    std::vector<float> radiance;  // RGB per voxel, W/(m^2 sr m)
    std::vector<uint32_t> counts; // photons per voxel; only for Precision::Export
};
std::optional<VolumeSource> volumeSource(const LiveSession& live, uint32_t id, Precision precision);
pb::VolumeUpdate buildVolumeUpdate(const VolumeSource& source, Precision precision);

struct ParticleSource {
    uint32_t id = 0;
    uint64_t iteration = 0;
    uint32_t spawned = 0;
    std::vector<Particle> particles;
};
std::optional<ParticleSource> particleSource(const LiveSession& live, uint32_t id);
pb::ParticleStates buildParticleStates(const ParticleSource& source);

// The inverse of the stream's volume encoding, for clients and tests: RGB per voxel.
std::vector<float> decodeLog8Volume(const std::string& compressed, size_t voxels,
                                    float maxRadiance);

} // namespace ls::server
