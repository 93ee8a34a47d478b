// OpenVDB export of a volume; see volume_vdb.h.
#include "inspect/volume_vdb.h"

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

} // namespace

void writeVolumeVdb(const std::string& path, const Volume& volume, const VolumeExportInfo& info) {
    openvdb::initialize();
    const VolumeFrame frame(info.box, volume);
    // OpenVDB multiplies row vectors (world = index x M), so its matrix is the transpose.
    const std::array<double, 16> m = frame.indexToWorld();
    openvdb::math::Mat4d matrix;
    for (int row = 0; row < 4; ++row) {
        for (int column = 0; column < 4; ++column) {
            matrix(column, row) = m[size_t(4 * row + column)];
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
    const int n = volume.resolution();
    float peak = 0;
    for (int z = 0; z < n; ++z) {
        for (int y = 0; y < n; ++y) {
            for (int x = 0; x < n; ++x) {
                const size_t v = volume.index(x, y, z);
                if (volume.count(v) == 0) {
                    continue;
                }
                const openvdb::Coord ijk(x, y, z);
                const Rgb r = volume.radiance(v);
                densityAccess.setValue(ijk, luminance(r));
                radianceAccess.setValue(ijk, openvdb::Vec3f(r.x, r.y, r.z));
                countAccess.setValue(ijk, float(volume.count(v)));
                peak = std::max(peak, luminance(r));
            }
        }
    }
    const char* radianceUnits = "W/(m^2 sr m)";
    describe(density, "density", radianceUnits, *transform);
    density->setGridClass(openvdb::GRID_FOG_VOLUME);
    density->insertMeta("quantity", openvdb::StringMetadata("luminance (Rec.709 Y) of the "
                                                            "radiance scattered by the medium"));
    density->insertMeta("peak", openvdb::FloatMetadata(peak));
    describe(radiance, "radiance", radianceUnits, *transform);
    radiance->insertMeta("quantity", openvdb::StringMetadata("linear Rec.709 RGB radiance "
                                                             "scattered by the medium"));
    describe(count, "count", "segment crossings over all passes", *transform);

    openvdb::MetaMap file;
    file.insertMeta("lightscope:scene", openvdb::StringMetadata(info.scene));
    file.insertMeta("lightscope:selection", openvdb::StringMetadata(info.selection));
    file.insertMeta("lightscope:passes", openvdb::Int64Metadata(volume.passes()));
    file.insertMeta("lightscope:photons",
                    openvdb::Int64Metadata(int64_t(info.photonsPerPass) * volume.passes()));
    file.insertMeta("lightscope:density_per_m", openvdb::FloatMetadata(info.density));
    file.insertMeta("lightscope:length_unit", openvdb::StringMetadata("m"));
    try {
        openvdb::io::File out(path);
        out.write(openvdb::GridCPtrVec{density, radiance, count}, file);
        out.close();
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": cannot write the VDB file (" + e.what() + ")");
    }
}

} // namespace ls
