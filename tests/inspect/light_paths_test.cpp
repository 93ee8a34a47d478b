// Light-path clustering on a scene built for it: a point lamp whose direct light cannot reach
// the probe (a black shade hangs below it) lights a vertical mirror, which throws the light onto
// the floor where the probe sits, and a dim grey wall on the other side adds diffuse light.
#include "inspect/light_paths.h"
#include "inspect/probe_export.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

class LightPathsTest : public ::testing::Test {
protected:
    static GltfBuilder scene() {
        GltfBuilder b("mirror and lamp");
        const int black = b.addMaterial(MaterialDesc::lambert("black", {0, 0, 0}));
        const int grey = b.addMaterial(MaterialDesc::lambert("grey", {0.2f, 0.2f, 0.2f}));
        const int mirror = b.addMaterial(MaterialDesc::mirror("mirror"));
        b.addMeshNode("floor", mesh::quad({-3, 0, 3}, {6, 0, 0}, {0, 0, -6}), black);
        b.addMeshNode("shade", mesh::quad({-0.15f, 0.9f, -0.15f}, {0.3f, 0, 0}, {0, 0, 0.3f}),
                      black);
        b.addMeshNode("mirror", mesh::quad({-1, 0.3f, 1}, {0, 0, -2}, {0, 2, 0}),
                      mirror);                                                        // faces +x
        b.addMeshNode("wall", mesh::quad({1, 0.3f, -1}, {0, 0, 2}, {0, 2, 0}), grey); // faces -x
        b.addPointLight("lamp", {0, 1, 0}, 20.0f);
        return b;
    }

    void SetUp() override {
        traced_ =
            std::make_unique<test::TracedScene>(test::loadBuilt(scene(), "mirror and lamp"), 2);
        probe_ = std::make_unique<Probe>(SphereProbe{{0, 0.12f, 0}, 0.1f}, Selection(), 32);
        SegmentBatch batch;
        for (uint32_t pass = 0; pass < 4; ++pass) {
            traced_->tracer.trace(pass, 500'000, batch);
            probe_->consume(batch, traced_->pool);
        }
    }

    std::unique_ptr<test::TracedScene> traced_;
    std::unique_ptr<Probe> probe_;
};

TEST_F(LightPathsTest, TopPathIsLampMirrorProbeAndStartsOnRealSurfaces) {
    const auto paths = clusterLightPaths(*probe_, {ClusterBy::Interaction, 0.1f});
    ASSERT_FALSE(paths.empty());
    const LightPath& top = paths.front();
    EXPECT_GT(top.share, 0.5f) << "most of the probe's light comes off the mirror";
    ASSERT_EQ(top.points.size(), 3u) << "lamp -> mirror -> probe";
    EXPECT_EQ(top.points[0].event, Event::Emission);
    EXPECT_NEAR(length(top.points[0].position - Vec3{0, 1, 0}), 0.0f, 1e-5f);
    EXPECT_EQ(top.points[1].event, Event::Specular);
    EXPECT_NEAR(top.points[1].position.x, -1.0f, 1e-3f) << "snapped onto the mirror";
    EXPECT_EQ(traced_->scene.lights[top.light].name, "lamp");
    EXPECT_EQ(top.segmentChroma.size(), 2u);
    float shares = 0;
    for (const LightPath& p : paths) {
        shares += p.share;
        EXPECT_GE(p.share, 0.1f);
        for (size_t i = 0; i + 1 < p.points.size(); ++i) {
            // Every point but the probe centre is a real interaction or the lamp.
            if (p.points[i].event != Event::Emission) {
                EXPECT_NE(p.points[i].object, kNoId);
            }
        }
    }
    EXPECT_LE(shares, 1.0f + 1e-5f);
}

TEST_F(LightPathsTest, ByObjectNamesTheMirrorAndEpsilonDropsWeakPaths) {
    const auto byObject = clusterLightPaths(*probe_, {ClusterBy::Object, 0.05f});
    ASSERT_FALSE(byObject.empty());
    EXPECT_EQ(traced_->scene.objects[byObject.front().points[1].object].name, "mirror");
    bool wall = false;
    for (const LightPath& p : byObject) {
        for (const LightPathPoint& q : p.points) {
            wall = wall || (q.object != kNoId && traced_->scene.objects[q.object].name == "wall");
        }
    }
    EXPECT_TRUE(wall) << "the dim wall's diffuse light is a path at epsilon 0.05";
    const auto strict = clusterLightPaths(*probe_, {ClusterBy::Object, 0.5f});
    ASSERT_EQ(strict.size(), 1u);
    EXPECT_LT(strict.size(), byObject.size());
    EXPECT_THROW(clusterLightPaths(*probe_, {ClusterBy::Object, 1.0f}), std::invalid_argument);
}

ObjectId objectNamed(const Scene& scene, const std::string& name) {
    for (ObjectId id = 0; id < scene.objects.size(); ++id) {
        if (scene.objects[id].name == name) {
            return id;
        }
    }
    ADD_FAILURE() << "no object " << name;
    return kNoId;
}

TEST_F(LightPathsTest, DescriptionsNameTheLightEvenPastTheStoredInteractions) {
    const Scene& scene = traced_->scene;
    const ObjectId mirror = objectNamed(scene, "mirror"), wall = objectNamed(scene, "wall");
    LightPath path;
    path.share = 0.3f;
    path.light = 0;
    path.points = {{{-1, 1, 0}, Event::Emission, kNoId},
                   {{-1, 1, 0}, Event::Specular, mirror},
                   {{0, 0.12f, 0}, Event::None, kNoId}};
    EXPECT_EQ(describeLightPath(path, scene), "30 % lamp \u2192 mirror (S) \u2192 probe");
    // Three stored interactions, none of them the emission: the light is named before "…".
    path.points = {{{-1, 1, 0}, Event::Specular, mirror},
                   {{1, 1, 0}, Event::Diffuse, wall},
                   {{-1, 0.5f, 0}, Event::Specular, mirror},
                   {{0, 0.12f, 0}, Event::None, kNoId}};
    EXPECT_EQ(describeLightPath(path, scene),
              "30 % lamp \u2192 \u2026 \u2192 mirror (S) \u2192 wall (D) \u2192 mirror (S) "
              "\u2192 probe");
    path.light = kNoId;
    EXPECT_EQ(describeLightPath(path, scene).rfind("30 % several lights \u2192 \u2026 \u2192 ", 0),
              0u);
}

} // namespace
} // namespace ls
