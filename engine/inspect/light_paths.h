// Light paths (paper §4.3): where the light a probe gathers comes from, as a few arrow chains.
// The probe's kept photons (one per texel, standing for the texel's flux) are clustered by
// their last interaction (its event type, or the object it happened at); each cluster gets the
// flux-weighted centroid of its interaction positions, snapped to the nearest real interaction
// in the cluster; clusters are split again on the interaction before (up to the three stored),
// and clusters whose share of the probe's flux is below epsilon are dropped.
#pragma once

#include "inspect/probe.h"

#include <vector>

namespace ls {

enum class ClusterBy : uint8_t { Interaction, Object };

struct LightPathSettings {
    ClusterBy by = ClusterBy::Interaction;
    float epsilon = 0.1f; // minimum share of the probe's flux (luminance) a path keeps, [0, 1)
};

// A point of a path: a real interaction (or the emission point) of one of the cluster's photons.
struct LightPathPoint {
    Vec3 position;
    Event event = Event::None; // what happened there (Event::Emission at a light)
    ObjectId object = kNoId;   // where it happened (the emitting object, or kNoId, at a light)
};

struct LightPath {
    float share = 0;       // of the probe's total flux (luminance), (0, 1]
    Rgb flux;              // W per pass
    LightId light = kNoId; // the light every photon of the path came from; kNoId when several
    // From the farthest clustered interaction (or the light) to the probe centre (last point,
    // event None). Segment i joins points[i] and points[i + 1].
    std::vector<LightPathPoint> points;
    std::vector<Rgb> segmentChroma; // flux colour along each segment, largest component 1
};

// Paths sorted by decreasing share. Throws std::invalid_argument for epsilon outside [0, 1).
std::vector<LightPath> clusterLightPaths(const Probe& probe, const LightPathSettings& settings);

} // namespace ls
