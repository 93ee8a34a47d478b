// Authentication on a real token-protected server, decided for every call by one interceptor:
// health checking is open, reflection and every lightscope method need the token, the Bearer
// scheme is matched case-insensitively, and a refused call runs no handler.
#include "server/generic_calls.h"
#include "server/server_process.h"

#include <fstream>
#include <gtest/gtest.h>

namespace ls::test {
namespace {

constexpr const char* kToken = "auth-test-token-0123456789";

std::vector<std::string> tokenFlags() {
    const auto path = std::filesystem::temp_directory_path() /
                      ("lightscope-auth-test-tokens-" + std::to_string(::getpid()));
    std::ofstream(path) << "# test\n" << kToken << "\n";
    return {"--token-file=" + path.string()};
}

grpc::Status listScenes(const ServerProcess& server, const std::string& authorization) {
    grpc::ClientContext c;
    authorize(c, authorization);
    pb::ListScenesResponse list;
    return server.scenes()->ListScenes(&c, {}, &list);
}

TEST(Auth, HealthIsOpenAndReflectionNeedsTheToken) {
    ServerProcess server(tokenFlags());
    std::string response;
    EXPECT_TRUE(healthCheck(server.channel(), "", response).ok());
    EXPECT_EQ(response, std::string("\x08\x01", 2)); // SERVING

    const grpc::Status refused = listServices(server.channel(), "", response);
    EXPECT_EQ(refused.error_code(), grpc::StatusCode::UNAUTHENTICATED) << refused.error_message();
    EXPECT_EQ(response, "");
    EXPECT_EQ(listServices(server.channel(), "Bearer wrong", response).error_code(),
              grpc::StatusCode::UNAUTHENTICATED);
    EXPECT_EQ(response, "");

    EXPECT_TRUE(listServices(server.channel(), std::string("Bearer ") + kToken, response).ok());
    EXPECT_NE(response.find("lightscope.v1.SceneService"), std::string::npos);
}

TEST(Auth, BearerSchemeIsCaseInsensitiveAndTheTokenMustMatchWhole) {
    ServerProcess server(tokenFlags());
    const std::string token = kToken;
    for (const std::string scheme : {"Bearer ", "bearer ", "BEARER ", "bEaReR  "}) {
        EXPECT_TRUE(listScenes(server, scheme + token).ok()) << scheme;
    }
    for (const std::string& bad : {token, "Basic " + token, std::string("Bearer"),
                                   "Bearer " + token.substr(0, token.size() - 1),
                                   "Bearer " + token + "x", "Bearer x" + token, "Bearer" + token}) {
        const grpc::Status s = listScenes(server, bad);
        EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED) << bad;
        EXPECT_EQ(s.error_message(), "invalid bearer token") << bad;
    }
    EXPECT_EQ(server.output().find(token), std::string::npos);
}

TEST(Auth, RefusedCallsRunNoHandler) {
    ServerProcess server(tokenFlags());
    const std::string authorization = std::string("Bearer ") + kToken;
    auto stub = server.scenes();
    pb::SceneInfo scene;
    {
        // upload() sends no token: refused at its first call.
        const grpc::Status s = upload(*stub, {{"demo.glb", demoSceneGlb()}}, &scene);
        EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED) << s.error_message();
    }
    pb::BeginUploadRequest begin;
    auto* file = begin.add_files();
    file->set_path("a.glb");
    file->set_size(4);
    file->set_sha256(std::string(64, '0'));
    pb::BeginUploadResponse started;
    grpc::ClientContext c1;
    authorize(c1, authorization);
    ASSERT_TRUE(stub->BeginUpload(&c1, begin, &started).ok());

    // Without the token nothing happens to the upload: no part stored, no commit, no delete.
    pb::UploadPartRequest part;
    part.set_upload_id(started.upload_id());
    part.set_data("glTF");
    pb::UploadPartResponse partDone;
    grpc::ClientContext c2;
    authorize(c2, "");
    EXPECT_EQ(stub->UploadPart(&c2, part, &partDone).error_code(),
              grpc::StatusCode::UNAUTHENTICATED);
    pb::GetUploadRequest get;
    get.set_upload_id(started.upload_id());
    pb::UploadStatus progress;
    grpc::ClientContext c3;
    authorize(c3, authorization);
    ASSERT_TRUE(stub->GetUpload(&c3, get, &progress).ok());
    ASSERT_EQ(progress.files_size(), 1);
    EXPECT_EQ(progress.files(0).received_ranges_size(), 0);

    grpc::ClientContext c4;
    authorize(c4, "");
    pb::WatchRequest watch;
    watch.set_session_id("any");
    auto reader = server.sessions()->Watch(&c4, watch);
    pb::Event event;
    EXPECT_FALSE(reader->Read(&event));
    EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::UNAUTHENTICATED);
    EXPECT_NE(server.output().find("method=UploadPart status=UNAUTHENTICATED"), std::string::npos);
}

} // namespace
} // namespace ls::test
