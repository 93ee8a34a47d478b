// Calls by method name with raw bytes (GenericStub) to the services the tests have no stubs for:
// health checking and reflection (each call authorized as by authorize()).
#pragma once

#include <grpcpp/grpcpp.h>
#include <memory>
#include <string>

namespace ls::test {

// A 60 s deadline, and `authorization` as that metadata unless empty.
void authorize(grpc::ClientContext& c, const std::string& authorization);

// grpc.health.v1.Health/Check for the whole server; `response` gets the raw response bytes.
grpc::Status healthCheck(const std::shared_ptr<grpc::Channel>& channel,
                         const std::string& authorization, std::string& response);

// Reflection's list_services; `response` gets the raw bytes of its answer ("" if none came).
grpc::Status listServices(const std::shared_ptr<grpc::Channel>& channel,
                          const std::string& authorization, std::string& response);

} // namespace ls::test
