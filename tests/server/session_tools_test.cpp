// Every viewer of a session sees every tool, whoever added it: GetSession lists each probe,
// volume and emitter with its definition as it was added or last updated, against a real server.
#include "server/session_helpers.h"

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

namespace ls::test {
namespace {

using google::protobuf::util::MessageDifferencer;

const pb::ToolInfo* toolOf(const pb::SessionInfo& info, uint32_t id) {
    for (const pb::ToolInfo& t : info.tools()) {
        if (t.tool_id() == id) {
            return &t;
        }
    }
    return nullptr;
}

TEST(SessionTools, SessionInfoListsEachToolWithItsDefinition) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, pb::RenderSettings{}, /*startPaused=*/true);
    auto stub = server.sessions();

    const uint32_t probe = addSphereProbe(server, demo.sessionId, 0, 0.5f, 0, 0.1f, 16);
    pb::AddVolumeRequest v;
    v.set_session_id(demo.sessionId);
    v.mutable_volume()->mutable_centre()->set_y(1);
    v.mutable_volume()->mutable_half_extent()->set_x(0.5f);
    v.mutable_volume()->mutable_half_extent()->set_y(0.25f);
    v.mutable_volume()->mutable_half_extent()->set_z(0.5f);
    v.mutable_volume()->set_resolution(32);
    v.mutable_volume()->mutable_selection()->set_preset(pb::SELECTION_PRESET_CAUSTIC);
    pb::ToolInfo volume;
    {
        grpc::ClientContext c;
        const grpc::Status s = stub->AddVolume(&c, v, &volume);
        ASSERT_TRUE(s.ok()) << s.error_message();
    }
    pb::AddEmitterRequest e;
    e.set_session_id(demo.sessionId);
    e.mutable_emitter()->mutable_centre()->set_y(1.2f);
    e.mutable_emitter()->set_radius(0.1f);
    e.mutable_emitter()->set_attract(true);
    pb::ToolInfo emitter;
    {
        grpc::ClientContext c;
        const grpc::Status s = stub->AddEmitter(&c, e, &emitter);
        ASSERT_TRUE(s.ok()) << s.error_message();
    }
    // The probe moves: the listing shows where it is now.
    pb::UpdateProbeRequest u;
    u.set_session_id(demo.sessionId);
    u.set_tool_id(probe);
    u.mutable_probe()->mutable_disc()->mutable_centre()->set_y(0.01f);
    u.mutable_probe()->mutable_disc()->mutable_normal()->set_y(1);
    u.mutable_probe()->mutable_disc()->set_radius(0.2f);
    {
        pb::ToolInfo updated;
        grpc::ClientContext c;
        const grpc::Status s = stub->UpdateProbe(&c, u, &updated);
        ASSERT_TRUE(s.ok()) << s.error_message();
    }

    const pb::SessionInfo info = sessionInfo(server, demo.sessionId);
    ASSERT_EQ(info.tools_size(), 3);
    const pb::ToolInfo* p = toolOf(info, probe);
    const pb::ToolInfo* vol = toolOf(info, volume.tool_id());
    const pb::ToolInfo* em = toolOf(info, emitter.tool_id());
    ASSERT_TRUE(p && vol && em);
    ASSERT_EQ(p->definition_case(), pb::ToolInfo::kProbe);
    EXPECT_TRUE(MessageDifferencer::Equals(p->probe(), u.probe())) << p->DebugString();
    ASSERT_EQ(vol->definition_case(), pb::ToolInfo::kVolume);
    EXPECT_TRUE(MessageDifferencer::Equals(vol->volume(), v.volume())) << vol->DebugString();
    ASSERT_EQ(em->definition_case(), pb::ToolInfo::kEmitter);
    EXPECT_TRUE(MessageDifferencer::Equals(em->emitter(), e.emitter())) << em->DebugString();
    EXPECT_EQ(em->kind(), pb::TOOL_KIND_EMITTER);

    // A removed tool leaves the listing with its definition.
    pb::ToolRef ref;
    ref.set_session_id(demo.sessionId);
    ref.set_tool_id(volume.tool_id());
    pb::RemoveToolResponse removed;
    grpc::ClientContext c;
    ASSERT_TRUE(stub->RemoveTool(&c, ref, &removed).ok());
    const pb::SessionInfo after = sessionInfo(server, demo.sessionId);
    EXPECT_EQ(after.tools_size(), 2);
    EXPECT_EQ(toolOf(after, volume.tool_id()), nullptr);
    EXPECT_EQ(server.stop(), 0) << server.output();
}

} // namespace
} // namespace ls::test
