// Scene uploads against a real server: chunked out-of-order parts, resumable progress, content
// addresses, downloads, restarts, and every kind of bad upload with its status.
#include "core/sha256.h"
#include "server/server_process.h"

#include <gtest/gtest.h>

namespace ls::test {
namespace {

grpc::Status beginUpload(pb::SceneService::Stub& stub, const std::string& path, uint64_t size,
                         const std::string& sha, pb::BeginUploadResponse* out) {
    pb::BeginUploadRequest r;
    auto* f = r.add_files();
    f->set_path(path);
    f->set_size(size);
    f->set_sha256(sha);
    grpc::ClientContext c;
    return stub.BeginUpload(&c, r, out);
}

// Sends `bytes` as file 0 of the upload in 1 MiB parts.
void sendAll(pb::SceneService::Stub& stub, const std::string& id, const std::string& bytes) {
    for (size_t o = 0; o < bytes.size(); o += 1 << 20) {
        ASSERT_TRUE(uploadPart(stub, id, o, bytes.substr(o, 1 << 20)).ok());
    }
}

grpc::Status beginFiles(pb::SceneService::Stub& stub, const std::vector<std::string>& paths) {
    pb::BeginUploadRequest r;
    for (const std::string& path : paths) {
        auto* f = r.add_files();
        f->set_path(path);
        f->set_size(1);
        f->set_sha256(std::string(64, 'a'));
    }
    pb::BeginUploadResponse out;
    grpc::ClientContext c;
    return stub.BeginUpload(&c, r, &out);
}

TEST(SceneUpload, ChunkedOutOfOrderUploadStoresTheDemoSceneWithItsNames) {
    ServerProcess server;
    auto stub = server.scenes();
    const std::string glb = demoSceneGlb();
    pb::SceneInfo info;
    const grpc::Status s = upload(*stub, {{"cornell.glb", glb}}, &info);
    ASSERT_TRUE(s.ok()) << s.error_message();
    EXPECT_EQ(info.scene_id().size(), 64u);
    EXPECT_EQ(info.triangles(), 16166u);
    EXPECT_EQ(info.objects_size(), 8);
    ASSERT_EQ(info.lights_size(), 1);
    EXPECT_EQ(info.lights(0).name(), "area_light");
    EXPECT_EQ(info.lights(0).type(), pb::LIGHT_TYPE_EMISSIVE);
    // pi x 17 cd/m^2 x 0.25 m^2 = 13.35 lm, i.e. 13.35 / 683 W
    EXPECT_NEAR(info.lights(0).power_watts() * 683.0, 13.35, 0.01);
    EXPECT_EQ(info.cameras_size(), 1);
    EXPECT_NEAR(info.bounds_max().y(), 2.0f, 1e-5f);

    // The same bytes again: the same content address, one stored scene.
    pb::SceneInfo again;
    ASSERT_TRUE(upload(*stub, {{"cornell.glb", glb}}, &again).ok());
    EXPECT_EQ(again.scene_id(), info.scene_id());
    pb::ListScenesResponse list;
    grpc::ClientContext c;
    ASSERT_TRUE(stub->ListScenes(&c, {}, &list).ok());
    EXPECT_EQ(list.scenes_size(), 1);

    // Download returns the uploaded bytes.
    pb::DownloadSceneRequest d;
    d.set_scene_id(info.scene_id());
    grpc::ClientContext dc;
    auto reader = stub->DownloadScene(&dc, d);
    pb::FileChunk chunk;
    std::string downloaded;
    while (reader->Read(&chunk)) {
        EXPECT_EQ(chunk.offset(), downloaded.size());
        downloaded += chunk.data();
    }
    EXPECT_TRUE(reader->Finish().ok());
    EXPECT_EQ(downloaded, glb);
}

TEST(SceneUpload, ProgressListsReceivedRangesSoAnUploadCanResume) {
    ServerProcess server;
    auto stub = server.scenes();
    const std::string glb = demoSceneGlb();
    pb::BeginUploadResponse begun;
    ASSERT_TRUE(beginUpload(*stub, "cornell.glb", glb.size(), sha256Hex(glb), &begun).ok());
    const size_t half = glb.size() / 2;
    ASSERT_TRUE(uploadPart(*stub, begun.upload_id(), half, glb.substr(half, 1000)).ok());
    ASSERT_TRUE(uploadPart(*stub, begun.upload_id(), 0, glb.substr(0, 1000)).ok());
    pb::GetUploadRequest g;
    g.set_upload_id(begun.upload_id());
    pb::UploadStatus status;
    grpc::ClientContext c;
    ASSERT_TRUE(stub->GetUpload(&c, g, &status).ok());
    ASSERT_EQ(status.files(0).received_ranges_size(), 4);
    EXPECT_EQ(status.files(0).received_ranges(0), 0u);
    EXPECT_EQ(status.files(0).received_ranges(1), 1000u);
    EXPECT_EQ(status.files(0).received_ranges(2), half);
    EXPECT_EQ(status.files(0).received_ranges(3), half + 1000);
    // Committing now: incomplete. The upload stays, as the message says, and can be resumed.
    pb::SceneInfo info;
    const grpc::Status incomplete = commitUpload(*stub, begun.upload_id(), &info);
    EXPECT_EQ(incomplete.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
    EXPECT_NE(incomplete.error_message().find("GetUpload"), std::string::npos);
    EXPECT_EQ(commitUpload(*stub, begun.upload_id(), &info).error_code(),
              grpc::StatusCode::FAILED_PRECONDITION);
    EXPECT_TRUE(getUpload(*stub, begun.upload_id()).ok());
    sendAll(*stub, begun.upload_id(), glb);
    const grpc::Status done = commitUpload(*stub, begun.upload_id(), &info);
    ASSERT_TRUE(done.ok()) << done.error_message();
    EXPECT_EQ(info.triangles(), 16166u);
    // Stored: now the upload is gone.
    EXPECT_EQ(getUpload(*stub, begun.upload_id()).error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_EQ(commitUpload(*stub, begun.upload_id(), &info).error_code(),
              grpc::StatusCode::NOT_FOUND);
}

TEST(SceneUpload, ACorruptPartCanBeSentAgainAfterDataLoss) {
    ServerProcess server;
    auto stub = server.scenes();
    const std::string glb = demoSceneGlb();
    std::string corrupt = glb;
    corrupt[corrupt.size() / 2] ^= 0x5a;
    pb::BeginUploadResponse begun;
    ASSERT_TRUE(beginUpload(*stub, "cornell.glb", glb.size(), sha256Hex(glb), &begun).ok());
    sendAll(*stub, begun.upload_id(), corrupt);
    pb::SceneInfo info;
    EXPECT_EQ(commitUpload(*stub, begun.upload_id(), &info).error_code(),
              grpc::StatusCode::DATA_LOSS);
    EXPECT_TRUE(getUpload(*stub, begun.upload_id()).ok());
    sendAll(*stub, begun.upload_id(), glb);
    const grpc::Status s = commitUpload(*stub, begun.upload_id(), &info);
    EXPECT_TRUE(s.ok()) << s.error_message();
}

TEST(SceneUpload, AnUploadOverALimitStaysForGetUpload) {
    ServerProcess server({"--max-triangles=100"});
    auto stub = server.scenes();
    const std::string glb = demoSceneGlb();
    pb::BeginUploadResponse begun;
    ASSERT_TRUE(beginUpload(*stub, "cornell.glb", glb.size(), sha256Hex(glb), &begun).ok());
    sendAll(*stub, begun.upload_id(), glb);
    pb::SceneInfo info;
    const grpc::Status s = commitUpload(*stub, begun.upload_id(), &info);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
    EXPECT_NE(s.error_message().find("--max-triangles = 100"), std::string::npos)
        << s.error_message();
    EXPECT_TRUE(getUpload(*stub, begun.upload_id()).ok());
}

TEST(SceneUpload, BadUploadsGetTheirStatusAndTheServerKeepsServing) {
    ServerProcess server({"--max-upload-bytes=2000000"});
    auto stub = server.scenes();
    const std::string glb = demoSceneGlb();
    pb::BeginUploadResponse begun;

    // Wrong checksum: DATA_LOSS at commit.
    ASSERT_TRUE(beginUpload(*stub, "a.glb", glb.size(), std::string(64, 'a'), &begun).ok());
    for (size_t o = 0; o < glb.size(); o += 1 << 20) {
        ASSERT_TRUE(uploadPart(*stub, begun.upload_id(), o, glb.substr(o, 1 << 20)).ok());
    }
    pb::SceneInfo info;
    EXPECT_EQ(commitUpload(*stub, begun.upload_id(), &info).error_code(),
              grpc::StatusCode::DATA_LOSS);

    // Malformed glTF: INVALID_ARGUMENT with the loader's message.
    const std::string junk = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
      "nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":7}}]}]})";
    pb::SceneInfo bad;
    const grpc::Status malformed = upload(*stub, {{"bad.gltf", junk}}, &bad);
    EXPECT_EQ(malformed.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_NE(malformed.error_message().find("bad.gltf"), std::string::npos)
        << malformed.error_message();
    EXPECT_EQ(malformed.error_message().find(server.dataDir().string()), std::string::npos)
        << malformed.error_message();

    // Oversize: RESOURCE_EXHAUSTED naming the limit.
    const grpc::Status big = beginUpload(*stub, "big.glb", 3000000, std::string(64, 'a'), &begun);
    EXPECT_EQ(big.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
    EXPECT_NE(big.error_message().find("--max-upload-bytes = 2000000"), std::string::npos)
        << big.error_message();

    // A part outside the file, a path leaving the upload, an unknown upload id.
    ASSERT_TRUE(beginUpload(*stub, "b.glb", 10, std::string(64, 'a'), &begun).ok());
    EXPECT_EQ(uploadPart(*stub, begun.upload_id(), 8, "abcd").error_code(),
              grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_EQ(
        beginUpload(*stub, "../../etc/passwd.glb", 10, std::string(64, 'a'), &begun).error_code(),
        grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_EQ(uploadPart(*stub, "no-such-upload", 0, "x").error_code(),
              grpc::StatusCode::NOT_FOUND);

    // A file and a folder of the same name, either way round, or an empty path component: the
    // paths are refused by name, and no message names a path on the server.
    for (const std::vector<std::string>& paths : {std::vector<std::string>{"x.glb", "a", "a/b"},
                                                  {"x.glb", "a/b", "a"},
                                                  {"x.glb", "a//b"},
                                                  {"x.glb", "a/"}}) {
        const grpc::Status clash = beginFiles(*stub, paths);
        EXPECT_EQ(clash.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << clash.error_message();
        EXPECT_NE(clash.error_message().find("].path"), std::string::npos) << clash.error_message();
        EXPECT_EQ(clash.error_message().find(server.dataDir().string()), std::string::npos)
            << clash.error_message();
    }

    // Still serving: a good upload goes through.
    EXPECT_TRUE(upload(*stub, {{"cornell.glb", glb}}, &info).ok());
    EXPECT_TRUE(server.running());
}

TEST(SceneUpload, GltfWithExternalBufferUploadsAsSeveralFiles) {
    ServerProcess server;
    auto stub = server.scenes();
    // One triangle with its buffer in a separate file.
    std::string bin(3 * 12, '\0');
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::memcpy(bin.data(), positions, sizeof positions);
    const std::string gltf = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
      "nodes":[{"mesh":0,"name":"tri"}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",
        "min":[0,0,0],"max":[1,1,0]}],
      "bufferViews":[{"buffer":0,"byteLength":36}],
      "buffers":[{"uri":"data/tri.bin","byteLength":36}]})";
    pb::SceneInfo info;
    const grpc::Status s = upload(*stub, {{"tri.gltf", gltf}, {"data/tri.bin", bin}}, &info);
    ASSERT_TRUE(s.ok()) << s.error_message();
    EXPECT_EQ(info.triangles(), 1u);
    ASSERT_EQ(info.objects_size(), 1);
    EXPECT_EQ(info.objects(0).name(), "tri");
    // Without its buffer the same scene is refused with the loader's message.
    const grpc::Status missing = upload(*stub, {{"tri.gltf", gltf}}, &info);
    EXPECT_EQ(missing.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

TEST(SceneUpload, ScenesUploadedBeforeARestartAreListedAfterIt) {
    std::filesystem::path data;
    std::string id;
    {
        ServerProcess first;
        data = first.dataDir();
        pb::SceneInfo info;
        ASSERT_TRUE(upload(*first.scenes(), {{"cornell.glb", demoSceneGlb()}}, &info).ok());
        id = info.scene_id();
        EXPECT_EQ(first.stop(), 0);
    }
    ServerProcess second({}, data);
    pb::GetSceneRequest g;
    g.set_scene_id(id);
    pb::SceneInfo info;
    grpc::ClientContext c;
    const grpc::Status s = second.scenes()->GetScene(&c, g, &info);
    ASSERT_TRUE(s.ok()) << s.error_message();
    EXPECT_EQ(info.triangles(), 16166u);
    EXPECT_EQ(info.name(), "cornell.glb");
}

} // namespace
} // namespace ls::test
