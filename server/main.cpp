// `lightscope-server`: the render server. See options.h for the flags and server_app.h for what
// runs.
#include "server/options.h"
#include "server/server_app.h"

#include <CLI/CLI.hpp>
#include <csignal>
#include <spdlog/spdlog.h>

int main(int argc, char** argv) {
    // A peer that closes its socket while a response is written must never kill the server:
    // OpenSSL writes to the HTTPS port with plain write(2), so the write reports EPIPE instead.
    std::signal(SIGPIPE, SIG_IGN);
    CLI::App app{"lightscope-server: continuous photon mapping (SPPM) of uploaded glTF scenes, "
                 "inspected over gRPC (lightscope.v1; see proto/)"};
    ls::server::ServerOptions options;
    ls::server::addServerOptions(app, options);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        return ls::server::ServerApp(options).run();
    } catch (const std::exception& e) {
        spdlog::error("{}", e.what());
        return 1;
    }
}
