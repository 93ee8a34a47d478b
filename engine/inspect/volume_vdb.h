// The volume as an OpenVDB file that Blender and Houdini open: float grids placed in world space by
// an affine transform from the (possibly rotated) box. OpenVDB itself is in a module loaded when
// the first file is written (volume_vdb_module.h); this header names none of its types.
#pragma once

#include "inspect/volume_export.h"

#include <string>

namespace ls {

// Writes three grids, each holding only the voxels some selected segment crossed:
//   "density"  FloatGrid (fog volume): luminance of the voxel radiance, W/(m^2 sr m)
//   "radiance" Vec3fGrid: linear Rec.709 RGB voxel radiance, W/(m^2 sr m)
//   "count"    FloatGrid: segment crossings of the voxel over all passes
// with a "units" string on each grid and the run's details (passes, photons, density, selection,
// scene) in the file metadata. Throws std::runtime_error naming the file on failure.
void writeVolumeVdb(const std::string& path, const Volume& volume, const VolumeExportInfo& info);

} // namespace ls
