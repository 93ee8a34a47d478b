// The OpenVDB module: writes a volume's grids (see volume_vdb_module.h). Built as a shared module
// on its own; it uses no engine code.
#include "inspect/volume_vdb_module.h"

#include <openvdb/openvdb.h>
#include <stdexcept>

namespace ls {

namespace {

template <class GridPtr>
void describe(GridPtr& grid, const char* name, const char* units,
              const openvdb::math::Transform& transform) {
    grid->setName(name);
    grid->setTransform(transform.copy());
    grid->setSaveFloatAsHalf(false);
    grid->insertMeta("units", openvdb::StringMetadata(units));
}

void writeVdb(const std::string& path, const VdbVolume& volume) {
    openvdb::initialize();
    // OpenVDB multiplies row vectors (world = index x M), so its matrix is the transpose.
    openvdb::math::Mat4d matrix;
    for (int row = 0; row < 4; ++row) {
        for (int column = 0; column < 4; ++column) {
            matrix(column, row) = volume.indexToWorld[size_t(4 * row + column)];
        }
    }
    const openvdb::math::Transform::Ptr transform =
        openvdb::math::Transform::createLinearTransform(matrix);

    openvdb::FloatGrid::Ptr density = openvdb::FloatGrid::create(0.0f);
    openvdb::Vec3fGrid::Ptr radiance = openvdb::Vec3fGrid::create(openvdb::Vec3f(0.0f));
    openvdb::FloatGrid::Ptr count = openvdb::FloatGrid::create(0.0f);
    auto densityAccess = density->getAccessor();
    auto radianceAccess = radiance->getAccessor();
    auto countAccess = count->getAccessor();
    for (const VdbVoxel& v : volume.voxels) {
        const openvdb::Coord ijk(v.x, v.y, v.z);
        densityAccess.setValue(ijk, v.density);
        radianceAccess.setValue(ijk, openvdb::Vec3f(v.radiance[0], v.radiance[1], v.radiance[2]));
        countAccess.setValue(ijk, v.count);
    }
    const char* radianceUnits = "W/(m^2 sr m)";
    describe(density, "density", radianceUnits, *transform);
    density->setGridClass(openvdb::GRID_FOG_VOLUME);
    density->insertMeta("quantity", openvdb::StringMetadata("luminance (Rec.709 Y) of the "
                                                            "radiance scattered by the medium"));
    density->insertMeta("peak", openvdb::FloatMetadata(volume.peakDensity));
    describe(radiance, "radiance", radianceUnits, *transform);
    radiance->insertMeta("quantity", openvdb::StringMetadata("linear Rec.709 RGB radiance "
                                                             "scattered by the medium"));
    describe(count, "count", "segment crossings over all passes", *transform);

    openvdb::MetaMap file;
    file.insertMeta("lightscope:scene", openvdb::StringMetadata(volume.scene));
    file.insertMeta("lightscope:selection", openvdb::StringMetadata(volume.selection));
    file.insertMeta("lightscope:passes", openvdb::Int64Metadata(volume.passes));
    file.insertMeta("lightscope:photons", openvdb::Int64Metadata(volume.photons));
    file.insertMeta("lightscope:density_per_m", openvdb::FloatMetadata(volume.densityPerMetre));
    file.insertMeta("lightscope:length_unit", openvdb::StringMetadata("m"));
    try {
        openvdb::io::File out(path);
        out.write(openvdb::GridCPtrVec{density, radiance, count}, file);
        out.close();
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": cannot write the VDB file (" + e.what() + ")");
    }
}

const VolumeVdbModule kModule{kVolumeVdbAbi, writeVdb};

} // namespace

} // namespace ls

extern "C" const ls::VolumeVdbModule* lightscope_volume_vdb_module() {
    return &ls::kModule;
}
