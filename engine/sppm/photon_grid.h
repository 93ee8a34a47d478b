// Photon side of SPPM: the surface hits of one pass in a spatial hash grid with cells a hair wider
// than the gather radius, so that the 3 x 3 x 3 cells around a point's cell hold every photon
// within the radius of it. The hash keeps the cells of an x row in consecutive buckets, so those
// 27 cells are 9 runs of deposits (a Neighbourhood, which serves every point of the cell), and
// the deposits are stored a component per array, so that a gather over a run vectorises. Built in
// batch order, so gathers see photons in a fixed order and images are reproducible bit for bit.
#pragma once

#include "select/selection.h"

#include <vector>

namespace ls {

class ThreadPool;

struct PhotonDeposit {
    Vec3 position;
    Vec3 wi;  // unit, pointing back to where the photon came from
    Rgb flux; // W
};

// Deposits with each component in its own array.
struct PhotonColumns {
    std::vector<float> x, y, z;    // position
    std::vector<float> wx, wy, wz; // wi
    std::vector<float> r, g, b;    // flux

    size_t size() const { return x.size(); }
    void resize(size_t n);
    void set(size_t i, const PhotonDeposit& d);
    PhotonDeposit get(size_t i) const;
};

class PhotonGrid {
public:
    // Gathers read kLanes deposits at a time; the columns hold kLanes - 1 more deposits than
    // size(), at NaN (never near) and without flux, so that a run's last read stays inside.
    static constexpr size_t kLanes = 4;
    struct Run {
        uint32_t begin, end; // deposit indices
    };
    // The deposit runs of the 3 x 3 x 3 cells around one cell, none overlapping another.
    struct Neighbourhood {
        static constexpr int kMaxRuns = 18; // 9 rows, each split at most once by wrapping
        Run runs[kMaxRuns];
        int runCount = 0;
        // What it holds: the grid's build and the centre cell; set by PhotonGrid.
        uint64_t build = 0;
        int cell[3] = {};
    };
    // Recent neighbourhoods, for gathers that move about a small area (a tile of pixels): get()
    // returns the neighbourhood of p's cell, made in place of the least recent one when it holds
    // none.
    class NeighbourhoodCache {
    public:
        const Neighbourhood& get(const PhotonGrid& grid, Vec3 p);

    private:
        static constexpr int kSize = 4;
        Neighbourhood hoods_[kSize];
        int next_ = 0;
    };

    // Collects every selected segment that ends on a surface; `radius` is the gather radius (m).
    void build(const SegmentBatch& batch, float radius, const Selection& selection);
    // The same, collecting the blocks of the batch in parallel.
    void build(const SegmentBatch& batch, float radius, const Selection& selection,
               ThreadPool& pool);

    // Calls f(deposit) for every deposit within `radius` of p, each once.
    template <class F> void forEachNear(Vec3 p, F&& f) const {
        Neighbourhood hood;
        neighbourhood(p, hood);
        const float r2 = radius_ * radius_;
        for (int k = 0; k < hood.runCount; ++k) {
            for (uint32_t i = hood.runs[k].begin; i < hood.runs[k].end; ++i) {
                const Vec3 v = Vec3{deposits_.x[i], deposits_.y[i], deposits_.z[i]} - p;
                if (dot(v, v) <= r2) {
                    f(deposits_.get(i));
                }
            }
        }
    }
    // Makes `hood` the neighbourhood of p's cell, unless it already is.
    void neighbourhood(Vec3 p, Neighbourhood& hood) const;
    const PhotonColumns& deposits() const { return deposits_; }

    size_t size() const { return size_; }
    float radius() const { return radius_; }

private:
    struct Collected { // one block's deposits and their cells' hashes
        std::vector<PhotonDeposit> deposits;
        std::vector<uint32_t> hashes;
    };

    void setRadius(float radius);
    void collect(const PhotonBlock& block, const Selection& selection, Collected& out) const;
    void sort(size_t blocks);
    int cellCoord(float x) const { return static_cast<int>(std::floor(x * invCell_)); }
    // The hash of a cell; the hash of (x + 1, y, z) is one more. Buckets take it modulo the table.
    static uint32_t hash(int x, int y, int z);
    bool holds(const Neighbourhood& hood, const int cell[3]) const;
    // Makes `hood` the neighbourhood of the cell.
    void fill(const int cell[3], Neighbourhood& hood) const;

    float radius_ = 0, invCell_ = 0;
    uint32_t mask_ = 0;
    uint64_t builds_ = 0;
    size_t size_ = 0;
    std::vector<uint32_t> bucketStart_;
    PhotonColumns deposits_;
    // Scratch space of build(), kept so that passes reuse their memory.
    std::vector<Collected> collected_;
    std::vector<uint32_t> cursor_;
};

} // namespace ls
