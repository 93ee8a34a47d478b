// A session against the engine run directly: the same seed and settings give the same frames and
// the same probe, bit for bit; scene edits and camera changes reset what they must.
#include "image/image_codec.h"
#include "inspect/light_paths.h"
#include "scene/gltf_loader.h"
#include "server/session_helpers.h"
#include "sppm/render_job.h"
#include "trace/embree/cpu_photon_tracer.h"

#include <gtest/gtest.h>

namespace ls::test {
namespace {

constexpr int kSize = 32;
constexpr uint64_t kPhotons = 20000;
constexpr uint64_t kSeed = 7;
constexpr uint32_t kIterations = 3;

pb::RenderSettings smallSettings() {
    return fixedSettings(kSize, kPhotons, kSeed, kIterations);
}

Scene demoScene() {
    const std::string glb = demoSceneGlb();
    return loadGltfMemory({reinterpret_cast<const uint8_t*>(glb.data()), glb.size()},
                          "cornell.glb");
}

TEST(SessionParity, HalfFloatFrameEqualsTheEngineRunDirectly) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, smallSettings());
    const pb::Frame last = halfFrameAt(server, demo.sessionId, kIterations);

    const Scene scene = demoScene();
    ThreadPool pool(2);
    RenderSettings settings;
    settings.sppm.width = settings.sppm.height = kSize;
    settings.sppm.seed = settings.trace.seed = kSeed;
    settings.photonsPerIteration = kPhotons;
    RenderJob job(scene, settings, pool);
    for (uint32_t i = 0; i < kIterations; ++i) {
        job.iterate();
    }
    ASSERT_EQ(last.width(), uint32_t(kSize));
    ASSERT_EQ(last.height(), uint32_t(kSize));
    EXPECT_EQ(last.data(), encodeHalf(job.image().data)) << "frames differ from the direct render";
}

TEST(SessionParity, ProbeEqualsTheEngineRunDirectlyAndEditsChangeItsPaths) {
    ServerProcess server;
    pb::RenderSettings settings = smallSettings();
    settings.set_photons_per_iteration(100000);
    const DemoSession demo = openDemoSession(server, settings, /*startPaused=*/true);
    // Between the mirror box's lit face and the glass sphere.
    const uint32_t probe = addSphereProbe(server, demo.sessionId, 0.05f, 0.7f, -0.2f, 0.15f);
    pb::SessionRef ref;
    ref.set_session_id(demo.sessionId);
    pb::SessionInfo info;
    grpc::ClientContext rc;
    ASSERT_TRUE(server.sessions()->ResumeSession(&rc, ref, &info).ok());
    waitForState(server, demo.sessionId, pb::SESSION_STATE_FINISHED);

    pb::ToolRef tool;
    tool.set_session_id(demo.sessionId);
    tool.set_tool_id(probe);
    pb::ProbeUpdate exported;
    grpc::ClientContext ec;
    ASSERT_TRUE(server.sessions()->ExportProbe(&ec, tool, &exported).ok());

    const Scene scene = demoScene();
    ThreadPool pool(2);
    Accel accel(scene);
    TraceSettings trace;
    trace.seed = kSeed;
    CpuPhotonTracer tracer(accel, pool, trace);
    Probe direct(SphereProbe{{0.05f, 0.7f, -0.2f}, 0.15f}, Selection(), 32);
    SegmentBatch batch;
    for (uint32_t pass = 0; pass < kIterations; ++pass) {
        tracer.trace(pass, 100000, batch);
        direct.consume(batch, pool);
    }
    ASSERT_EQ(exported.radiance().size(), direct.layout().texelCount() * 3 * sizeof(float));
    const auto* radiance = reinterpret_cast<const float*>(exported.radiance().data());
    for (uint32_t t = 0; t < direct.layout().texelCount(); ++t) {
        const Rgb r = direct.radiance(t);
        ASSERT_EQ(radiance[3 * t], r.x) << "texel " << t;
        ASSERT_EQ(radiance[3 * t + 2], r.z) << "texel " << t;
        ASSERT_EQ(exported.counts(int(t)), direct.texelCount(t));
    }
    EXPECT_FLOAT_EQ(exported.total_flux().g(), direct.totalFlux().y);

    // Light paths by object: the mirror box reflects light into the probe...
    uint32_t mirror = kNoId;
    for (uint32_t o = 0; o < scene.objects.size(); ++o) {
        if (scene.objects[o].name == "mirror_box") {
            mirror = o;
        }
    }
    ASSERT_NE(mirror, kNoId);
    const auto pathsThroughMirror = [&] {
        pb::QueryLightPathsRequest q;
        q.set_session_id(demo.sessionId);
        q.set_tool_id(probe);
        q.set_epsilon(0.0f);
        q.set_cluster_by(pb::CLUSTER_BY_OBJECT);
        pb::LightPaths paths;
        grpc::ClientContext c;
        EXPECT_TRUE(server.sessions()->QueryLightPaths(&c, q, &paths).ok());
        EXPECT_GT(paths.paths_size(), 0);
        int through = 0;
        for (const auto& p : paths.paths()) {
            EXPECT_EQ(p.points(p.points_size() - 1).event(), pb::INTERACTION_EVENT_PROBE);
            for (const auto& point : p.points()) {
                through += point.has_object_id() && point.object_id() == mirror;
            }
        }
        return through;
    };
    EXPECT_GT(pathsThroughMirror(), 0);

    // ... until it is moved out of the box (10 m down): the next probe update has no such path.
    pb::EditSceneRequest edit;
    edit.set_session_id(demo.sessionId);
    auto* move = edit.add_transforms();
    move->set_object_id(mirror);
    const float translate[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -10, 0, 1};
    for (float v : translate) {
        move->add_matrix(v);
    }
    grpc::ClientContext editContext;
    ASSERT_TRUE(server.sessions()->EditScene(&editContext, edit, &info).ok());
    const pb::SessionInfo edited = waitForState(server, demo.sessionId, pb::SESSION_STATE_FINISHED);
    EXPECT_GT(edited.scene_version(), info.scene_version());
    EXPECT_EQ(edited.progress().iteration(), kIterations); // reset, then run to the limit again
    EXPECT_EQ(pathsThroughMirror(), 0);
}

// Small settings with no end: the session renders until it is paused.
pb::RenderSettings endlessSettings() {
    pb::RenderSettings settings = smallSettings();
    settings.set_max_iterations(0);
    return settings;
}

pb::WatchRequest pngFrames(const std::string& sessionId) {
    pb::WatchRequest w;
    w.set_session_id(sessionId);
    w.mutable_frames()->set_encoding(pb::FRAME_ENCODING_PNG);
    return w;
}

// What a running session guarantees whatever the load: the change is announced before any frame
// of the new view, and after the announcement no frame of the old view arrives. (How many passes
// the new view has when its first frame is encoded depends on the load: latest wins.)
TEST(SessionParity, CameraChangeIsAnnouncedBeforeTheNewViewsFrames) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, endlessSettings());
    const pb::WatchRequest w = pngFrames(demo.sessionId);
    uint64_t oldVersion = 0, newVersion = 0;
    ASSERT_TRUE(watchUntil(server, w, [&](const pb::Event& e) {
        if (e.has_scene_changed()) {
            EXPECT_GT(e.scene_changed().scene_version(), oldVersion);
            EXPECT_EQ(e.scene_changed().reason(), pb::SCENE_CHANGE_REASON_CAMERA);
            newVersion = e.scene_changed().scene_version();
        }
        if (!e.has_frame()) {
            return false;
        }
        if (oldVersion == 0) {
            oldVersion = e.frame().scene_version();
            setCamera(server, newView(demo.sessionId));
        }
        EXPECT_EQ(e.frame().scene_version(), newVersion == 0 ? oldVersion : newVersion);
        return newVersion != 0;
    }));
    const pb::SessionInfo info = sessionInfo(server, demo.sessionId);
    EXPECT_NEAR(info.camera().position().z(), 3.0f, 1e-6f);
}

// On a paused session nothing else runs, so the restart is exact: the new view's first frame is
// the last pass gathered again at once, iteration 1.
TEST(SessionParity, CameraChangeRestartsThePausedImageAtOnePass) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, endlessSettings());
    const pb::WatchRequest w = pngFrames(demo.sessionId);
    ASSERT_TRUE(watchUntil(
        server, w, [](const pb::Event& e) { return e.has_frame() && e.frame().iteration() >= 3; }));
    pb::SessionRef ref;
    ref.set_session_id(demo.sessionId);
    pb::SessionInfo paused;
    grpc::ClientContext pc;
    ASSERT_TRUE(server.sessions()->PauseSession(&pc, ref, &paused).ok());
    setCamera(server, newView(demo.sessionId));
    uint64_t newVersion = 0, iteration = 0;
    ASSERT_TRUE(watchUntil(server, w, [&](const pb::Event& e) {
        if (e.has_frame() && e.frame().scene_version() > paused.scene_version()) {
            newVersion = e.frame().scene_version();
            iteration = e.frame().iteration();
            return true;
        }
        return false;
    }));
    EXPECT_EQ(iteration, 1u);
    const pb::SessionInfo info = sessionInfo(server, demo.sessionId);
    EXPECT_EQ(info.scene_version(), newVersion);
    EXPECT_EQ(info.state(), pb::SESSION_STATE_PAUSED);
    EXPECT_NEAR(info.camera().position().z(), 3.0f, 1e-6f);
}

} // namespace
} // namespace ls::test
