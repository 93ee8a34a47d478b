// A server-streaming reactor that ends at once with an error status: how a stream call answers
// a refused call or a bad request.
#pragma once

#include <grpcpp/support/server_callback.h>

namespace ls::server {

template <class Message> class FailedStream final : public grpc::ServerWriteReactor<Message> {
public:
    explicit FailedStream(const grpc::Status& status) { this->Finish(status); }
    void OnDone() override { delete this; }
};

} // namespace ls::server
