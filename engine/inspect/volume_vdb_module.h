// The table of functions of the OpenVDB module (liblightscope_volume_vdb_files.so), loaded on first
// use by volume_vdb.cpp so that only a program writing a .vdb file loads OpenVDB. The module sees
// plain values, no engine types: the grid's placement, the lit voxels and the file's metadata.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ls {

struct VdbVoxel {
    int x = 0, y = 0, z = 0;         // index coordinates
    float density = 0;               // luminance of the radiance, W/(m^2 sr m)
    std::array<float, 3> radiance{}; // linear Rec.709 RGB, W/(m^2 sr m)
    float count = 0;                 // segment crossings over all passes
};

struct VdbVolume {
    std::array<double, 16> indexToWorld{}; // row-major, column vectors (world = M x index)
    std::vector<VdbVoxel> voxels;          // only the lit ones
    float peakDensity = 0;
    std::string scene, selection;
    int64_t passes = 0, photons = 0;
    float densityPerMetre = 0;
};

struct VolumeVdbModule {
    int abiVersion;
    // Writes grids "density" (fog volume), "radiance" and "count" with the file metadata.
    // Throws std::runtime_error naming the file on failure.
    void (*write)(const std::string& path, const VdbVolume& volume);
};

inline constexpr int kVolumeVdbAbi = 1;
inline constexpr const char* kVolumeVdbEntry = "lightscope_volume_vdb_module";

} // namespace ls
