// Raw volume export and its sidecar; see volume_export.h.
#include "inspect/volume_export.h"

#include "inspect/json_values.h"

#include <algorithm>
#include <bit>
#include <fstream>
#include <stdexcept>

namespace ls {

VolumeSummary summarizeVolume(const Volume& volume) {
    VolumeSummary s;
    const int n = volume.resolution();
    const size_t voxels = size_t(n) * size_t(n) * size_t(n);
    double deposited[3] = {};
    for (size_t v = 0; v < voxels; ++v) {
        const Rgb d = volume.deposited(v);
        deposited[0] += d.x, deposited[1] += d.y, deposited[2] += d.z;
        const float peak = luminance(volume.radiance(v));
        if (peak > s.peakRadiance) {
            s.peakRadiance = peak, s.peakVoxel = v;
        }
        s.litVoxels += volume.count(v) > 0 ? 1 : 0;
        s.crossings += volume.count(v);
    }
    const double passes = std::max(1, volume.passes());
    s.depositedPerPass = {float(deposited[0] / passes), float(deposited[1] / passes),
                          float(deposited[2] / passes)};
    return s;
}

void writeVolumeRaw(const std::string& path, const Volume& volume) {
    const int n = volume.resolution();
    const size_t voxels = size_t(n) * size_t(n) * size_t(n);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    std::vector<uint32_t> row(3 * size_t(n));
    for (size_t first = 0; first < voxels && out; first += size_t(n)) {
        for (size_t x = 0; x < size_t(n); ++x) {
            const Rgb r = volume.radiance(first + x);
            const float rgb[3] = {r.x, r.y, r.z};
            for (int c = 0; c < 3; ++c) {
                uint32_t bits = std::bit_cast<uint32_t>(rgb[c]);
                if constexpr (std::endian::native == std::endian::big) {
                    bits = __builtin_bswap32(bits);
                }
                row[3 * x + size_t(c)] = bits;
            }
        }
        out.write(reinterpret_cast<const char*>(row.data()), std::streamsize(row.size() * 4));
    }
    if (!out) {
        throw std::runtime_error(path + ": cannot write the file");
    }
}

nlohmann::json rawVolumeLayout(int n, const std::string& rawFileName) {
    return {{"format", "lightscope volume, raw float32"},
            {"file", rawFileName},
            {"dims", {n, n, n}},
            {"components", 3},
            {"data_type", "float32"},
            {"byte_order", "little-endian"},
            {"order", "x fastest, then y, then z; RGB interleaved per voxel"},
            {"quantity", "radiance scattered isotropically by the medium, per metre of path "
                         "through it, averaged over passes (linear Rec.709 RGB)"},
            {"units", {{"radiance", "W/(m^2 sr m)"}, {"length", "m"}}}};
}

std::string volumeRawJson(const Volume& volume, const VolumeExportInfo& info,
                          const std::string& rawFileName) {
    const VolumeFrame frame(info.box, volume);
    const VolumeSummary s = summarizeVolume(volume);
    const int n = volume.resolution();
    const std::array<double, 16> m = frame.indexToWorld();
    nlohmann::json matrix = nlohmann::json::array();
    for (int row = 0; row < 4; ++row) {
        matrix.push_back({m[size_t(4 * row)], m[size_t(4 * row + 1)], m[size_t(4 * row + 2)],
                          m[size_t(4 * row + 3)]});
    }
    const int peak[3] = {int(s.peakVoxel % size_t(n)), int(s.peakVoxel / size_t(n) % size_t(n)),
                         int(s.peakVoxel / (size_t(n) * size_t(n)))};
    nlohmann::json json = rawVolumeLayout(n, rawFileName);
    json["units"]["density"] = "1/m";
    json["units"]["power"] = "W";
    json.update(
        {{"box",
          {{"centre_m", jsonVec(info.box.centre)},
           {"axes",
            {jsonVec(info.box.axes[0]), jsonVec(info.box.axes[1]), jsonVec(info.box.axes[2])}},
           {"half_extent_m", jsonVec(info.box.halfExtent)}}},
         {"voxel_size_m", jsonVec(frame.voxelSize())},
         {"index_to_world", matrix},
         {"index_to_world_note", "row-major 4x4 on column vectors (i, j, k, 1); voxel (i, j, k) "
                                 "has its centre at index (i, j, k)"},
         {"density_per_m", jsonNumber(info.density)},
         {"passes", volume.passes()},
         {"photons_per_pass", info.photonsPerPass},
         {"photons", info.photonsPerPass * uint64_t(volume.passes())},
         {"selection", info.selection},
         {"scene", info.scene},
         {"deposited_W_per_pass", jsonVec(s.depositedPerPass)},
         {"peak_radiance", jsonNumber(s.peakRadiance)},
         {"peak_radiance_note", "luminance (Rec.709 Y) of the brightest voxel's radiance"},
         {"peak_voxel", {peak[0], peak[1], peak[2]}},
         {"lit_voxels", s.litVoxels},
         {"voxel_crossings", s.crossings}});
    return json.dump(2);
}

} // namespace ls
