// The scene store's quotas and memory against a real server: each quota refuses with
// RESOURCE_EXHAUSTED naming its flag and loses nothing stored, an abandoned upload expires while
// an active one stays, deleted scenes leave the disk, and a store of many scenes starts without
// parsing them (small RSS), parsing one only when a session opens on it.
#include "core/sha256.h"
#include "server/server_process.h"

#include <chrono>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <thread>

namespace ls::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::vector<pb::SceneInfo> listScenes(pb::SceneService::Stub& stub) {
    pb::ListScenesResponse out;
    grpc::ClientContext c;
    EXPECT_TRUE(stub.ListScenes(&c, {}, &out).ok());
    return {out.scenes().begin(), out.scenes().end()};
}

void expectRefusedBy(const grpc::Status& s, const std::string& flag) {
    EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
    EXPECT_NE(s.error_message().find(flag), std::string::npos) << s.error_message();
}

size_t entries(const fs::path& folder) {
    std::error_code ignored;
    return size_t(std::distance(fs::directory_iterator(folder, ignored), {}));
}

TEST(SceneStoreLimits, EachQuotaRefusesWithItsFlagAndKeepsWhatIsStored) {
    const std::string glb = demoSceneGlb();
    ServerProcess server({"--max-store-bytes=" + std::to_string(glb.size() + glb.size() / 2),
                          "--max-open-uploads=2", "--max-upload-files=3"});
    auto stub = server.scenes();
    pb::SceneInfo stored;
    ASSERT_TRUE(upload(*stub, {{"cornell.glb", glb}}, &stored).ok());

    // The same scene with one more file would take the store past its bytes.
    expectRefusedBy(beginUpload(*stub, {{"cornell.glb", glb}, {"note.txt", "x"}}),
                    "--max-store-bytes = " + std::to_string(glb.size() + glb.size() / 2));
    expectRefusedBy(beginUpload(*stub, {{"a.glb", "1"}, {"b", "2"}, {"c", "3"}, {"d", "4"}}),
                    "--max-upload-files = 3");
    std::string first, second;
    ASSERT_TRUE(beginUpload(*stub, {{"a.glb", "1"}}, &first).ok());
    ASSERT_TRUE(beginUpload(*stub, {{"b.glb", "2"}}, &second).ok());
    expectRefusedBy(beginUpload(*stub, {{"c.glb", "3"}}), "--max-open-uploads = 2");

    // Nothing was lost: both open uploads and the stored scene are still there.
    EXPECT_TRUE(getUpload(*stub, first).ok());
    EXPECT_TRUE(getUpload(*stub, second).ok());
    const auto scenes = listScenes(*stub);
    ASSERT_EQ(scenes.size(), 1u);
    EXPECT_EQ(scenes[0].scene_id(), stored.scene_id());
    EXPECT_EQ(scenes[0].triangles(), 16166u);

    // Deleting the scene frees its bytes, on disk too (emptied off the caller's thread).
    pb::DeleteSceneRequest d;
    d.set_scene_id(stored.scene_id());
    pb::DeleteSceneResponse deleted;
    grpc::ClientContext dc;
    ASSERT_TRUE(stub->DeleteScene(&dc, d, &deleted).ok());
    EXPECT_FALSE(fs::exists(server.dataDir() / "scenes" / stored.scene_id()));
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (entries(server.dataDir() / "trash") > 0 && Clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    EXPECT_EQ(entries(server.dataDir() / "trash"), 0u);
    EXPECT_TRUE(getUpload(*stub, first).ok());
    EXPECT_EQ(beginUpload(*stub, {{"cornell.glb", glb}, {"note.txt", "x"}}).error_code(),
              grpc::StatusCode::RESOURCE_EXHAUSTED); // still two uploads open
}

TEST(SceneStoreLimits, AnAbandonedUploadExpiresWhileAnActiveOneStays) {
    ServerProcess server({"--upload-expiry=3"});
    auto stub = server.scenes();
    const std::string glb = demoSceneGlb();
    std::string abandoned, active;
    ASSERT_TRUE(beginUpload(*stub, {{"abandoned.glb", glb}}, &abandoned).ok());
    ASSERT_TRUE(beginUpload(*stub, {{"cornell.glb", glb}}, &active).ok());
    ASSERT_TRUE(fs::exists(server.dataDir() / "uploads" / abandoned));
    const auto start = Clock::now();
    // The active upload gets a part every 250 ms (the same one again: it never completes).
    while (getUpload(*stub, abandoned).ok() && Clock::now() - start < std::chrono::seconds(60)) {
        ASSERT_TRUE(uploadPart(*stub, active, 0, glb.substr(0, 1000)).ok());
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    EXPECT_EQ(getUpload(*stub, abandoned).error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_GE(Clock::now() - start, std::chrono::seconds(3));
    EXPECT_FALSE(fs::exists(server.dataDir() / "uploads" / abandoned));
    ASSERT_TRUE(getUpload(*stub, active).ok());
    ASSERT_TRUE(uploadPart(*stub, active, 0, glb).ok());
    const grpc::Status committed = commitUpload(*stub, active, nullptr);
    EXPECT_TRUE(committed.ok()) << committed.error_message();
}

// Copies of one stored scene under other ids (hard links: no disk); one without its summary, as a
// store from before summaries has.
void cloneStoredScene(const fs::path& dataDir, const std::string& id, int copies) {
    const fs::path original = dataDir / "scenes" / id;
    std::ifstream in(original / "scene.json");
    nlohmann::json meta = nlohmann::json::parse(in);
    for (int i = 0; i < copies; ++i) {
        const std::string copyId = sha256Hex("copy " + std::to_string(i));
        const fs::path copy = dataDir / "scenes" / copyId;
        fs::create_directories(copy / "files");
        fs::create_hard_link(original / "files" / "cornell.glb", copy / "files" / "cornell.glb");
        if (i > 0) {
            fs::copy_file(original / "summary.binpb", copy / "summary.binpb");
        }
        meta["id"] = copyId;
        std::ofstream(copy / "scene.json") << meta.dump();
    }
}

TEST(SceneStoreLimits, AStoreOfManySceneStartsWithoutParsingThem) {
    constexpr int kCopies = 400;
    fs::path data;
    std::string id;
    long oneSceneKb = 0;
    {
        ServerProcess first;
        data = first.dataDir();
        pb::SceneInfo info;
        ASSERT_TRUE(upload(*first.scenes(), {{"cornell.glb", demoSceneGlb()}}, &info).ok());
        id = info.scene_id();
        ASSERT_EQ(first.stop(), 0);
        ServerProcess again({}, data); // one stored scene, not parsed yet
        oneSceneKb = again.residentKb();
        ASSERT_EQ(again.stop(), 0);
    }
    cloneStoredScene(data, id, kCopies);
    const auto start = Clock::now();
    ServerProcess server({"--scene-cache=2"}, data);
    const double startSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    // Parsing every copy would take each one's geometry (several MB for the demo scene) into
    // memory; the store holds only their metadata.
    const long manyScenesKb = server.residentKb();
    EXPECT_LT(manyScenesKb, oneSceneKb + 64 * 1024) << "one scene: " << oneSceneKb << " kB";
    EXPECT_LT(startSeconds, 30.0);

    auto stub = server.scenes();
    const auto scenes = listScenes(*stub);
    ASSERT_EQ(scenes.size(), size_t(kCopies + 1));
    for (const auto& s : scenes) { // the summaries, and one scene parsed for its own
        EXPECT_EQ(s.triangles(), 16166u) << s.scene_id();
        ASSERT_EQ(s.lights_size(), 1);
        EXPECT_NEAR(s.lights(0).power_watts() * 683.0, 13.35, 0.01);
    }
    // Sessions open on copies the store never parsed, one after another past the cache's size.
    auto sessions = server.sessions();
    for (int i = 0; i < 4; ++i) {
        pb::CreateSessionRequest r;
        r.set_scene_id(sha256Hex("copy " + std::to_string(i * 97)));
        r.set_start_paused(true);
        pb::SessionInfo info;
        grpc::ClientContext c;
        const grpc::Status s = sessions->CreateSession(&c, r, &info);
        ASSERT_TRUE(s.ok()) << s.error_message();
        pb::SessionRef ref;
        ref.set_session_id(info.session_id());
        grpc::ClientContext cc;
        ASSERT_TRUE(sessions->CloseSession(&cc, ref, &info).ok());
    }
    EXPECT_LT(server.residentKb(), manyScenesKb + 256 * 1024);
}

} // namespace
} // namespace ls::test
