// Recursive clustering of a probe's kept photons; see light_paths.h.
#include "inspect/light_paths.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace ls {

namespace {

struct Item {
    const KeptPhoton* photon;
    Rgb flux;     // the texel's flux it stands for (W per pass)
    float weight; // luminance of that flux
};

// Flux carried along the segment that leaves interaction `level` towards the probe.
Rgb segmentFlux(const KeptPhoton& p, int level) {
    return level == 0 ? p.flux : p.fluxes[level - 1];
}

Rgb chroma(Rgb c) {
    const float m = maxComponent(c);
    return m > 0 ? c / m : Rgb{};
}

class Clusterer {
public:
    Clusterer(const LightPathSettings& settings, float total, Vec3 centre)
        : settings_(settings), total_(total), centre_(centre) {}

    // Splits `items` on their interaction `level`; `chain` holds the points found so far, the
    // nearest to the probe first, with the flux of the segment leaving each.
    void split(const std::vector<Item>& items, int level, std::vector<LightPathPoint>& chain,
               std::vector<Rgb>& chainFlux) {
        std::map<uint64_t, std::vector<Item>> groups;
        for (const Item& item : items) {
            if (level < item.photon->stored) {
                groups[key(*item.photon, level)].push_back(item);
            }
        }
        for (const auto& [k, group] : groups) {
            float weight = 0;
            Rgb flux{}, carried{};
            Vec3 centroid{};
            for (const Item& item : group) {
                weight += item.weight;
                flux += item.flux;
                centroid += item.photon->positions[level] * item.weight;
                // The photon's own segment flux, rescaled to the texel flux it stands for.
                const Rgb own = segmentFlux(*item.photon, level);
                const float ownWeight = luminance(item.photon->flux);
                carried += ownWeight > 0 ? own * (item.weight / ownWeight) : own;
            }
            if (!(weight > settings_.epsilon * total_) || weight <= 0) {
                continue;
            }
            centroid = centroid / weight;
            chain.push_back(snap(group, level, centroid));
            chainFlux.push_back(carried);
            const bool atLight = chain.back().event == Event::Emission;
            const size_t before = paths_.size();
            if (!atLight && level + 1 < 3) {
                split(group, level + 1, chain, chainFlux);
            }
            if (paths_.size() == before) {
                emit(group, weight, flux, chain, chainFlux);
            }
            chain.pop_back();
            chainFlux.pop_back();
        }
    }

    std::vector<LightPath> take() {
        std::sort(paths_.begin(), paths_.end(),
                  [](const LightPath& a, const LightPath& b) { return a.share > b.share; });
        return std::move(paths_);
    }

private:
    uint64_t key(const KeptPhoton& p, int level) const {
        const Event e = p.history.back(level);
        if (settings_.by == ClusterBy::Interaction) {
            return static_cast<uint64_t>(e);
        }
        // By object; emission is told apart by light, since punctual lights have no object.
        return e == Event::Emission ? (uint64_t(1) << 40) | p.light : uint64_t(p.objects[level]);
    }

    LightPathPoint snap(const std::vector<Item>& group, int level, Vec3 centroid) const {
        const KeptPhoton* best = group.front().photon;
        float bestDistance = INFINITY;
        for (const Item& item : group) {
            const Vec3 d = item.photon->positions[level] - centroid;
            if (dot(d, d) < bestDistance) {
                bestDistance = dot(d, d);
                best = item.photon;
            }
        }
        return {best->positions[level], best->history.back(level), best->objects[level]};
    }

    void emit(const std::vector<Item>& group, float weight, Rgb flux,
              const std::vector<LightPathPoint>& chain, const std::vector<Rgb>& chainFlux) {
        LightPath path;
        path.share = weight / total_;
        path.flux = flux;
        path.light = group.front().photon->light;
        for (const Item& item : group) {
            if (item.photon->light != path.light) {
                path.light = kNoId;
            }
        }
        for (size_t i = chain.size(); i-- > 0;) {
            path.points.push_back(chain[i]);
            path.segmentChroma.push_back(chroma(chainFlux[i]));
        }
        path.points.push_back({centre_, Event::None, kNoId});
        paths_.push_back(std::move(path));
    }

    const LightPathSettings& settings_;
    float total_;
    Vec3 centre_;
    std::vector<LightPath> paths_;
};

} // namespace

std::vector<LightPath> clusterLightPaths(const Probe& probe, const LightPathSettings& settings) {
    if (!(settings.epsilon >= 0 && settings.epsilon < 1)) {
        throw std::invalid_argument("light path epsilon must be in [0, 1)");
    }
    std::vector<Item> items;
    float total = 0;
    for (uint32_t t = 0; t < probe.layout().texelCount(); ++t) {
        const KeptPhoton& k = probe.kept(t);
        const Rgb flux = probe.texelFlux(t);
        if (k.valid && luminance(flux) > 0) {
            items.push_back({&k, flux, luminance(flux)});
            total += luminance(flux);
        }
    }
    if (items.empty()) {
        return {};
    }
    const Vec3 centre = std::visit([](const auto& s) { return s.centre; }, probe.shape());
    Clusterer clusterer(settings, total, centre);
    std::vector<LightPathPoint> chain;
    std::vector<Rgb> chainFlux;
    clusterer.split(items, 0, chain, chainFlux);
    return clusterer.take();
}

} // namespace ls
