// SegmentBatch: the tracer's output and every consumer's input. It holds every straight piece of
// every photon path of one pass, with the flux it carries and the photon's enriched state.
// Photon fluxes are normalised per pass: the fluxes of a pass's emission vertices sum (in
// expectation) to the total emitted power, so a consumer sums a pass and averages over passes.
#pragma once

#include "trace/photon_path.h"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ls {

class ThreadPool;

// A segment of a photon path: from the interaction (or emission) at start() to end().
class Segment {
public:
    explicit Segment(const PathVertex* endVertex) : end_(endVertex) {}

    Vec3 start() const { return (end_ - 1)->position; }
    Vec3 end() const { return end_->position; }
    Rgb flux() const { return end_->flux; }
    LightId light() const { return end_->light; }
    uint32_t photon() const { return end_->photon; }
    // Number of interactions before this segment (0: straight from the light, i.e. direct).
    int interactions() const { return end_->depth - 1; }
    // Events up to the segment's start, e.g. "LS" for light reflected once by a mirror.
    EventHistory history() const { return (end_ - 1)->history; }
    // What happened where the segment ends (Event::None when the photon escaped).
    Event endEvent() const {
        return end_->end == kPathEscaped ? Event::None : end_->history.back();
    }
    ObjectId endObject() const { return end_->object; }
    PathEnd pathEnd() const { return end_->end; }
    const PathVertex& endVertex() const { return *end_; }

    // The k-th last interaction before the segment (k = 0: its start, up to 2); only valid for
    // k < stored(). Object, position and the flux that arrived there.
    int stored() const { return std::min(3, static_cast<int>(end_->depth)); }
    ObjectId object(int k) const { return (end_ - 1 - k)->object; }
    Vec3 position(int k) const { return (end_ - 1 - k)->position; }
    Rgb fluxAt(int k) const { return (end_ - 1 - k)->flux; }

private:
    const PathVertex* end_;
};

// Consecutive photons of one pass, traced by one work item. Paths are stored back to back.
struct PhotonBlock {
    uint32_t firstPhoton = 0;
    uint32_t photonCount = 0;
    std::vector<PathVertex> vertices;

    size_t segmentCount() const { return vertices.size() - photonCount; }
    template <class F> void forEachSegment(F&& f) const {
        for (size_t i = 0; i < vertices.size(); ++i) {
            if (vertices[i].depth > 0) {
                f(Segment(&vertices[i]));
            }
        }
    }
};

// Energy bookkeeping of a pass, RGB in W: emitted = absorbed + escaped + truncated + roulette
// holds exactly per photon (to rounding); roulette is zero in expectation.
struct EnergyTally {
    double emitted[3] = {};
    double absorbed[3] = {};
    double escaped[3] = {};
    double truncated[3] = {};
    double roulette[3] = {}; // flux removed by Russian roulette minus flux it added to survivors

    // Adds `o` times `scale`.
    void add(const EnergyTally& o, double scale = 1) {
        for (int c = 0; c < 3; ++c) {
            emitted[c] += scale * o.emitted[c], absorbed[c] += scale * o.absorbed[c];
            escaped[c] += scale * o.escaped[c], truncated[c] += scale * o.truncated[c];
            roulette[c] += scale * o.roulette[c];
        }
    }
};

struct SegmentBatch {
    uint32_t pass = 0;
    uint64_t photonCount = 0; // photons emitted in this pass
    std::vector<PhotonBlock> blocks;
    EnergyTally energy;

    size_t segmentCount() const {
        size_t n = 0;
        for (const auto& b : blocks) {
            n += b.segmentCount();
        }
        return n;
    }
    template <class F> void forEachSegment(F&& f) const {
        for (const auto& b : blocks) {
            b.forEachSegment(f);
        }
    }

    // Starts pass `passIndex` of `photons` photons in blocks of `perBlock`: the energy is reset
    // and the blocks are sized (their contents are reset by startBlock). Returns the block count.
    size_t beginPass(uint32_t passIndex, uint64_t photons, uint32_t perBlock) {
        pass = passIndex;
        energy = {};
        photonCount = photons;
        blocks.resize(size_t((photons + perBlock - 1) / perBlock));
        return blocks.size();
    }

    // Block b of the pass, emptied, with its range of photons (the last block may be shorter).
    PhotonBlock& startBlock(size_t b, uint32_t perBlock) {
        PhotonBlock& block = blocks[b];
        block.firstPhoton = static_cast<uint32_t>(b * perBlock);
        block.photonCount =
            static_cast<uint32_t>(std::min<uint64_t>(perBlock, photonCount - block.firstPhoton));
        block.vertices.clear();
        return block;
    }
};

// Anything that reads photon passes: the SPPM gather, probes, volumes, particles.
class SegmentConsumer {
public:
    virtual ~SegmentConsumer() = default;
    // Called once per pass; may use the pool to work on blocks in parallel.
    virtual void consume(const SegmentBatch& batch, ThreadPool& pool) = 0;
};

} // namespace ls
