// Calls by method name; see generic_calls.h.
#include "server/generic_calls.h"

#include <grpcpp/generic/generic_stub.h>

namespace ls::test {

namespace {

grpc::ByteBuffer bytes(std::string_view s) {
    grpc::Slice slice(s.data(), s.size());
    return grpc::ByteBuffer(&slice, 1);
}

std::string text(const grpc::ByteBuffer& buffer) {
    std::vector<grpc::Slice> slices;
    std::string out;
    if (buffer.Dump(&slices).ok()) {
        for (const auto& s : slices) {
            out.append(reinterpret_cast<const char*>(s.begin()), s.size());
        }
    }
    return out;
}

// Waits for the next completion; returns its `ok`.
bool next(grpc::CompletionQueue& cq) {
    void* tag = nullptr;
    bool ok = false;
    const auto got =
        cq.AsyncNext(&tag, &ok, std::chrono::system_clock::now() + std::chrono::seconds(60));
    return got == grpc::CompletionQueue::GOT_EVENT && ok;
}

} // namespace

void authorize(grpc::ClientContext& c, const std::string& authorization) {
    c.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    if (!authorization.empty()) {
        c.AddMetadata("authorization", authorization);
    }
}

grpc::Status healthCheck(const std::shared_ptr<grpc::Channel>& channel,
                         const std::string& authorization, std::string& response) {
    grpc::GenericStub stub(channel);
    grpc::ClientContext c;
    authorize(c, authorization);
    grpc::CompletionQueue cq;
    auto call = stub.PrepareUnaryCall(&c, "/grpc.health.v1.Health/Check", bytes(""), &cq);
    call->StartCall();
    grpc::ByteBuffer out;
    grpc::Status status;
    call->Finish(&out, &status, nullptr);
    next(cq);
    response = text(out);
    return status;
}

grpc::Status listServices(const std::shared_ptr<grpc::Channel>& channel,
                          const std::string& authorization, std::string& response) {
    grpc::GenericStub stub(channel);
    grpc::ClientContext c;
    authorize(c, authorization);
    grpc::CompletionQueue cq;
    auto call =
        stub.PrepareCall(&c, "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", &cq);
    call->StartCall(nullptr);
    next(cq);
    call->Write(bytes(std::string_view("\x3a\x00", 2)), nullptr); // list_services: ""
    next(cq);
    call->WritesDone(nullptr);
    next(cq);
    grpc::ByteBuffer out;
    call->Read(&out, nullptr);
    response = next(cq) ? text(out) : "";
    grpc::Status status;
    call->Finish(&status, nullptr);
    next(cq);
    return status;
}

} // namespace ls::test
