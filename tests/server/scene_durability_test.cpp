// What a crash can leave in the data directory, repaired at the next start of a real server: a
// scene folder with a cut-short scene.json is removed, one whose files no longer load is replaced
// by the next upload of the same files; either way that upload succeeds and survives a restart.
#include "server/server_process.h"

#include <fstream>
#include <gtest/gtest.h>

namespace ls::test {
namespace {

namespace fs = std::filesystem;

// Stores the demo scene in a fresh data directory; returns its id.
std::string storeDemo(const fs::path& dataDir) {
    ServerProcess server({}, dataDir);
    pb::SceneInfo info;
    const grpc::Status s = upload(*server.scenes(), {{"demo.glb", demoSceneGlb()}}, &info);
    EXPECT_TRUE(s.ok()) << s.error_message();
    EXPECT_EQ(server.stop(), 0);
    return info.scene_id();
}

void cutInHalf(const fs::path& file) {
    ASSERT_TRUE(fs::exists(file)) << file;
    fs::resize_file(file, fs::file_size(file) / 2);
}

int storedScenes(const ServerProcess& server) {
    grpc::ClientContext c;
    pb::ListScenesResponse list;
    EXPECT_TRUE(server.scenes()->ListScenes(&c, {}, &list).ok());
    return list.scenes_size();
}

// After the damage: the server starts, the same upload succeeds, and a restart keeps it.
void expectRepaired(const fs::path& dataDir, const std::string& id, const std::string& logged) {
    {
        ServerProcess server({}, dataDir);
        EXPECT_NE(server.output().find(logged), std::string::npos) << server.output();
        EXPECT_EQ(storedScenes(server), 0);
        pb::SceneInfo info;
        const grpc::Status s = upload(*server.scenes(), {{"demo.glb", demoSceneGlb()}}, &info);
        ASSERT_TRUE(s.ok()) << s.error_message();
        EXPECT_EQ(info.scene_id(), id);
        EXPECT_EQ(server.stop(), 0);
    }
    ServerProcess restarted({}, dataDir);
    EXPECT_EQ(storedScenes(restarted), 1);
    EXPECT_EQ(restarted.output().find("skipping"), std::string::npos) << restarted.output();
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() /
                         ("lightscope-durability-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    return dir;
}

TEST(UploadDurability, CutShortSceneJsonIsRepaired) {
    const fs::path dataDir = scratch("json");
    const std::string id = storeDemo(dataDir);
    cutInHalf(dataDir / "scenes" / id / "scene.json");
    expectRepaired(dataDir, id, "removing half-written scene folder");
}

TEST(UploadDurability, SceneWhoseFilesNoLongerLoadIsReplacedByTheNextUpload) {
    const fs::path dataDir = scratch("files");
    const std::string id = storeDemo(dataDir);
    cutInHalf(dataDir / "scenes" / id / "files" / "demo.glb");
    expectRepaired(dataDir, id, "skipping stored scene");
}

} // namespace
} // namespace ls::test
