// Light probes (paper §3.2): a sphere or a disc that gathers every photon segment passing
// through it, as a SegmentConsumer. Storage is a cube map indexed by the direction from the
// segment's start (its last interaction, or the light) to the probe centre, so a point light
// lands in one texel. Per texel: RGB flux, photon count, the sum of squared luminance flux (for
// a standard error) and the last arrived enriched photon (the paper's eviction: the chance a path
// is kept is proportional to its share of the texel's photons).
//
// Units: flux in W per pass (fluxes are averaged over passes), radiance W/(m^2 sr), irradiance
// W/(m^2); x kLumensPerWatt for lm, cd/m^2, lx.
#pragma once

#include "inspect/cube_map.h"
#include "select/selection.h"

#include <variant>
#include <vector>

namespace ls {

struct SphereProbe {
    Vec3 centre;
    float radius = 0.1f; // m, > 0
};

// Which crossings a disc gathers: front = light arriving at the side the normal points to
// (travelling against the normal), back = the other way, both = either.
enum class DiscSide : uint8_t { Front, Back, Both };

struct DiscProbe {
    Vec3 centre;
    Vec3 normal{0, 1, 0}; // unit
    float radius = 0.1f;  // m, > 0
    DiscSide side = DiscSide::Front;
};

using ProbeShape = std::variant<SphereProbe, DiscProbe>;

// The last photon that arrived in a texel, with its enriched state at the probe.
struct KeptPhoton {
    bool valid = false;
    LightId light = kNoId;
    EventHistory history; // events up to the segment's start
    int stored = 0;       // how many of the arrays below are valid (last interactions, <= 3)
    ObjectId objects[3] = {kNoId, kNoId, kNoId}; // [0] = the segment's start
    Vec3 positions[3];
    Rgb fluxes[3];  // flux that arrived at each of those interactions (W)
    Rgb flux;       // flux carried into the probe (W, this photon's pass)
    Vec3 direction; // unit, from the segment start to the probe centre
    uint32_t pass = 0;
    uint32_t photon = 0;
};

class Probe final : public SegmentConsumer {
public:
    // Throws std::invalid_argument for a non-positive or non-finite radius, a zero normal or a
    // resolution outside the cube map's range.
    Probe(ProbeShape shape, Selection selection, int resolution = 128);

    void consume(const SegmentBatch& batch, ThreadPool& pool) override;
    void reset();

    const ProbeShape& shape() const { return shape_; }
    const CubeMapLayout& layout() const { return layout_; }
    int passes() const { return passes_; }
    uint64_t photonsEmitted() const { return photonsEmitted_; }
    // Area the radiance is normalised by: pi r^2 (the sphere's cross-section, the disc's area).
    float crossSection() const;

    // Mean flux per pass through the texel (W) and the number of photons gathered there.
    Rgb texelFlux(uint32_t texel) const;
    uint64_t texelCount(uint32_t texel) const { return count_[texel]; }
    // Radiance travelling along the texel's directions: flux / (passes x area x solid angle),
    // with the disc's area projected on the texel direction.
    Rgb radiance(uint32_t texel) const;
    // Standard error of the texel radiance's luminance (W/(m^2 sr)), photons as the samples.
    float radianceStandardError(uint32_t texel) const;
    // Radiance low-pass filtered against flicker: a 3 x 3 binomial (1 2 1) kernel over each
    // texel's neighbours in direction space, so it crosses face seams.
    std::vector<Rgb> filteredRadiance() const;
    // Everything gathered per pass (W), and that over the cross-section (W/m^2). For a disc
    // that is the planar irradiance of the gathered side(s), what a flat meter there reads; for
    // a sphere, Phi / (pi r^2) is scalar irradiance (fluence rate): 2 pi L under a uniform
    // hemisphere of radiance L, where a flat meter facing it reads pi L.
    Rgb totalFlux() const;
    Rgb irradiance() const;
    bool irradianceIsScalar() const { return std::holds_alternative<SphereProbe>(shape_); }
    const KeptPhoton& kept(uint32_t texel) const { return kept_[texel]; }

private:
    // Whether the segment passes through the probe, and the centre-ward direction to store.
    bool gathers(const Segment& s) const;
    float projectedArea(uint32_t texel) const;

    ProbeShape shape_;
    Selection selection_;
    CubeMapLayout layout_;
    std::vector<double> flux_; // 3 per texel, summed over passes
    // Per texel, the sum over photons of the square of each photon's luminance flux there (a
    // photon that crosses the probe twice into one texel is one sample, not two).
    std::vector<double> luminance2_;
    std::vector<uint64_t> count_;
    std::vector<KeptPhoton> kept_;
    int passes_ = 0;
    uint64_t photonsEmitted_ = 0;
};

} // namespace ls
