// OpenVDB export of a volume through the OpenVDB module, loaded on first use; see volume_vdb.h.
#include "inspect/volume_vdb.h"

#include "core/loadable_module.h"
#include "inspect/volume_vdb_module.h"

#include <algorithm>

namespace ls {

void writeVolumeVdb(const std::string& path, const Volume& volume, const VolumeExportInfo& info) {
    VdbVolume out;
    out.indexToWorld = VolumeFrame(info.box, volume).indexToWorld();
    const int n = volume.resolution();
    for (int z = 0; z < n; ++z) {
        for (int y = 0; y < n; ++y) {
            for (int x = 0; x < n; ++x) {
                const size_t v = volume.index(x, y, z);
                if (volume.count(v) == 0) {
                    continue;
                }
                const Rgb r = volume.radiance(v);
                out.voxels.push_back(
                    {x, y, z, luminance(r), {r.x, r.y, r.z}, float(volume.count(v))});
                out.peakDensity = std::max(out.peakDensity, luminance(r));
            }
        }
    }
    out.scene = info.scene;
    out.selection = info.selection;
    out.passes = int64_t(volume.passes());
    out.photons = int64_t(info.photonsPerPass) * int64_t(volume.passes());
    out.densityPerMetre = info.density;
    static const VolumeVdbModule& module =
        loadModule<VolumeVdbModule>(LIGHTSCOPE_VOLUME_VDB_MODULE, kVolumeVdbEntry, kVolumeVdbAbi);
    module.write(path, out);
}

} // namespace ls
