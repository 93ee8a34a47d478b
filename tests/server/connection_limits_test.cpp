// The gRPC port's connection bounds on a real server: calls beyond --max-streams-per-connection
// wait for a free stream (another connection is not held up), and a connection without calls is
// closed after --connection-idle-timeout.
#include "server/server_process.h"

#include <gtest/gtest.h>
#include <thread>

namespace ls::test {
namespace {

// A channel with a connection of its own (channels with different arguments share none).
std::shared_ptr<grpc::Channel> ownConnection(const ServerProcess& server, int id) {
    grpc::ChannelArguments args;
    args.SetInt("lightscope.test.connection", id);
    return grpc::CreateCustomChannel(server.address(), grpc::InsecureChannelCredentials(), args);
}

grpc::Status listSessions(const std::shared_ptr<grpc::Channel>& channel, int seconds,
                          pb::ListSessionsResponse* out = nullptr) {
    grpc::ClientContext c;
    c.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(seconds));
    pb::ListSessionsResponse ignored;
    return pb::SessionService::NewStub(channel)->ListSessions(&c, {}, out ? out : &ignored);
}

TEST(ServerLimits, CallsBeyondTheStreamLimitWaitForAFreeStream) {
    ServerProcess server({"--demo", "--max-streams-per-connection=1"});
    const auto first = ownConnection(server, 1);
    pb::ListSessionsResponse sessions;
    ASSERT_TRUE(listSessions(first, 60, &sessions).ok());
    ASSERT_EQ(sessions.sessions_size(), 1);

    grpc::ClientContext watching; // holds the connection's one stream
    pb::WatchRequest watch;
    watch.set_session_id(sessions.sessions(0).session_id());
    watch.set_progress(true);
    auto reader = pb::SessionService::NewStub(first)->Watch(&watching, watch);
    pb::Event event;
    ASSERT_TRUE(reader->Read(&event));

    EXPECT_EQ(listSessions(first, 2).error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
    EXPECT_TRUE(listSessions(ownConnection(server, 2), 60).ok());
    watching.TryCancel();
    reader->Finish();
    EXPECT_TRUE(listSessions(first, 60).ok());
}

TEST(ServerLimits, IdleConnectionsAreClosed) {
    ServerProcess server({"--connection-idle-timeout=1"});
    const auto channel = ownConnection(server, 3);
    ASSERT_TRUE(listSessions(channel, 60).ok());
    EXPECT_EQ(channel->GetState(false), GRPC_CHANNEL_READY);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (channel->GetState(false) == GRPC_CHANNEL_READY &&
           std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    EXPECT_EQ(channel->GetState(false), GRPC_CHANNEL_IDLE); // the server sent GOAWAY
    EXPECT_TRUE(listSessions(channel, 60).ok());            // and a new connection serves
}

} // namespace
} // namespace ls::test
