// LiveSession: scene edits (transforms move geometry and turn normals, materials' core and
// extension factors change, bad values are refused naming the field), tools fed by every pass, and
// a camera change that keeps the photon passes.
#include "scene/demo_scenes.h"
#include "session/live_session.h"
#include "support/trace_fixture.h"

#include <cmath>
#include <gtest/gtest.h>

namespace ls {
namespace {

const Scene& demo() {
    static const Scene scene = test::loadBuilt(makeCornellBox(CornellLight::Point, 16, 8), "demo");
    return scene;
}

ObjectId objectNamed(const Scene& scene, const std::string& name) {
    for (ObjectId o = 0; o < scene.objects.size(); ++o) {
        if (scene.objects[o].name == name) {
            return o;
        }
    }
    return kNoId;
}

TEST(SceneEdits, TransformMovesPositionsAndRotatesNormals) {
    const ObjectId floor = objectNamed(demo(), "floor");
    ASSERT_NE(floor, kNoId);
    ObjectTransformEdit t;
    t.object = floor;
    // 90 degrees about +X (column-major), then up by 0.5 m: the floor's +Y normal becomes +Z.
    const float m[16] = {1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0.5f, 0, 1};
    std::copy(m, m + 16, t.matrix);
    const Scene edited = editedScene(demo(), {{t}, {}, {}});
    const Shape& before = demo().shapes[demo().objects[floor].shapes[0]];
    const Shape& after = edited.shapes[edited.objects[floor].shapes[0]];
    for (size_t i = 0; i < before.positions.size(); ++i) {
        const Vec3 p = before.positions[i];
        EXPECT_NEAR(after.positions[i].x, p.x, 1e-6f);
        EXPECT_NEAR(after.positions[i].y, -p.z + 0.5f, 1e-6f);
        EXPECT_NEAR(after.positions[i].z, p.y, 1e-6f);
        EXPECT_NEAR(after.normals[i].z, before.normals[i].y, 1e-6f);
    }
    EXPECT_LT(edited.bounds.lo.y, demo().bounds.lo.y + 1e-3f); // the floor now spans -0.5..1.5
}

TEST(SceneEdits, BadValuesAreRefusedNamingTheField) {
    MaterialEdit rough;
    rough.material = 0;
    rough.roughness = 1.5f;
    try {
        editedScene(demo(), {{}, {rough}, {}});
        FAIL() << "roughness 1.5 accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("materials.roughness"), std::string::npos);
    }
    ObjectTransformEdit singular;
    singular.object = 0;
    std::fill(singular.matrix, singular.matrix + 15, 0.0f);
    EXPECT_THROW(editedScene(demo(), {{singular}, {}, {}}), std::invalid_argument);
    LightEdit unknown;
    unknown.light = 99;
    EXPECT_THROW(editedScene(demo(), {{}, {}, {unknown}}), std::invalid_argument);
}

// The glTF extensions' factors are edited like the core ones, each checked by its own name; a
// refused edit leaves the scene as it was (editedScene works on a copy).
TEST(SceneEdits, MaterialExtensionFactorsAreEditedAndCheckedByName) {
    MaterialEdit coat;
    coat.material = 0;
    coat.specular = 0.25f;
    coat.specularColor = Rgb{1, 0.5f, 0.25f};
    coat.clearcoat = 0.75f;
    coat.clearcoatRoughness = 0.125f;
    coat.anisotropyStrength = 0.5f;
    coat.anisotropyRotation = 1.25f;
    coat.attenuation = Rgb{2, 3, 4};
    const Material& m = editedScene(demo(), {{}, {coat}, {}}).materials[0];
    EXPECT_EQ(m.specular, 0.25f);
    EXPECT_EQ(m.specularColor.z, 0.25f);
    EXPECT_EQ(m.clearcoat, 0.75f);
    EXPECT_EQ(m.clearcoatRoughness, 0.125f);
    EXPECT_EQ(m.anisotropyStrength, 0.5f);
    EXPECT_EQ(m.anisotropyRotation, 1.25f);
    EXPECT_EQ(m.attenuation.y, 3.0f);
    EXPECT_EQ(m.baseColor.x, demo().materials[0].baseColor.x) << "fields not named stay";
    const auto refused = [](void (*change)(MaterialEdit&), const char* field) {
        MaterialEdit edit;
        change(edit);
        try {
            editedScene(demo(), {{}, {edit}, {}});
            ADD_FAILURE() << field << " accepted";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
        }
    };
    refused([](MaterialEdit& e) { e.clearcoat = 1.5f; }, "materials.clearcoat");
    refused([](MaterialEdit& e) { e.clearcoatRoughness = -0.1f; }, "materials.clearcoat_roughness");
    refused([](MaterialEdit& e) { e.anisotropyRotation = std::nanf(""); },
            "materials.anisotropy_rotation_radians");
    refused([](MaterialEdit& e) { e.attenuation = Rgb{-1, 0, 0}; }, "materials.attenuation");
    refused([](MaterialEdit& e) { e.specularColor = Rgb{1e3f, 0, 0}; }, "materials.specular_color");
}

TEST(SceneEdits, LightIntensityAndColourScaleThePhotonPower) {
    LightEdit doubled;
    doubled.light = 0;
    doubled.intensity = 2 * maxComponent(demo().lights[0].intensity);
    doubled.colour = Rgb{1, 0.5f, 0.25f};
    const Scene edited = editedScene(demo(), {{}, {}, {doubled}});
    const Rgb i = edited.lights[0].intensity;
    EXPECT_FLOAT_EQ(i.x, 2 * 1.0625f);
    EXPECT_FLOAT_EQ(i.y, 1.0625f);
    EXPECT_FLOAT_EQ(i.z, 0.5f * 1.0625f);
}

TEST(LiveSession, ToolsAccumulateEveryPassAndACameraChangeKeepsThePasses) {
    ThreadPool pool(2);
    RenderSettings settings;
    settings.sppm.width = settings.sppm.height = 16;
    settings.photonsPerIteration = 5000;
    LiveSession live(demo(), settings, std::nullopt, pool);
    const uint32_t probe =
        live.addTool(ProbeDefinition{SphereProbe{{0, 1, 0}, 0.2f}, Selection(), 8});
    for (int i = 0; i < 3; ++i) {
        live.trace();
        live.consume();
    }
    EXPECT_EQ(live.pass(), 3u);
    EXPECT_EQ(live.probe(probe)->passes(), 3);
    EXPECT_EQ(live.probe(probe)->photonsEmitted(), 15000u);
    Camera moved = live.camera();
    moved.position.z += 0.5f;
    live.setCamera(moved, LiveSession::FirstLook::Full);
    EXPECT_EQ(live.renderer().iterations(), 1); // the last pass gathered again for the new view
    EXPECT_EQ(live.pass(), 3u);                 // and the tools keep what they have
    EXPECT_EQ(live.probe(probe)->passes(), 3);
    EXPECT_TRUE(live.removeTool(probe));
    EXPECT_EQ(live.probe(probe), nullptr);
    EXPECT_FALSE(live.removeTool(probe));
}

// A camera change's preview: the new view at once, in blocks of kPreviewStride pixels, as bright
// as the same pass gathered in full; and it accumulates nothing, so the view's iterations after
// it are bit for bit those of a change with no first look.
TEST(LiveSession, APreviewShowsTheNewViewAtOnceAndChangesNoIteration) {
    ThreadPool pool(2);
    RenderSettings settings;
    settings.sppm.width = settings.sppm.height = 64;
    settings.photonsPerIteration = 20000;
    LiveSession previewed(demo(), settings, std::nullopt, pool);
    LiveSession full(demo(), settings, std::nullopt, pool);
    LiveSession none(demo(), settings, std::nullopt, pool);
    Camera moved = previewed.camera();
    moved.position.z += 0.5f;
    const auto pass = [](LiveSession& live) {
        live.trace();
        live.consume();
    };
    for (LiveSession* live : {&previewed, &full, &none}) {
        pass(*live);
    }
    previewed.setCamera(moved, LiveSession::FirstLook::Preview);
    full.setCamera(moved, LiveSession::FirstLook::Full);
    none.setCamera(moved, LiveSession::FirstLook::None);

    EXPECT_EQ(previewed.renderer().iterations(), 0);
    const Image preview = previewed.renderer().image();
    ASSERT_EQ(preview.width, 64);
    constexpr int s = LiveSession::kPreviewStride;
    int varying = 0;
    double previewSum = 0, fullSum = 0;
    const Image gathered = full.renderer().image();
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const Rgb c = preview.at(x, y), corner = preview.at(x - x % s, y - y % s);
            varying += c.x != corner.x || c.y != corner.y || c.z != corner.z;
            previewSum += luminance(c);
            fullSum += luminance(gathered.at(x, y));
        }
    }
    EXPECT_EQ(varying, 0) << "a preview pixel covers a block of " << s << " x " << s;
    ASSERT_GT(fullSum, 0);
    // 256 preview pixels against 4,096: the same photons, seen at a sixteenth of the points.
    EXPECT_NEAR(previewSum / fullSum, 1.0, 0.1);
    EXPECT_EQ(none.renderer().image().data, std::vector<float>(preview.data.size(), 0.0f));

    for (int i = 0; i < 2; ++i) {
        pass(previewed);
        pass(none);
    }
    EXPECT_EQ(previewed.renderer().iterations(), 2);
    EXPECT_TRUE(previewed.renderer().image().data == none.renderer().image().data)
        << "the preview changed the view's iterations";
}

} // namespace
} // namespace ls
