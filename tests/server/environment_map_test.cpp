// An environment map uploaded with the scene and named in the session's settings (kind MAP):
// the session's frame equals the engine's render under the same map bit for bit, a uniform map
// lights a floor to rho L, and maps that are missing, not images or damaged are refused with
// INVALID_ARGUMENT naming the field, without the server's paths.
#include "core/units.h"
#include "image/image_codec.h"
#include "image/image_io.h"
#include "scene/gltf_builder.h"
#include "scene/gltf_loader.h"
#include "server/session_helpers.h"
#include "session/environment_setting.h"
#include "sppm/render_job.h"
#include "support/test_scenes.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace ls::test {
namespace {

constexpr int kSize = 32;
constexpr uint64_t kPhotons = 40000;
constexpr uint64_t kSeed = 3;
constexpr uint32_t kIterations = 4;
constexpr float kAlbedo = 0.5f;

// A grey floor of 4 m seen from 2 m straight above (40 degrees of view: only floor in sight),
// and no light: the environment is all there is. Small, so that most photons land in view.
std::string floorGlb() {
    GltfBuilder b("floor_under_sky");
    b.addMeshNode("floor", mesh::quad({-2, 0, -2}, {0, 0, 4}, {4, 0, 0}),
                  b.addMaterial(MaterialDesc::lambert("floor", {kAlbedo, kAlbedo, kAlbedo})));
    b.addCameraNode({.name = "camera", .aspectRatio = 1.0f}, {0, 2, 0}, {0, 0, 0}, {0, 0, -1});
    const std::vector<uint8_t> glb = b.toGlb();
    return {glb.begin(), glb.end()};
}

// An EXR of w x h pixels, `value(x, y)` cd/m^2 each, as file bytes.
std::string exrBytes(const std::string& name, int w, int h, float (*value)(int, int)) {
    Image image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < 3; ++c) {
                image.data[3 * (size_t(y) * size_t(w) + size_t(x)) + size_t(c)] = value(x, y);
            }
        }
    }
    const std::string path = test::tempPath(name);
    writeImage(path, image, ToneMap{});
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

float sky(int, int y) {
    return y < 16 ? 4.0f + float(y) : 0.5f; // bright above the horizon, with a gradient
}
float uniform(int, int) {
    return 2.0f;
}

pb::RenderSettings mapSettings(const std::string& mapFile) {
    pb::RenderSettings s = fixedSettings(kSize, kPhotons, kSeed, kIterations);
    s.mutable_environment()->set_kind(pb::ENVIRONMENT_KIND_MAP);
    s.mutable_environment()->set_map_file(mapFile);
    s.mutable_environment()->set_rotation_degrees(30);
    return s;
}

struct Uploaded {
    std::string sceneId;
    std::string skyExr;
};

Uploaded uploadFloorWithMaps(const ServerProcess& server) {
    Uploaded out{"", exrBytes("sky.exr", 64, 32, sky)};
    pb::SceneInfo info;
    const grpc::Status s = upload(*server.scenes(),
                                  {{"floor.glb", floorGlb()},
                                   {"maps/sky.exr", out.skyExr},
                                   {"maps/uniform.exr", exrBytes("uniform.exr", 16, 8, uniform)},
                                   {"maps/broken.exr", "not an EXR at all"}},
                                  &info);
    EXPECT_TRUE(s.ok()) << s.error_message();
    out.sceneId = info.scene_id();
    return out;
}

grpc::Status createSession(const ServerProcess& server, const std::string& sceneId,
                           const pb::RenderSettings& settings, pb::SessionInfo* info) {
    pb::CreateSessionRequest r;
    r.set_scene_id(sceneId);
    *r.mutable_settings() = settings;
    grpc::ClientContext c;
    return server.sessions()->CreateSession(&c, r, info);
}

TEST(EnvironmentMap, ASessionUnderAnUploadedMapEqualsTheEngineRunDirectly) {
    ServerProcess server;
    const Uploaded scene = uploadFloorWithMaps(server);
    pb::SessionInfo info;
    const grpc::Status created =
        createSession(server, scene.sceneId, mapSettings("maps/sky.exr"), &info);
    ASSERT_TRUE(created.ok()) << created.error_message();
    EXPECT_EQ(info.settings().environment().map_file(), "maps/sky.exr");
    const pb::Frame frame = halfFrameAt(server, info.session_id(), kIterations);

    const std::string glb = floorGlb();
    Scene direct =
        loadGltfMemory({reinterpret_cast<const uint8_t*>(glb.data()), glb.size()}, "floor.glb");
    RenderSettings settings;
    settings.sppm.width = settings.sppm.height = kSize;
    settings.sppm.seed = settings.trace.seed = kSeed;
    settings.photonsPerIteration = kPhotons;
    settings.environment.kind = EnvironmentSetting::Kind::File;
    settings.environment.file = test::tempPath("sky.exr");
    settings.environment.rotationDegrees = 30;
    applyEnvironment(direct, settings.environment);
    ThreadPool pool(2);
    RenderJob job(direct, settings, pool);
    for (uint32_t i = 0; i < kIterations; ++i) {
        job.iterate();
    }
    EXPECT_EQ(frame.data(), encodeHalf(job.image().data)) << "frames differ from the direct render";
}

TEST(EnvironmentMap, AUniformMapLightsAFloorToAlbedoTimesItsRadiance) {
    ServerProcess server;
    const Uploaded scene = uploadFloorWithMaps(server);
    pb::SessionInfo info;
    ASSERT_TRUE(createSession(server, scene.sceneId, mapSettings("maps/uniform.exr"), &info).ok());
    const pb::Frame frame = halfFrameAt(server, info.session_id(), kIterations);
    ASSERT_EQ(frame.data().size(), size_t(kSize) * kSize * 3 * 2);
    double sum = 0;
    for (const float v : decodeHalf(frame.data())) {
        sum += v;
    }
    // Nothing hides the sky: E = pi L everywhere on the floor, so it reflects rho L (W/(m^2 sr)).
    const double expected = kAlbedo * uniform(0, 0) / kLumensPerWatt;
    EXPECT_NEAR(sum / double(kSize * kSize * 3) / expected, 1.0, 0.03);
}

TEST(EnvironmentMap, BadMapsAreRefusedNamingTheFieldNotTheServersPaths) {
    ServerProcess server;
    const Uploaded scene = uploadFloorWithMaps(server);
    const auto refusal = [&](const std::string& mapFile) {
        pb::SessionInfo info;
        const grpc::Status s = createSession(server, scene.sceneId, mapSettings(mapFile), &info);
        EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << mapFile;
        EXPECT_EQ(s.error_message().find(server.dataDir().string()), std::string::npos)
            << s.error_message();
        return s.error_message();
    };
    EXPECT_NE(refusal("maps/missing.exr").find("settings.environment.map_file"), std::string::npos);
    EXPECT_NE(refusal("floor.glb").find("expected a linear .hdr or .exr image"), std::string::npos);
    EXPECT_NE(refusal("maps/broken.exr").find("maps/broken.exr cannot be read"), std::string::npos);
    EXPECT_NE(refusal("").find("is required for kind MAP"), std::string::npos);
    pb::RenderSettings colour = mapSettings("maps/sky.exr");
    colour.mutable_environment()->set_kind(pb::ENVIRONMENT_KIND_COLOUR);
    pb::SessionInfo info;
    EXPECT_EQ(createSession(server, scene.sceneId, colour, &info).error_code(),
              grpc::StatusCode::INVALID_ARGUMENT);
    // The server is still there, and a good map still works after the bad ones.
    EXPECT_TRUE(createSession(server, scene.sceneId, mapSettings("maps/sky.exr"), &info).ok());
}

} // namespace
} // namespace ls::test
