// Counting-sort construction of the photon hash grid; see photon_grid.h.
#include "sppm/photon_grid.h"

#include <bit>

namespace ls {

void PhotonGrid::build(const SegmentBatch& batch, float radius, const Selection& selection) {
    radius_ = radius;
    invCell_ = 1.0f / (2.0f * radius);
    std::vector<PhotonDeposit>& unsorted = scratchDeposits_;
    unsorted.clear();
    batch.forEachSegment([&](const Segment& s) {
        if (s.pathEnd() == kPathEscaped || !selection.accepts(s)) {
            return;
        }
        const Vec3 travel = s.end() - s.start();
        unsorted.push_back({s.end(), normalize(-travel), s.flux()});
    });
    const size_t tableSize = std::bit_ceil(std::max<size_t>(64, 2 * unsorted.size()));
    mask_ = tableSize - 1;
    cellStart_.assign(tableSize + 1, 0);
    std::vector<uint32_t>& cellOf = scratchCells_;
    cellOf.resize(unsorted.size());
    for (size_t i = 0; i < unsorted.size(); ++i) {
        const Vec3 p = unsorted[i].position;
        cellOf[i] = static_cast<uint32_t>(hash(cellCoord(p.x), cellCoord(p.y), cellCoord(p.z)));
        ++cellStart_[cellOf[i] + 1];
    }
    for (size_t c = 0; c < tableSize; ++c) {
        cellStart_[c + 1] += cellStart_[c];
    }
    deposits_.resize(unsorted.size());
    std::vector<uint32_t>& cursor = scratchCursor_;
    cursor.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (size_t i = 0; i < unsorted.size(); ++i) {
        deposits_[cursor[cellOf[i]]++] = unsorted[i];
    }
}

} // namespace ls
