// The authenticating interceptor and its verdicts; see auth_interceptor.h.
#include "server/auth_interceptor.h"

#include <grpc/grpc.h>

namespace ls::server {

namespace hooks = grpc::experimental;

class AdmissionInterceptor final : public hooks::Interceptor {
public:
    AdmissionInterceptor(CallAdmissions& admissions, hooks::ServerRpcInfo* info)
        : admissions_(admissions), info_(info) {}
    ~AdmissionInterceptor() override { admissions_.forget(this, *info_->server_context()); }

    void Intercept(hooks::InterceptorBatchMethods* methods) override {
        if (methods->QueryInterceptionHookPoint(
                hooks::InterceptionHookPoints::POST_RECV_INITIAL_METADATA)) {
            admissions_.decide(this, *info_->server_context(), info_->method(),
                               *methods->GetRecvInitialMetadata());
        }
        methods->Proceed();
    }

private:
    CallAdmissions& admissions_;
    hooks::ServerRpcInfo* info_;
};

namespace {

class AdmissionFactory final : public hooks::ServerInterceptorFactoryInterface {
public:
    explicit AdmissionFactory(CallAdmissions& admissions) : admissions_(admissions) {}
    hooks::Interceptor* CreateServerInterceptor(hooks::ServerRpcInfo* info) override {
        return new AdmissionInterceptor(admissions_, info);
    }

private:
    CallAdmissions& admissions_;
};

} // namespace

std::unique_ptr<hooks::ServerInterceptorFactoryInterface> CallAdmissions::interceptorFactory() {
    return std::make_unique<AdmissionFactory>(*this);
}

void CallAdmissions::decide(const void* owner, grpc::ServerContextBase& context,
                            std::string_view method, const TokenAuth::Metadata& metadata) {
    const grpc::Status status = auth_.check(method, metadata);
    {
        std::lock_guard lock(mutex_);
        verdicts_.insert_or_assign(&context, Verdict{owner, status});
    }
    if (!status.ok()) {
        grpc_call_cancel_with_status(context.c_call(), GRPC_STATUS_UNAUTHENTICATED,
                                     status.error_message().c_str(), nullptr);
    }
}

void CallAdmissions::forget(const void* owner, const grpc::ServerContextBase& context) {
    std::lock_guard lock(mutex_);
    const auto it = verdicts_.find(&context);
    if (it != verdicts_.end() && it->second.owner == owner) {
        verdicts_.erase(it);
    }
}

grpc::Status CallAdmissions::verdict(const grpc::ServerContextBase& context) const {
    std::lock_guard lock(mutex_);
    const auto it = verdicts_.find(&context);
    if (it == verdicts_.end()) {
        return {grpc::StatusCode::UNAUTHENTICATED, "the call was not authenticated"};
    }
    return it->second.status;
}

} // namespace ls::server
