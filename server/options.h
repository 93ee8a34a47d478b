// The server's command-line options: addresses, storage, security, limits and threads, with their
// defaults, and the rule that a non-loopback address needs a token over TLS (or --insecure) or
// mutual TLS.
#pragma once

#include <cstdint>
#include <string>

namespace CLI {
class App;
}

namespace ls::server {

struct Limits {
    uint64_t maxUploadBytes = 512ull << 20; // bytes per upload, all files together
    uint32_t maxUploadFiles = 4096;         // files per upload
    uint32_t maxOpenUploads = 64;           // uploads in progress at once
    double uploadExpirySeconds = 3600;      // an upload without parts for this long is dropped
    uint64_t maxStoreBytes = 64ull << 30;   // stored scenes and open uploads together
    uint32_t sceneCache = 8;                // parsed scenes kept in memory (LRU)
    uint64_t maxTriangles = 20'000'000;     // per scene
    uint32_t maxSessions = 16;              // open at once
    uint32_t maxToolsPerSession = 64;       // probes + volumes + emitters
    uint32_t maxVolumeResolution = 128;     // voxels per edge
    uint32_t maxParticles = 10'000;         // per emitter
    float maxStreamRateHz = 30;             // events per second per subscription
    uint64_t maxPhotonsPerIteration = 100'000'000;
    uint32_t maxWatchers = 1000;                 // open Watch streams, all sessions together
    uint64_t maxSessionMemoryBytes = 8ull << 30; // estimated, per session (memory_estimate.h)
};

// Bounds on the gRPC port's connections (grpc_limits.h applies them).
struct ConnectionLimits {
    uint64_t memoryBytes = 1ull << 30; // gRPC's buffers, all connections together
    uint32_t streamsPerConnection = 100;
    double idleSeconds = 300; // a connection without calls is closed after this
};

struct ServerOptions {
    std::string listen = "127.0.0.1:50051"; // gRPC
    std::string http = "127.0.0.1:8080";    // metrics, health, gRPC-Web and the page; empty = off
    std::string webRoot;                    // the built page's files (web/dist); empty = none
    std::string corsOrigin;                 // a cross origin allowed on gRPC-Web; '*' = any
    unsigned httpThreads = 64;              // HTTP connections served at once
    double httpRequestSeconds = 30;         // whole-request deadline on the HTTP port
    std::string dataDir = "lightscope-data";
    std::string tokenFile; // one bearer token per line
    std::string tlsCert, tlsKey;
    std::string tlsClientCa; // CAs client certificates must chain to; set = mutual TLS
    bool insecure = false;
    unsigned threads = 0;     // 0 = every core
    unsigned callThreads = 0; // heavy call handlers at once; 0 = half the cores, at least 2
    std::string devices = "cpu";
    double sessionIdleSeconds = 1800; // a session nobody watches or calls closes after this
    bool demo = false;                // store the demo scene and open a session on it
    Limits limits;
    ConnectionLimits connections;
};

// Registers every option (with units and defaults in the help) on `app`.
void addServerOptions(CLI::App& app, ServerOptions& options);

// Whether host:port names a loopback address (127.0.0.0/8, ::1, localhost).
bool isLoopback(const std::string& address);

// Throws std::invalid_argument when the options are unsafe or inconsistent: a non-loopback
// listen address that neither requires a token (over TLS, or plaintext with --insecure) nor
// mutual TLS (TLS alone lets anyone in; a token over plaintext crosses the network in clear), a
// non-loopback --http address without a token file and --insecure (the HTTP port is plaintext:
// put a TLS proxy such as deploy/envoy.yaml in front), half a TLS pair, --tls-client-ca without
// TLS.
void validate(const ServerOptions& options);

} // namespace ls::server
