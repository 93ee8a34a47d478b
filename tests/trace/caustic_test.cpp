// Caustic of a glass ball lens (see test_scenes.h for the focal geometry): the floor irradiance in
// a small disc below the sphere is many times the unshadowed direct value I / h^2, and the photons
// that make it came through the glass: their histories end in T (refraction out) then D (floor).
#include "core/units.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

using Geometry = test::GlassSphereOverFloor;

TEST(Caustic, GlassSphereFocusesLightOnTheFloorThroughTransmission) {
    test::TracedScene traced(test::loadBuilt(test::glassSphereOverFloor(), "glass sphere"), 2);
    const ObjectId floor = test::objectNamed(traced.scene, "floor");
    constexpr double kDisc = 0.05; // m
    constexpr int kPasses = 4;
    double flux = 0, fluxEndingTD = 0, fluxLTTD = 0;
    uint64_t photons = 0;
    traced.traceSegments(kPasses, 1'000'000, [&](const Segment& s) {
        const Vec3 p = s.end();
        if (s.endObject() != floor || p.x * p.x + p.z * p.z > kDisc * kDisc) {
            return;
        }
        const double f = average(s.flux());
        const std::string events = s.endVertex().history.toString();
        flux += f;
        ++photons;
        if (events.size() >= 2 && events.substr(events.size() - 2) == "TD") {
            fluxEndingTD += f;
        }
        if (events == "LTTD") {
            fluxLTTD += f;
        }
    });
    const double unshadowed =
        Geometry::kIntensityCd / kLumensPerWatt / (Geometry::kLight.y * Geometry::kLight.y);
    const double caustic = flux / kPasses / (kPi * kDisc * kDisc);
    EXPECT_GT(photons, 10000u);
    // Ray optics (test_scenes.h) put half the refracted flux, about 0.09 I/683 W, within 5 cm:
    // about 100 times the unshadowed value. A wrong refraction (e.g. an inverted ior) spreads it.
    EXPECT_GT(caustic, 30.0 * unshadowed)
        << "caustic " << caustic << " W/m^2, unshadowed " << unshadowed;
    EXPECT_GT(fluxEndingTD / flux, 0.99);
    EXPECT_GT(fluxLTTD / flux, 0.8) << "most of the caustic is two refractions then the floor";
}

} // namespace
} // namespace ls
