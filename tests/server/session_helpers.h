// Session helpers for server tests: opening a session on the demo scene, waiting for a state,
// adding a probe, and reading Watch events until a condition holds.
#pragma once

#include "server/server_process.h"

#include <functional>

namespace ls::test {

struct DemoSession {
    std::string sceneId, sessionId;
};

// Uploads the demo scene and creates a session with these settings.
DemoSession openDemoSession(const ServerProcess& server, const pb::RenderSettings& settings,
                            bool startPaused = false);

pb::SessionInfo sessionInfo(const ServerProcess& server, const std::string& sessionId);

// The session's photons per wall-clock second over `seconds`, from its photon count.
double photonsPerSecond(const ServerProcess& server, const std::string& sessionId, double seconds);

// Polls GetSession until the state is reached (fails the test after `seconds`).
pb::SessionInfo waitForState(const ServerProcess& server, const std::string& sessionId,
                             pb::SessionState state, double seconds = 60);

// A camera change to another view of the demo scene: at (0, 1, 3) looking down -z.
pb::SetCameraRequest newView(const std::string& sessionId);
void setCamera(const ServerProcess& server, const pb::SetCameraRequest& request);

uint32_t addSphereProbe(const ServerProcess& server, const std::string& sessionId, float x, float y,
                        float z, float radius, int resolution = 32);

// Settings of a short, reproducible session: size x size pixels, `photons` per pass, `seed`,
// finished after `iterations` passes.
pb::RenderSettings fixedSettings(uint32_t size, uint64_t photons, uint64_t seed,
                                 uint32_t iterations);

// The session's HALF (linear binary16) frame of pass `iteration` (fails the test after 60 s).
pb::Frame halfFrameAt(const ServerProcess& server, const std::string& sessionId,
                      uint32_t iteration);

// Reads events until `done` returns true or `seconds` pass; returns whether it was done.
bool watchUntil(const ServerProcess& server, const pb::WatchRequest& request,
                const std::function<bool(const pb::Event&)>& done, double seconds = 60);

} // namespace ls::test
