// Event cache keys; see event_cache_key.h.
#include "server/event_cache_key.h"

#include "server/event_builder.h"

namespace ls::server {

namespace {

std::string serialised(google::protobuf::Message& canonical) {
    canonical.DiscardUnknownFields();
    return canonical.SerializeAsString(); // no maps: the same fields give the same bytes
}

} // namespace

std::string frameCacheKey(const pb::FrameSubscription& frames) {
    pb::FrameSubscription k = frames;
    k.clear_max_rate_hz();
    k.clear_taper_rate();
    if (isFalseColour(k)) { // a fixed colour mapping, no exposure
        k.clear_fixed_exposure();
        k.clear_exposure_ev();
    } else {
        k.clear_quantity();
        k.clear_colour_map();
        k.clear_range_min();
        k.clear_range_max();
        k.clear_logarithmic();
        k.clear_bands();
        if (!k.fixed_exposure()) {
            k.clear_exposure_ev();
        }
    }
    return serialised(k);
}

std::string probeCacheKey(const pb::ProbeSubscription& probes) {
    pb::ProbeSubscription k = probes;
    k.clear_tool_ids(); // the cache key names the tool
    k.clear_max_rate_hz();
    if (!k.plot()) {
        k.clear_plot_subdivisions();
        k.clear_plot_scale();
    }
    return serialised(k);
}

std::string lightPathCacheKey(const pb::LightPathSubscription& paths) {
    pb::LightPathSubscription k = paths;
    k.clear_tool_ids();
    k.clear_max_rate_hz();
    return serialised(k);
}

} // namespace ls::server
