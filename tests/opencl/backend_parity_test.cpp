// Parity of the OpenCL backend (on PoCL) with the Embree backend: the same physics within
// statistical error. Per-pass quantities are compared by their means over passes: the backends
// agree when the difference is within 5 standard errors (the error estimated from the spread of
// the passes; with 16 passes per backend a false alarm is about 1 in 10^4 per quantity).
// Quantities: the escaped share, the flux arriving on each object (also under a uniform
// environment), the light-path shares (flux by
// the last event before a segment: L direct, D, G, S, T), a sphere probe's gathered flux, and the
// caustic flux under the glass ball. The SPPM image's mean and 16 x 16 block luminance are
// compared against the spread of two Embree renders with different seeds.
#include "core/units.h"
#include "device/opencl_devices.h"
#include "inspect/probe.h"
#include "scene/demo_scenes.h"
#include "scene/scene_environment.h"
#include "sppm/render_job.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"
#include "trace/embree/cpu_photon_tracer.h"
#include "trace/opencl/opencl_photon_tracer.h"

#include <cmath>
#include <gtest/gtest.h>
#include <map>

namespace ls {
namespace {

constexpr int kPasses = 16;
constexpr uint64_t kPhotonsPerPass = 12'500;
constexpr double kSigmas = 5;

// One value per pass for each named quantity.
using PassSamples = std::map<std::string, std::vector<double>>;

struct MeanAndError {
    double mean = 0, error = 0;
};

MeanAndError meanAndError(const std::vector<double>& v) {
    MeanAndError m;
    for (const double x : v) {
        m.mean += x;
    }
    m.mean /= double(v.size());
    double var = 0;
    for (const double x : v) {
        var += (x - m.mean) * (x - m.mean);
    }
    m.error = std::sqrt(var / double(v.size() - 1) / double(v.size()));
    return m;
}

void expectSameMeans(const PassSamples& embree, const PassSamples& opencl) {
    ASSERT_EQ(embree.size(), opencl.size());
    for (const auto& [name, samples] : embree) {
        const MeanAndError a = meanAndError(samples), b = meanAndError(opencl.at(name));
        const double tolerance = kSigmas * std::hypot(a.error, b.error) + 1e-9;
        EXPECT_NEAR(b.mean, a.mean, tolerance) << name << ": Embree " << a.mean << " +- " << a.error
                                               << ", OpenCL " << b.mean << " +- " << b.error;
    }
}

// Traces the passes and measures each with `measure(batch, samples)`.
template <class Measure> PassSamples measurePasses(PhotonTracer& tracer, Measure&& measure) {
    PassSamples samples;
    SegmentBatch batch;
    for (int p = 0; p < kPasses; ++p) {
        tracer.trace(uint32_t(p), kPhotonsPerPass, batch);
        measure(batch, samples);
    }
    return samples;
}

std::vector<OpenClDevice> firstDevice() {
    std::vector<OpenClDevice> all = enumerateOpenClDevices();
    all.resize(std::min<size_t>(all.size(), 1));
    return all;
}

// Both tracers of one scene.
struct Backends {
    ThreadPool pool{2};
    Accel accel;
    CpuPhotonTracer embree;
    OpenClPhotonTracer opencl;

    explicit Backends(const Scene& scene)
        : accel(scene), embree(accel, pool, {}), opencl(scene, {}, firstDevice()) {}
};

// The pass's escaped share and the flux arriving on each object of `scene`.
void measureObjectFluxes(const Scene& scene, const SegmentBatch& batch, PassSamples& s) {
    const double emitted =
        average(Rgb{float(batch.energy.emitted[0]), float(batch.energy.emitted[1]),
                    float(batch.energy.emitted[2])});
    s["escaped share"].push_back(
        average(Rgb{float(batch.energy.escaped[0]), float(batch.energy.escaped[1]),
                    float(batch.energy.escaped[2])}) /
        emitted);
    std::map<std::string, double> objects;
    for (const Object& o : scene.objects) {
        objects[o.name] = 0;
    }
    batch.forEachSegment([&](const Segment& seg) {
        if (seg.endObject() != kNoId) {
            objects[scene.objects[seg.endObject()].name] += luminance(seg.flux());
        }
    });
    for (const auto& [name, flux] : objects) {
        s["flux onto " + name].push_back(flux);
    }
}

TEST(BackendParity, CornellBoxObjectFluxesLightPathSharesAndProbe) {
    const Scene scene = test::loadBuilt(makeCornellBox(CornellLight::Area), "cornell");
    ASSERT_FALSE(firstDevice().empty());
    Backends backends(scene);
    const auto measure = [&](const SegmentBatch& batch, PassSamples& s) {
        measureObjectFluxes(scene, batch, s);
        std::map<std::string, double> paths;
        for (const char* e : {"L", "D", "G", "S", "T"}) {
            paths[e] = 0;
        }
        batch.forEachSegment([&](const Segment& seg) {
            paths[std::string(1, eventLetter(seg.history().back()))] += luminance(seg.flux());
        });
        double total = 0;
        for (const auto& [e, flux] : paths) {
            total += flux;
        }
        for (const auto& [e, flux] : paths) {
            s["light-path share " + e].push_back(flux / total);
        }
        Probe probe(SphereProbe{{0, 1, 0}, 0.2f}, Selection{}, 16);
        probe.consume(batch, backends.pool);
        double gathered = 0;
        for (uint32_t t = 0; t < probe.layout().texelCount(); ++t) {
            gathered += luminance(probe.texelFlux(t));
        }
        s["probe flux"].push_back(gathered);
    };
    expectSameMeans(measurePasses(backends.embree, measure),
                    measurePasses(backends.opencl, measure));
}

// The Cornell box lit through its open front by a uniform environment of 500 cd/m^2 alone (its
// own light switched off): photons from every direction through the disc over the scene.
TEST(BackendParity, UniformEnvironmentObjectFluxes) {
    Scene scene = test::loadBuilt(makeCornellBox(CornellLight::Area), "cornell");
    for (Material& m : scene.materials) {
        m.emission = {};
    }
    Environment sky;
    sky.map = constantEnvironmentMap({500, 500, 500});
    setEnvironment(scene, sky);
    Backends backends(scene);
    const auto measure = [&](const SegmentBatch& batch, PassSamples& s) {
        measureObjectFluxes(scene, batch, s);
        s["emitted"].push_back(batch.energy.emitted[1]);
    };
    const PassSamples onDevice = measurePasses(backends.opencl, measure);
    EXPECT_GT(meanAndError(onDevice.at("flux onto floor")).mean, 0) << "light enters the box";
    expectSameMeans(measurePasses(backends.embree, measure), onDevice);
}

TEST(BackendParity, GlassBallCausticOnTheFloor) {
    const Scene scene = test::loadBuilt(test::glassSphereOverFloor(), "caustic");
    Backends backends(scene);
    const ObjectId floor = test::objectNamed(scene, "floor");
    const auto measure = [&](const SegmentBatch& batch, PassSamples& s) {
        double caustic = 0, direct = 0;
        batch.forEachSegment([&](const Segment& seg) {
            if (seg.endObject() != floor) {
                return;
            }
            const Vec3 p = seg.end();
            const double y = luminance(seg.flux());
            if (seg.history().back() == Event::Transmission &&
                p.x * p.x + p.z * p.z < 0.28f * 0.28f) {
                caustic += y;
            } else if (seg.interactions() == 0) {
                direct += y;
            }
        });
        s["caustic flux within 0.28 m"].push_back(caustic);
        s["direct flux on the floor"].push_back(direct);
    };
    expectSameMeans(measurePasses(backends.embree, measure),
                    measurePasses(backends.opencl, measure));
}

// Block means (16 x 16 blocks) of an image's luminance.
std::vector<double> blockLuminance(const Image& image) {
    std::vector<double> blocks(16 * 16, 0.0);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            blocks[size_t(y * 16 / image.height) * 16 + size_t(x * 16 / image.width)] +=
                luminance(image.at(x, y));
        }
    }
    for (double& b : blocks) {
        b /= double(image.width * image.height) / 256.0;
    }
    return blocks;
}

double rmsDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double sum = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return std::sqrt(sum / double(a.size()));
}

TEST(BackendParity, SppmImageMeanAndBlockLuminance) {
    const Scene scene = test::loadBuilt(makeCornellBox(CornellLight::Area, 32, 16), "cornell");
    ThreadPool pool(2);
    const auto render = [&](const char* devices, uint64_t seed) {
        RenderSettings settings = test::smallRenderSettings(64, 25'000, seed);
        settings.devices = parseDeviceSpec(devices);
        RenderJob job(scene, settings, pool);
        EXPECT_EQ(job.tracer().fallbackReason, "");
        for (int i = 0; i < 6; ++i) {
            job.iterate();
        }
        return blockLuminance(job.image());
    };
    const std::vector<double> embreeA = render("cpu", 1), embreeB = render("cpu", 2);
    const std::vector<double> opencl = render("opencl:0", 3);
    double meanA = 0, meanCl = 0;
    for (size_t i = 0; i < opencl.size(); ++i) {
        meanA += embreeA[i] / 256, meanCl += opencl[i] / 256;
    }
    // Two Embree renders with different seeds show the noise; the backends may differ by as much.
    const double noise = rmsDifference(embreeA, embreeB);
    ASSERT_GT(noise, 0);
    EXPECT_LT(rmsDifference(embreeA, opencl), 1.5 * noise)
        << "block luminance differs beyond noise";
    EXPECT_NEAR(meanCl / meanA, 1.0, 0.02) << "image mean";
}

} // namespace
} // namespace ls
