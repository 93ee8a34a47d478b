// Volume results as files other programs read: the voxel radiance as a raw little-endian float32
// grid with a JSON sidecar (dimensions, order, units, the box, passes and photon counts), and the
// summary numbers the command line prints. The OpenVDB export is in volume_vdb.h.
#pragma once

#include "inspect/volume_frame.h"

#include <nlohmann/json.hpp>
#include <string>

namespace ls {

// The fields every raw volume sidecar shares (the engine's export and the remote client's):
// format, file, dims, components, data_type, byte_order, order, quantity and the units of
// radiance and length.
nlohmann::json rawVolumeLayout(int resolution, const std::string& rawFileName);

// What the files say about the run that filled the volume.
struct VolumeExportInfo {
    VolumeBox box;               // the box the volume was made with
    float density = 1;           // the volume's scattering coefficient (1/m)
    uint64_t photonsPerPass = 0; // photons emitted in each pass
    std::string selection;       // description of the selected photons
    std::string scene;           // where the scene came from
};

struct VolumeSummary {
    Rgb depositedPerPass;   // flux x density x length summed over the voxels, per pass (W)
    float peakRadiance = 0; // highest voxel radiance luminance, W/(m^2 sr m)
    size_t peakVoxel = 0;   // index of that voxel
    size_t litVoxels = 0;   // voxels any selected segment crossed
    uint64_t crossings = 0; // voxel crossings (segment, voxel) over all passes
};

VolumeSummary summarizeVolume(const Volume& volume);

// The voxel radiance, W/(m^2 sr m) (Volume::radiance): float32 little-endian, 3 per voxel (RGB
// interleaved), x fastest, then y, then z. Throws std::runtime_error naming the file on failure.
void writeVolumeRaw(const std::string& path, const Volume& volume);

// The sidecar of the raw file `rawFileName`: {"format", "file", "dims", "components",
// "data_type", "byte_order", "order", "quantity", "units", "box": {"centre_m", "axes",
// "half_extent_m"}, "voxel_size_m", "index_to_world", "density_per_m", "passes",
// "photons_per_pass", "photons", "selection", "scene", "deposited_W_per_pass",
// "peak_radiance", "peak_voxel", "lit_voxels"}.
std::string volumeRawJson(const Volume& volume, const VolumeExportInfo& info,
                          const std::string& rawFileName);

} // namespace ls
