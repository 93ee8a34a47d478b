// Server-wide counters and gauges, written by the services and sessions, read as Prometheus text.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

namespace ls::server {

struct Metrics {
    std::atomic<uint64_t> calls{0};         // finished calls
    std::atomic<uint64_t> failedCalls{0};   // calls finished with a non-OK status
    std::atomic<uint64_t> photons{0};       // photons traced by all sessions
    std::atomic<uint64_t> bytesSent{0};     // Watch event bytes written
    std::atomic<uint64_t> eventsSent{0};    // Watch events written
    std::atomic<uint64_t> eventsBuilt{0};   // Watch events built (the rest came from a cache)
    std::atomic<uint64_t> eventsSkipped{0}; // states a slow watcher skipped (latest wins)
    std::atomic<int64_t> streamClients{0};  // open Watch streams
    std::atomic<int64_t> uploadsOpen{0};
    std::atomic<int64_t> heavyCallsPending{0}; // heavy calls queued for or running on a worker

    // Prometheus text exposition; `sessions` and `photonsPerSecond` are read at call time.
    std::string prometheusText(uint64_t sessions, double photonsPerSecond) const;
};

} // namespace ls::server
