// Bad requests against a real server: each gets INVALID_ARGUMENT naming the field, NOT_FOUND,
// RESOURCE_EXHAUSTED naming the limit, or UNAUTHENTICATED; the server keeps serving throughout.
#include "server/session_helpers.h"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>

namespace ls::test {
namespace {

pb::RenderSettings tiny() {
    pb::RenderSettings s;
    s.set_width(16);
    s.set_height(16);
    s.set_photons_per_iteration(2000);
    s.set_max_iterations(1);
    return s;
}

template <class Request, class Response, class Call>
grpc::Status call(const ServerProcess& server, Call method, const Request& request) {
    auto stub = server.sessions();
    Response response;
    grpc::ClientContext c;
    return ((*stub).*method)(&c, request, &response);
}

void expectStatus(const grpc::Status& s, grpc::StatusCode code, const std::string& text) {
    EXPECT_EQ(s.error_code(), code) << s.error_message();
    EXPECT_NE(s.error_message().find(text), std::string::npos) << s.error_message();
}

TEST(RequestValidation, BadFieldsAreNamedAndUnknownIdsAreNotFound) {
    ServerProcess server({"--max-volume-resolution=64", "--max-sessions=1"});
    const DemoSession demo = openDemoSession(server, tiny());
    using S = pb::SessionService::Stub;

    pb::AddProbeRequest probe;
    probe.set_session_id(demo.sessionId);
    probe.mutable_probe()->mutable_sphere()->set_radius(std::nanf(""));
    expectStatus(call<pb::AddProbeRequest, pb::ToolInfo>(server, &S::AddProbe, probe),
                 grpc::StatusCode::INVALID_ARGUMENT, "probe.sphere.radius");
    probe.mutable_probe()->mutable_sphere()->set_radius(-1);
    expectStatus(call<pb::AddProbeRequest, pb::ToolInfo>(server, &S::AddProbe, probe),
                 grpc::StatusCode::INVALID_ARGUMENT, "probe.sphere.radius");
    probe.mutable_probe()->mutable_disc()->set_radius(0.1f); // zero normal
    expectStatus(call<pb::AddProbeRequest, pb::ToolInfo>(server, &S::AddProbe, probe),
                 grpc::StatusCode::INVALID_ARGUMENT, "probe.disc.normal");
    probe.mutable_probe()->mutable_sphere()->set_radius(0.1f);
    probe.mutable_probe()->mutable_selection()->set_expression("L (D");
    expectStatus(call<pb::AddProbeRequest, pb::ToolInfo>(server, &S::AddProbe, probe),
                 grpc::StatusCode::INVALID_ARGUMENT, "probe.selection");
    probe.mutable_probe()->clear_selection();
    probe.mutable_probe()->set_resolution(4);
    expectStatus(call<pb::AddProbeRequest, pb::ToolInfo>(server, &S::AddProbe, probe),
                 grpc::StatusCode::INVALID_ARGUMENT, "probe.resolution");
    probe.set_session_id("no-such-session");
    expectStatus(call<pb::AddProbeRequest, pb::ToolInfo>(server, &S::AddProbe, probe),
                 grpc::StatusCode::NOT_FOUND, "no-such-session");

    pb::AddVolumeRequest volume;
    volume.set_session_id(demo.sessionId);
    volume.mutable_volume()->set_resolution(128);
    expectStatus(call<pb::AddVolumeRequest, pb::ToolInfo>(server, &S::AddVolume, volume),
                 grpc::StatusCode::RESOURCE_EXHAUSTED, "--max-volume-resolution = 64");
    volume.mutable_volume()->set_resolution(16);
    expectStatus(call<pb::AddVolumeRequest, pb::ToolInfo>(server, &S::AddVolume, volume),
                 grpc::StatusCode::INVALID_ARGUMENT, "volume.resolution");

    pb::ToolRef unknownTool;
    unknownTool.set_session_id(demo.sessionId);
    unknownTool.set_tool_id(99);
    expectStatus(call<pb::ToolRef, pb::ProbeUpdate>(server, &S::ExportProbe, unknownTool),
                 grpc::StatusCode::NOT_FOUND, "probe 99");
    expectStatus(call<pb::ToolRef, pb::RemoveToolResponse>(server, &S::RemoveTool, unknownTool),
                 grpc::StatusCode::NOT_FOUND, "tool 99");

    pb::SetCameraRequest camera;
    camera.set_session_id(demo.sessionId);
    camera.mutable_camera()->mutable_forward()->set_z(-1);
    camera.mutable_camera()->mutable_up()->set_z(1); // parallel to forward
    expectStatus(call<pb::SetCameraRequest, pb::SessionInfo>(server, &S::SetCamera, camera),
                 grpc::StatusCode::INVALID_ARGUMENT, "camera.up");

    pb::EditSceneRequest edit;
    edit.set_session_id(demo.sessionId);
    edit.add_materials()->set_roughness(2);
    expectStatus(call<pb::EditSceneRequest, pb::SessionInfo>(server, &S::EditScene, edit),
                 grpc::StatusCode::INVALID_ARGUMENT, "materials.roughness");

    pb::CreateSessionRequest second;
    second.set_scene_id(demo.sceneId);
    *second.mutable_settings() = tiny();
    expectStatus(call<pb::CreateSessionRequest, pb::SessionInfo>(server, &S::CreateSession, second),
                 grpc::StatusCode::RESOURCE_EXHAUSTED, "--max-sessions = 1");
    second.set_scene_id("no-such-scene");
    expectStatus(call<pb::CreateSessionRequest, pb::SessionInfo>(server, &S::CreateSession, second),
                 grpc::StatusCode::NOT_FOUND, "no-such-scene");

    // After all that, the server still serves.
    EXPECT_TRUE(server.running());
    EXPECT_EQ(sessionInfo(server, demo.sessionId).session_id(), demo.sessionId);
    EXPECT_EQ(server.stop(), 0) << server.output();
}

// Item of the hardening issue: 200,000 nested brackets in one request (400 KB, under the
// receive limit) overflowed the parser's stack and killed the server with every session.
TEST(RequestValidation, DeeplyNestedAndHugeExpressionsAreRefusedAndTheServerLives) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, tiny());
    using S = pb::SessionService::Stub;
    pb::SetRenderSettingsRequest settings;
    settings.set_session_id(demo.sessionId);
    *settings.mutable_settings() = tiny();
    const std::string brackets = std::string(200000, '(') + "L" + std::string(200000, ')');
    settings.mutable_settings()->mutable_selection()->set_expression(brackets);
    const grpc::Status huge = call<pb::SetRenderSettingsRequest, pb::SessionInfo>(
        server, &S::SetRenderSettings, settings);
    expectStatus(huge, grpc::StatusCode::INVALID_ARGUMENT, "too long");
    EXPECT_LT(huge.error_message().size(), 400u) << "the error echoes a short prefix only";
    const std::string deep = std::string(1000, '(') + "L" + std::string(1000, ')');
    settings.mutable_settings()->mutable_selection()->set_expression(deep);
    expectStatus(call<pb::SetRenderSettingsRequest, pb::SessionInfo>(server, &S::SetRenderSettings,
                                                                     settings),
                 grpc::StatusCode::INVALID_ARGUMENT, "nested too deep");
    EXPECT_TRUE(server.running());
    EXPECT_EQ(sessionInfo(server, demo.sessionId).session_id(), demo.sessionId);
    EXPECT_EQ(server.output().find(std::string(200, '(')), std::string::npos)
        << "the log holds no long run of the expression";
}

TEST(RequestValidation, ValidateSelectionAnswersWithTheMessageAndPosition) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, tiny());
    using S = pb::SessionService::Stub;
    const auto validate = [&](const std::string& expression, pb::SelectionPreset preset) {
        pb::ValidateSelectionRequest r;
        r.set_session_id(demo.sessionId);
        r.mutable_selection()->set_expression(expression);
        r.mutable_selection()->set_preset(preset);
        auto stub = server.sessions();
        pb::ValidateSelectionResponse out;
        grpc::ClientContext c;
        EXPECT_TRUE(stub->ValidateSelection(&c, r, &out).ok());
        return out;
    };
    const auto good =
        validate("L<area_light> .* S<mirror_box> D", pb::SELECTION_PRESET_UNSPECIFIED);
    EXPECT_TRUE(good.valid()) << good.message();
    EXPECT_EQ(good.event_atoms(), 4u);
    const auto bad = validate("L .* <nothing> D", pb::SELECTION_PRESET_UNSPECIFIED);
    EXPECT_FALSE(bad.valid());
    EXPECT_EQ(bad.position(), 6u);
    EXPECT_NE(bad.message().find("no object named 'nothing'"), std::string::npos) << bad.message();
    EXPECT_TRUE(validate("", pb::SELECTION_PRESET_CAUSTIC).valid());
    const auto both = validate("L D", pb::SELECTION_PRESET_CAUSTIC);
    EXPECT_FALSE(both.valid());
    EXPECT_NE(both.message().find("not both"), std::string::npos) << both.message();
    EXPECT_FALSE(validate("", pb::SelectionPreset(77)).valid());
    pb::ValidateSelectionRequest unknown;
    unknown.set_session_id("no-such-session");
    expectStatus(call<pb::ValidateSelectionRequest, pb::ValidateSelectionResponse>(
                     server, &S::ValidateSelection, unknown),
                 grpc::StatusCode::NOT_FOUND, "no-such-session");
}

// Settings or tools whose estimated memory is past --max-session-memory are refused before
// anything is allocated: a pass of 1e8 photons at depth 64, or emitter after emitter of 10,000
// particles with 1,024-point trails.
TEST(RequestValidation, SessionsPastTheirMemoryLimitAreRefused) {
    ServerProcess server({"--max-session-memory=2000000000"});
    const DemoSession demo = openDemoSession(server, tiny());
    using S = pb::SessionService::Stub;
    pb::CreateSessionRequest create;
    create.set_scene_id(demo.sceneId);
    create.mutable_settings()->set_photons_per_iteration(100'000'000);
    create.mutable_settings()->set_max_depth(64);
    expectStatus(call<pb::CreateSessionRequest, pb::SessionInfo>(server, &S::CreateSession, create),
                 grpc::StatusCode::RESOURCE_EXHAUSTED, "--max-session-memory = 2000000000");
    pb::SetRenderSettingsRequest settings;
    settings.set_session_id(demo.sessionId);
    *settings.mutable_settings() = create.settings();
    expectStatus(call<pb::SetRenderSettingsRequest, pb::SessionInfo>(server, &S::SetRenderSettings,
                                                                     settings),
                 grpc::StatusCode::RESOURCE_EXHAUSTED, "--max-session-memory");

    pb::AddEmitterRequest emitter;
    emitter.set_session_id(demo.sessionId);
    emitter.mutable_emitter()->set_radius(0.2f);
    emitter.mutable_emitter()->set_max_particles(10000);
    emitter.mutable_emitter()->set_trail_length(1024);
    int added = 0;
    grpc::Status last;
    while (added < 64) {
        last = call<pb::AddEmitterRequest, pb::ToolInfo>(server, &S::AddEmitter, emitter);
        if (!last.ok()) {
            break;
        }
        ++added;
    }
    // About 125 MB each: past 2 GB after 15 or so, long before the 64 tools a session may hold.
    EXPECT_GE(added, 8);
    EXPECT_LT(added, 30);
    expectStatus(last, grpc::StatusCode::RESOURCE_EXHAUSTED, "--max-session-memory");
    EXPECT_NE(last.error_message().find("the new emitter"), std::string::npos);
    EXPECT_LT(server.residentKb(), 1'500'000) << "nothing of the refused size was allocated";
    EXPECT_EQ(sessionInfo(server, demo.sessionId).tools_size(), added);
}

grpc::Status watchStatus(const ServerProcess& server, const pb::WatchRequest& request) {
    grpc::ClientContext c;
    auto reader = server.sessions()->Watch(&c, request);
    pb::Event event;
    EXPECT_FALSE(reader->Read(&event)) << "a stream with a bad subscription sent an event";
    return reader->Finish();
}

// proto3 enums are open: a client may send any number. One the API does not define is refused,
// naming the field and the number, wherever an enum is read.
TEST(RequestValidation, UnknownEnumValuesAreNamed) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, tiny());
    using S = pb::SessionService::Stub;
    const auto invalid = grpc::StatusCode::INVALID_ARGUMENT;

    pb::WatchRequest watch;
    watch.set_session_id(demo.sessionId);
    watch.mutable_frames()->set_encoding(pb::FrameEncoding(17));
    expectStatus(watchStatus(server, watch), invalid, "frames.encoding: unknown value 17");
    watch.mutable_frames()->set_encoding(pb::FRAME_ENCODING_HALF);
    watch.mutable_frames()->set_kind(pb::FrameKind(3));
    expectStatus(watchStatus(server, watch), invalid, "frames.kind: unknown value 3");
    watch.mutable_frames()->set_kind(pb::FRAME_KIND_FALSE_COLOUR);
    watch.mutable_frames()->set_colour_map(pb::ColourMap(-1));
    expectStatus(watchStatus(server, watch), invalid, "frames.colour_map: unknown value -1");
    watch.clear_frames();
    watch.mutable_light_paths()->set_cluster_by(pb::ClusterBy(9));
    expectStatus(watchStatus(server, watch), invalid, "light_paths.cluster_by: unknown value 9");

    pb::AddProbeRequest probe;
    probe.set_session_id(demo.sessionId);
    auto* disc = probe.mutable_probe()->mutable_disc();
    disc->mutable_normal()->set_y(1);
    disc->set_radius(0.1f);
    disc->set_side(pb::DiscSide(4));
    expectStatus(call<pb::AddProbeRequest, pb::ToolInfo>(server, &S::AddProbe, probe), invalid,
                 "probe.disc.side: unknown value 4");
    disc->set_side(pb::DISC_SIDE_BOTH);
    probe.mutable_probe()->mutable_selection()->set_preset(pb::SelectionPreset(42));
    expectStatus(call<pb::AddProbeRequest, pb::ToolInfo>(server, &S::AddProbe, probe), invalid,
                 "probe.selection.preset: unknown value 42");
    probe.mutable_probe()->mutable_selection()->set_preset(pb::SELECTION_PRESET_CAUSTIC);
    pb::ToolInfo tool;
    grpc::ClientContext added;
    ASSERT_TRUE(server.sessions()->AddProbe(&added, probe, &tool).ok());
    EXPECT_EQ(tool.kind(), pb::TOOL_KIND_PROBE);

    pb::QueryLightPathsRequest paths;
    paths.set_session_id(demo.sessionId);
    paths.set_tool_id(tool.tool_id());
    paths.set_cluster_by(pb::ClusterBy(5));
    expectStatus(
        call<pb::QueryLightPathsRequest, pb::LightPaths>(server, &S::QueryLightPaths, paths),
        invalid, "cluster_by: unknown value 5");

    // The named values still work after all that.
    watch.mutable_light_paths()->set_cluster_by(pb::CLUSTER_BY_OBJECT);
    EXPECT_TRUE(watchUntil(server, watch, [](const pb::Event& e) { return e.has_light_paths(); }));
}

TEST(RequestValidation, TokensAreCheckedAndNeverLogged) {
    const auto tokens = std::filesystem::temp_directory_path() / "lightscope-test-tokens";
    std::ofstream(tokens) << "# reviewers\nsecret-token-123\n";
    ServerProcess server({"--token-file=" + tokens.string()});
    auto stub = server.scenes();
    pb::ListScenesResponse list;
    {
        grpc::ClientContext c;
        expectStatus(stub->ListScenes(&c, {}, &list), grpc::StatusCode::UNAUTHENTICATED, "missing");
    }
    {
        grpc::ClientContext c;
        c.AddMetadata("authorization", "Bearer wrong-token-456");
        expectStatus(stub->ListScenes(&c, {}, &list), grpc::StatusCode::UNAUTHENTICATED, "invalid");
    }
    {
        grpc::ClientContext c;
        c.AddMetadata("authorization", "Bearer secret-token-123");
        EXPECT_TRUE(stub->ListScenes(&c, {}, &list).ok());
    }
    EXPECT_EQ(server.output().find("secret-token-123"), std::string::npos);
    EXPECT_EQ(server.output().find("wrong-token-456"), std::string::npos);
    EXPECT_NE(server.output().find("UNAUTHENTICATED"), std::string::npos);
}

} // namespace
} // namespace ls::test
