// Volume exports read back: the OpenVDB file holds the volume's values at the voxels' world
// positions for a box rotated about an oblique axis; the raw file is the radiance bit for bit and
// its JSON sidecar's numbers agree with it; a box that is not the volume's is refused.
#include "core/units.h"
#include "inspect/json_values.h"
#include "inspect/volume_vdb.h"
#include "support/trace_fixture.h"

#include <bit>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <openvdb/openvdb.h>
#include <unistd.h>

namespace ls {
namespace {

constexpr int kResolution = 32;

// 0.7 rad about (1, 1, 1)/sqrt(3), by Rodrigues' formula: no axis of the box is a world axis.
VolumeBox obliqueBox() {
    const Vec3 k = normalize(Vec3{1, 1, 1});
    const float c = std::cos(0.7f), s = std::sin(0.7f);
    const Vec3 world[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    VolumeBox box;
    box.centre = {0.1f, 1.0f, -0.05f};
    box.halfExtent = {0.8f, 0.9f, 0.7f};
    for (int a = 0; a < 3; ++a) {
        const Vec3 v = world[a];
        box.axes[a] = v * c + cross(k, v) * s + k * (dot(k, v) * (1 - c));
    }
    return box;
}

// A spot light shining down through the box: real photon passes fill part of it.
struct FilledVolume {
    test::TracedScene traced;
    Volume volume;
    static constexpr uint64_t kPhotons = 60'000;

    static Scene scene() {
        GltfBuilder b("spot");
        const int grey = b.addMaterial(MaterialDesc::lambert("grey", {0.5f, 0.5f, 0.5f}));
        b.addMeshNode("floor", mesh::quad({-5, 0, 5}, {10, 0, 0}, {0, 0, -10}), grey);
        b.addSpotLight("spot", {0, 2, 0}, {0, -1, 0}, 50.0f, 0.3f, 0.4f);
        return test::loadBuilt(b, "spot");
    }
    FilledVolume() : traced(scene(), 2), volume(obliqueBox(), {kResolution, 2.0f}, Selection()) {
        SegmentBatch batch;
        for (uint32_t pass = 0; pass < 2; ++pass) {
            traced.tracer.trace(pass, kPhotons, batch);
            volume.consume(batch, traced.pool);
        }
    }
    VolumeExportInfo info() const { return {obliqueBox(), 2.0f, kPhotons, "all photons", "spot"}; }
};

std::filesystem::path tempPath(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("lightscope-volume-export-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir / name;
}

TEST(VolumeExport, VdbHoldsTheVoxelValuesAtTheirWorldPositions) {
    const FilledVolume f;
    const std::string path = tempPath("spot.vdb").string();
    writeVolumeVdb(path, f.volume, f.info());

    openvdb::initialize();
    openvdb::io::File file(path);
    file.open();
    const openvdb::MetaMap::Ptr meta = file.getMetadata();
    EXPECT_EQ(meta->metaValue<int64_t>("lightscope:passes"), 2);
    EXPECT_EQ(meta->metaValue<int64_t>("lightscope:photons"), int64_t(2 * FilledVolume::kPhotons));
    const auto density = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("density"));
    const auto radiance = openvdb::gridPtrCast<openvdb::Vec3fGrid>(file.readGrid("radiance"));
    const auto count = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("count"));
    file.close();
    ASSERT_TRUE(density && radiance && count);
    EXPECT_EQ(density->getGridClass(), openvdb::GRID_FOG_VOLUME);
    EXPECT_EQ(density->metaValue<std::string>("units"), "W/(m^2 sr m)");
    EXPECT_EQ(radiance->metaValue<std::string>("units"), "W/(m^2 sr m)");

    size_t lit = 0;
    float worstPosition = 0;
    const auto densityAccess = density->getConstAccessor();
    const auto radianceAccess = radiance->getConstAccessor();
    const auto countAccess = count->getConstAccessor();
    for (int z = 0; z < kResolution; ++z) {
        for (int y = 0; y < kResolution; ++y) {
            for (int x = 0; x < kResolution; ++x) {
                const size_t v = f.volume.index(x, y, z);
                const openvdb::Coord ijk(x, y, z);
                const Rgb r = f.volume.radiance(v);
                ASSERT_EQ(countAccess.getValue(ijk), float(f.volume.count(v)));
                ASSERT_EQ(densityAccess.getValue(ijk), luminance(r));
                const openvdb::Vec3f rv = radianceAccess.getValue(ijk);
                ASSERT_EQ(rv.x(), r.x);
                ASSERT_EQ(rv.y(), r.y);
                ASSERT_EQ(rv.z(), r.z);
                lit += f.volume.count(v) > 0 ? 1 : 0;
                // The grid transform puts the voxel where the volume does, and back.
                const openvdb::Vec3d w = density->transform().indexToWorld(ijk);
                const Vec3 c = f.volume.voxelCentre(x, y, z);
                worstPosition = std::max(
                    worstPosition, length(Vec3{float(w.x()), float(w.y()), float(w.z())} - c));
                ASSERT_EQ(density->transform().worldToIndexCellCentered({c.x, c.y, c.z}), ijk);
            }
        }
    }
    EXPECT_LT(worstPosition, 1e-5f) << "m";
    EXPECT_GT(lit, 500u) << "the spot light's cone crosses the box";
    EXPECT_EQ(density->activeVoxelCount(), openvdb::Index64(lit)) << "only lit voxels are stored";
}

TEST(VolumeExport, RawFileIsTheRadianceAndTheSidecarAgreesWithIt) {
    const FilledVolume f;
    const std::string raw = tempPath("spot.raw").string();
    writeVolumeRaw(raw, f.volume);
    std::ifstream in(raw, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in),
                                  std::istreambuf_iterator<char>()};
    const size_t voxels = size_t(kResolution) * kResolution * kResolution;
    ASSERT_EQ(bytes.size(), voxels * 3 * 4);
    const auto value = [&](size_t i) {
        uint32_t le = 0;
        for (int b = 3; b >= 0; --b) {
            le = (le << 8) | uint8_t(bytes[4 * i + size_t(b)]);
        }
        return std::bit_cast<float>(le);
    };
    double sum = 0;
    float peak = 0;
    for (size_t v = 0; v < voxels; ++v) {
        const Rgb r = f.volume.radiance(v);
        ASSERT_EQ(value(3 * v), r.x);
        ASSERT_EQ(value(3 * v + 1), r.y);
        ASSERT_EQ(value(3 * v + 2), r.z);
        sum += double(value(3 * v + 1));
        peak = std::max(peak, luminance(r));
    }

    const auto json = nlohmann::json::parse(volumeRawJson(f.volume, f.info(), "spot.raw"));
    EXPECT_EQ(json["file"], "spot.raw");
    EXPECT_EQ(json["dims"], nlohmann::json::array({kResolution, kResolution, kResolution}));
    EXPECT_EQ(json["units"]["radiance"], "W/(m^2 sr m)");
    EXPECT_EQ(json["passes"], 2);
    EXPECT_EQ(json["photons"], 2 * FilledVolume::kPhotons);
    EXPECT_EQ(json["box"]["axes"][1], jsonVec(obliqueBox().axes[1]));
    // deposit = radiance x 4 pi x voxel volume per pass, summed over the voxels.
    const VolumeFrame frame(obliqueBox(), f.volume);
    const double deposited = sum * 4 * kPi * frame.voxelVolume();
    EXPECT_NEAR(json["deposited_W_per_pass"][1].get<double>() / deposited, 1.0, 1e-5);
    EXPECT_EQ(json["peak_radiance"].get<double>(), jsonNumber(peak));
    // index_to_world maps voxel indices to the voxel centres.
    const auto& m = json["index_to_world"];
    const int i = 3, j = 17, k = 29;
    const Vec3 c = f.volume.voxelCentre(i, j, k);
    for (int row = 0; row < 3; ++row) {
        const double w = m[row][0].get<double>() * i + m[row][1].get<double>() * j +
                         m[row][2].get<double>() * k + m[row][3].get<double>();
        EXPECT_NEAR(w, c[row], 1e-5) << "row " << row;
    }
}

TEST(VolumeExport, RefusesABoxThatIsNotTheVolumes) {
    const VolumeBox box = obliqueBox();
    const Volume volume(box, {kResolution, 1.0f}, Selection());
    VolumeBox moved = box;
    moved.centre.x += 0.01f;
    EXPECT_THROW(VolumeFrame(moved, volume), std::invalid_argument);
    VolumeBox turned = box;
    std::swap(turned.axes[0], turned.axes[1]);
    EXPECT_THROW(
        writeVolumeVdb(tempPath("x.vdb").string(), volume, {turned, 1.0f, 1, "all", "test"}),
        std::invalid_argument);
    EXPECT_NO_THROW(VolumeFrame(box, volume));
}

TEST(VolumeFrame, CrossesOnlySegmentsThatEnterTheBox) {
    const VolumeBox box = obliqueBox();
    const VolumeFrame frame(box, Volume(box, {kResolution, 1.0f}, Selection()));
    EXPECT_TRUE(frame.crosses(box.centre - Vec3{3, 0, 0}, box.centre + Vec3{3, 0, 0}));
    EXPECT_TRUE(frame.crosses(box.centre, box.centre + Vec3{0.01f, 0, 0})) << "inside";
    // Just outside a face along axis 0, running parallel to it.
    const Vec3 out = box.centre + box.axes[0] * (box.halfExtent.x + 0.01f);
    EXPECT_FALSE(frame.crosses(out - box.axes[1] * 3.0f, out + box.axes[1] * 3.0f));
    EXPECT_FALSE(frame.crosses({5, 5, 5}, {6, 6, 6}));
    const Vec3 g = frame.toGrid(box.centre);
    EXPECT_NEAR(g.x, kResolution / 2.0f, 1e-4f);
    EXPECT_NEAR(length(frame.toWorld(g) - box.centre), 0.0f, 1e-5f);
}

} // namespace
} // namespace ls
