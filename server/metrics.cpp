// Prometheus text format; see metrics.h.
#include "server/metrics.h"

#include <sstream>

namespace ls::server {

namespace {

void metric(std::ostringstream& out, const char* name, const char* type, const char* help,
            double value) {
    out << "# HELP " << name << ' ' << help << "\n# TYPE " << name << ' ' << type << '\n'
        << name << ' ' << value << '\n';
}

} // namespace

std::string Metrics::prometheusText(uint64_t sessions, double photonsPerSecond) const {
    std::ostringstream out;
    out.precision(17);
    metric(out, "lightscope_sessions", "gauge", "Open rendering sessions.", double(sessions));
    metric(out, "lightscope_photons_per_second", "gauge",
           "Photons traced per second, all sessions together.", photonsPerSecond);
    metric(out, "lightscope_photons_total", "counter", "Photons traced by all sessions.",
           double(photons.load()));
    metric(out, "lightscope_stream_clients", "gauge", "Open Watch streams.",
           double(streamClients.load()));
    metric(out, "lightscope_stream_bytes_sent_total", "counter",
           "Bytes of Watch events written to clients.", double(bytesSent.load()));
    metric(out, "lightscope_stream_events_sent_total", "counter", "Watch events written.",
           double(eventsSent.load()));
    metric(out, "lightscope_stream_events_built_total", "counter",
           "Watch events built; the others were shared from a session's event cache.",
           double(eventsBuilt.load()));
    metric(out, "lightscope_stream_states_skipped_total", "counter",
           "States slow watchers skipped (latest wins).", double(eventsSkipped.load()));
    metric(out, "lightscope_calls_total", "counter", "Finished gRPC calls.", double(calls.load()));
    metric(out, "lightscope_failed_calls_total", "counter", "gRPC calls with a non-OK status.",
           double(failedCalls.load()));
    metric(out, "lightscope_uploads_open", "gauge", "Uploads begun and not yet committed.",
           double(uploadsOpen.load()));
    metric(out, "lightscope_heavy_calls_pending", "gauge",
           "Heavy calls (scene commits, reads and edits, session opens, exports, path queries) "
           "queued for or running on a call worker.",
           double(heavyCallsPending.load()));
    return out.str();
}

} // namespace ls::server
