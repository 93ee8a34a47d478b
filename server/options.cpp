// Server options; see options.h.
#include "server/options.h"

#include "device/device_spec.h"

#include <CLI/CLI.hpp>
#include <stdexcept>

namespace ls::server {

void addServerOptions(CLI::App& app, ServerOptions& o) {
    app.add_option("--listen", o.listen, "gRPC address host:port")->capture_default_str();
    app.add_option("--http", o.http,
                   "HTTP address host:port for /metrics (Prometheus), /healthz, the gRPC-Web "
                   "bridge and the page; '' = off")
        ->capture_default_str();
    app.add_option("--web-root", o.webRoot,
                   "Folder of the built web page (web/dist) served on --http; '' = no page");
    app.add_option("--cors-origin", o.corsOrigin,
                   "Origin (scheme://host:port) allowed to call gRPC-Web from another site; "
                   "'*' = any; '' = the page's own origin only")
        ->capture_default_str();
    app.add_option("--http-threads", o.httpThreads,
                   "HTTP connections served at once (each open gRPC-Web stream holds one)")
        ->capture_default_str()
        ->check(CLI::Range(4u, 4096u));
    app.add_option("--http-request-timeout", o.httpRequestSeconds,
                   "Seconds in which a whole HTTP request (line, headers, body) must arrive")
        ->capture_default_str()
        ->check(CLI::Range(0.1, 3600.0));
    app.add_option("--data-dir", o.dataDir,
                   "Folder for uploaded scenes (content-addressed; kept across restarts)")
        ->capture_default_str();
    app.add_option("--token-file", o.tokenFile,
                   "File of bearer tokens, one per line ('#' starts a comment); clients send "
                   "'authorization: Bearer TOKEN'");
    app.add_option("--tls-cert", o.tlsCert,
                   "TLS certificate chain (PEM) of both ports: gRPC (--listen) and HTTP (--http)");
    app.add_option("--tls-key", o.tlsKey, "TLS private key (PEM) of --tls-cert");
    app.add_option("--tls-client-ca", o.tlsClientCa,
                   "CA certificates (PEM): require and verify client certificates that chain to "
                   "them on both ports (mutual TLS; needs --tls-cert/--tls-key)");
    app.add_flag("--insecure", o.insecure,
                 "Allow bearer tokens over plaintext on a non-loopback --listen or --http address");
    app.add_option("--threads", o.threads, "Render threads shared by all sessions; 0 = all cores")
        ->capture_default_str();
    app.add_option("--call-threads", o.callThreads,
                   "Threads for heavy calls (parsing, hashing, accelerator builds); 0 = half the "
                   "cores, at least 2")
        ->capture_default_str()
        ->check(CLI::Range(0u, 256u));
    app.add_option("--devices", o.devices,
                   "Render devices: cpu (Embree), gpu (every OpenCL GPU), all (every OpenCL "
                   "device) or opencl:N[,N...]; OpenCL falls back to Embree when it cannot run")
        ->capture_default_str()
        ->check(CLI::Validator(deviceSpecError, "DEVICES"));
    app.add_option("--session-idle-timeout", o.sessionIdleSeconds,
                   "Seconds after which a session with no watchers and no calls is closed")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_flag("--demo", o.demo,
                 "Store the built-in demo scene and open a rendering session on it at start");
    Limits& l = o.limits;
    app.add_option("--max-upload-bytes", l.maxUploadBytes, "Largest upload (bytes, all files)")
        ->capture_default_str();
    app.add_option("--max-upload-files", l.maxUploadFiles, "Files per upload")
        ->capture_default_str()
        ->check(CLI::Range(1u, 1000000u));
    app.add_option("--max-open-uploads", l.maxOpenUploads, "Uploads in progress at once")
        ->capture_default_str()
        ->check(CLI::Range(1u, 1000000u));
    app.add_option("--upload-expiry", l.uploadExpirySeconds,
                   "Seconds after which an upload that received no part is discarded")
        ->capture_default_str()
        ->check(CLI::Range(0.5, 1e7));
    app.add_option("--max-store-bytes", l.maxStoreBytes,
                   "Bytes of stored scenes and open uploads together; uploads past it are refused")
        ->capture_default_str();
    app.add_option("--scene-cache", l.sceneCache,
                   "Parsed scenes kept in memory (least recently used go first; others are read "
                   "from the data directory when a session opens on them)")
        ->capture_default_str()
        ->check(CLI::Range(1u, 4096u));
    app.add_option("--max-triangles", l.maxTriangles, "Largest scene (triangles)")
        ->capture_default_str();
    app.add_option("--max-sessions", l.maxSessions, "Sessions open at once")->capture_default_str();
    app.add_option("--max-tools", l.maxToolsPerSession, "Probes + volumes + emitters per session")
        ->capture_default_str();
    app.add_option("--max-volume-resolution", l.maxVolumeResolution,
                   "Largest volume grid (voxels per edge, at most 256)")
        ->capture_default_str()
        ->check(CLI::Range(32, 256));
    app.add_option("--max-particles", l.maxParticles, "Particles alive per emitter")
        ->capture_default_str();
    app.add_option("--max-stream-rate", l.maxStreamRateHz,
                   "Events per second per subscription of a Watch stream (Hz)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--max-session-memory", l.maxSessionMemoryBytes,
                   "Estimated memory of one session (bytes): image, a photon pass at the longest "
                   "paths, and every tool; settings or tools past it are refused")
        ->capture_default_str();
    app.add_option("--max-watchers", l.maxWatchers, "Open Watch streams, all sessions together")
        ->capture_default_str();
    ConnectionLimits& c = o.connections;
    app.add_option("--grpc-memory", c.memoryBytes,
                   "Memory for the gRPC port's connection buffers, all connections together "
                   "(bytes; gRPC shrinks windows and drops connections beyond it)")
        ->capture_default_str()
        ->check(CLI::Range(uint64_t(16) << 20, uint64_t(1) << 40));
    app.add_option("--max-streams-per-connection", c.streamsPerConnection,
                   "Calls open at once on one gRPC connection (more wait for a free one)")
        ->capture_default_str()
        ->check(CLI::Range(1u, 100000u));
    app.add_option("--connection-idle-timeout", c.idleSeconds,
                   "Seconds after which a gRPC connection with no call open is closed")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 86400.0));
}

bool isLoopback(const std::string& address) {
    std::string host = address.substr(0, address.rfind(':'));
    if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
        host = host.substr(1, host.size() - 2);
    }
    return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

namespace {

// A port on a non-loopback address needs a real credential: a bearer token over TLS (or over
// plaintext with --insecure), or mutual TLS. Both ports share the TLS files and the tokens.
void requireCredential(const std::string& what, const std::string& address,
                       const ServerOptions& o) {
    if (isLoopback(address) || !o.tlsClientCa.empty()) {
        return;
    }
    if (o.tokenFile.empty()) {
        throw std::invalid_argument(
            "refusing to " + what +
            " without --token-file or mutual TLS (--tls-client-ca): anyone who reaches it could "
            "run sessions (TLS alone encrypts but lets anyone in).");
    }
    if (o.tlsCert.empty() && !o.insecure) {
        throw std::invalid_argument(
            "refusing to " + what +
            " with bearer tokens over plaintext: they would cross the network in clear. Add "
            "--tls-cert/--tls-key, or pass --insecure to accept the risk.");
    }
}

} // namespace

void validate(const ServerOptions& o) {
    if (o.tlsCert.empty() != o.tlsKey.empty()) {
        throw std::invalid_argument("--tls-cert and --tls-key go together");
    }
    if (!o.tlsClientCa.empty() && o.tlsCert.empty()) {
        throw std::invalid_argument("--tls-client-ca needs --tls-cert and --tls-key");
    }
    requireCredential("listen on " + o.listen, o.listen, o);
    if (!o.http.empty()) {
        requireCredential("serve HTTP (gRPC-Web, the page) on " + o.http, o.http, o);
    }
}

} // namespace ls::server
