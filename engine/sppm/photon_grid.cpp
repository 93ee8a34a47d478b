// Counting-sort construction of the photon hash grid, its candidate runs and neighbourhoods; see
// photon_grid.h.
#include "sppm/photon_grid.h"

#include "core/thread_pool.h"

#include <bit>

namespace ls {

namespace {

constexpr std::vector<float> PhotonColumns::*kColumns[] = {
    &PhotonColumns::x,  &PhotonColumns::y,  &PhotonColumns::z,
    &PhotonColumns::wx, &PhotonColumns::wy, &PhotonColumns::wz,
    &PhotonColumns::r,  &PhotonColumns::g,  &PhotonColumns::b};

} // namespace

void PhotonColumns::resize(size_t n) {
    for (auto column : kColumns) {
        (this->*column).resize(n);
    }
}

void PhotonColumns::set(size_t i, const PhotonDeposit& d) {
    x[i] = d.position.x, y[i] = d.position.y, z[i] = d.position.z;
    wx[i] = d.wi.x, wy[i] = d.wi.y, wz[i] = d.wi.z;
    r[i] = d.flux.x, g[i] = d.flux.y, b[i] = d.flux.z;
}

PhotonDeposit PhotonColumns::get(size_t i) const {
    return {{x[i], y[i], z[i]}, {wx[i], wy[i], wz[i]}, {r[i], g[i], b[i]}};
}

void PhotonGrid::setRadius(float radius) {
    radius_ = radius;
    // A hair wider than the radius, so that rounding cannot put a photon within the radius of a
    // point outside the 3 x 3 x 3 cells around the point's cell.
    invCell_ = 1.0f / (radius * 1.001f);
    ++builds_;
}

uint32_t PhotonGrid::hash(int x, int y, int z) {
    uint32_t row = uint32_t(y) * 0x9E3779B1u ^ uint32_t(z) * 0x85EBCA77u;
    row ^= row >> 15;
    row *= 0x2C1B3C6Du;
    row ^= row >> 13;
    return row + uint32_t(x);
}

void PhotonGrid::collect(const PhotonBlock& block, const Selection& selection,
                         Collected& out) const {
    out.deposits.clear();
    out.hashes.clear();
    block.forEachSegment([&](const Segment& s) {
        if (s.pathEnd() == kPathEscaped || !selection.accepts(s)) {
            return;
        }
        const Vec3 p = s.end(), travel = p - s.start();
        out.deposits.push_back({p, normalize(-travel), s.flux()});
        out.hashes.push_back(hash(cellCoord(p.x), cellCoord(p.y), cellCoord(p.z)));
    });
}

void PhotonGrid::build(const SegmentBatch& batch, float radius, const Selection& selection) {
    setRadius(radius);
    collected_.resize(batch.blocks.size());
    for (size_t b = 0; b < batch.blocks.size(); ++b) {
        collect(batch.blocks[b], selection, collected_[b]);
    }
    sort(batch.blocks.size());
}

void PhotonGrid::build(const SegmentBatch& batch, float radius, const Selection& selection,
                       ThreadPool& pool) {
    setRadius(radius);
    collected_.resize(batch.blocks.size());
    pool.parallelFor(batch.blocks.size(), [&](size_t b, unsigned) {
        collect(batch.blocks[b], selection, collected_[b]);
    });
    sort(batch.blocks.size());
}

void PhotonGrid::sort(size_t blocks) {
    size_t total = 0;
    for (size_t b = 0; b < blocks; ++b) {
        total += collected_[b].deposits.size();
    }
    const size_t tableSize = std::bit_ceil(std::max<size_t>(64, 2 * total));
    mask_ = uint32_t(tableSize - 1);
    bucketStart_.assign(tableSize + 1, 0);
    for (size_t b = 0; b < blocks; ++b) {
        for (const uint32_t h : collected_[b].hashes) {
            ++bucketStart_[(h & mask_) + 1];
        }
    }
    for (size_t k = 0; k < tableSize; ++k) {
        bucketStart_[k + 1] += bucketStart_[k];
    }
    size_ = total;
    deposits_.resize(total + kLanes - 1);
    for (size_t i = total; i < deposits_.size(); ++i) {
        deposits_.set(i, {{NAN, NAN, NAN}, {}, {}});
    }
    cursor_.assign(bucketStart_.begin(), bucketStart_.end() - 1);
    for (size_t b = 0; b < blocks; ++b) {
        const Collected& c = collected_[b];
        for (size_t i = 0; i < c.deposits.size(); ++i) {
            deposits_.set(cursor_[c.hashes[i] & mask_]++, c.deposits[i]);
        }
    }
}

bool PhotonGrid::holds(const Neighbourhood& hood, const int cell[3]) const {
    return hood.build == builds_ && std::equal(cell, cell + 3, hood.cell);
}

void PhotonGrid::neighbourhood(Vec3 p, Neighbourhood& hood) const {
    const int cell[3] = {cellCoord(p.x), cellCoord(p.y), cellCoord(p.z)};
    if (!holds(hood, cell)) {
        fill(cell, hood);
    }
}

const PhotonGrid::Neighbourhood& PhotonGrid::NeighbourhoodCache::get(const PhotonGrid& grid,
                                                                     Vec3 p) {
    const int cell[3] = {grid.cellCoord(p.x), grid.cellCoord(p.y), grid.cellCoord(p.z)};
    for (const Neighbourhood& hood : hoods_) {
        if (grid.holds(hood, cell)) {
            return hood;
        }
    }
    Neighbourhood& hood = hoods_[next_];
    next_ = (next_ + 1) % kSize;
    grid.fill(cell, hood);
    return hood;
}

void PhotonGrid::fill(const int cell[3], Neighbourhood& hood) const {
    const int x = cell[0], y = cell[1], z = cell[2];
    hood.build = builds_;
    std::copy(cell, cell + 3, hood.cell);
    // Bucket ranges [first, last] of the 9 rows of 3 cells, split where they wrap.
    uint32_t first[Neighbourhood::kMaxRuns], last[Neighbourhood::kMaxRuns];
    int count = 0;
    for (int dz = -1; dz <= 1; ++dz) {
        for (int dy = -1; dy <= 1; ++dy) {
            const uint32_t b = hash(x - 1, y + dy, z + dz) & mask_;
            if (b + 2 <= mask_) {
                first[count] = b, last[count++] = b + 2;
            } else {
                first[count] = b, last[count++] = mask_;
                first[count] = 0, last[count++] = (b + 2) & mask_;
            }
        }
    }
    // Sorted by first bucket and merged where they overlap, so that no deposit comes twice.
    for (int i = 1; i < count; ++i) {
        for (int j = i; j > 0 && first[j] < first[j - 1]; --j) {
            std::swap(first[j], first[j - 1]);
            std::swap(last[j], last[j - 1]);
        }
    }
    hood.runCount = 0;
    for (int i = 0; i < count;) {
        const uint32_t begin = first[i];
        uint32_t end = last[i];
        for (++i; i < count && first[i] <= end + 1; ++i) {
            end = std::max(end, last[i]);
        }
        const Run run{bucketStart_[begin], bucketStart_[end + 1]};
        if (run.begin < run.end) {
            hood.runs[hood.runCount++] = run;
        }
    }
}

} // namespace ls
