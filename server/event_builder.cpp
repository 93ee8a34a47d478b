// Event construction; see event_builder.h.
#include "server/event_builder.h"

#include "core/units.h"
#include "falsecolour/false_colour.h"
#include "image/display_mapping.h"
#include "image/image_codec.h"
#include "inspect/light_paths.h"
#include "inspect/probe_export.h"
#include "inspect/spherical_plot.h"
#include "server/api_error.h"
#include "server/convert.h"

#include <algorithm>
#include <cmath>
#include <zlib.h>

namespace ls::server {

namespace {

constexpr float kLog8Stops = 16; // the stream's volume encoding spans 2^-16 .. 1 of the maximum

// The subscription's enums as the engine's, defaults filled in; throws for unknown values.
struct FrameChoice {
    bool falseColour;
    ImageEncoding encoding;
    FalseColourQuantity quantity;
    ColourMapId map;
};

FrameChoice frameChoice(const pb::FrameSubscription& f) {
    return {falseColourFromProto(f.kind(), "frames.kind"),
            encodingFromProto(f.encoding(), "frames.encoding"),
            quantityFromProto(f.quantity(), "frames.quantity"),
            colourMapFromProto(f.colour_map(), "frames.colour_map")};
}

std::string compress(const std::string& raw) {
    uLongf size = compressBound(uLong(raw.size()));
    std::string out(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                  reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 1) != Z_OK) {
        throw std::runtime_error("zlib compression failed");
    }
    out.resize(size);
    return out;
}

} // namespace

bool isFalseColour(const pb::FrameSubscription& f) {
    return f.kind() == pb::FRAME_KIND_FALSE_COLOUR;
}

void validateFrameSubscription(const pb::FrameSubscription& f) {
    const FrameChoice choice = frameChoice(f);
    if (!std::isfinite(f.max_rate_hz()) || f.max_rate_hz() < 0) {
        throw invalidArgument("frames.max_rate_hz", "must be a finite number >= 0");
    }
    if (!std::isfinite(f.exposure_ev())) {
        throw invalidArgument("frames.exposure_ev", "must be a finite number");
    }
    if (choice.falseColour && (f.range_min() != 0 || f.range_max() != 0)) {
        FalseColourScale s{f.logarithmic(), f.range_min(), f.range_max(), int(f.bands())};
        try {
            s.validate();
        } catch (const std::invalid_argument& e) {
            throw invalidArgument("frames.range_min", e.what());
        }
    }
}

FrameSource frameSource(const LiveSession& live, const pb::FrameSubscription& f) {
    const FrameChoice choice = frameChoice(f);
    const bool illuminance =
        choice.falseColour && choice.quantity == FalseColourQuantity::Illuminance;
    return {illuminance ? live.renderer().irradiance() : live.renderer().image(),
            uint64_t(live.renderer().iterations())};
}

pb::Frame buildFrame(FrameSource source, const pb::FrameSubscription& f) {
    const FrameChoice choice = frameChoice(f);
    pb::Frame frame;
    frame.set_iteration(source.iteration);
    frame.set_encoding(toProto(choice.encoding));
    frame.set_kind(choice.falseColour ? pb::FRAME_KIND_FALSE_COLOUR : pb::FRAME_KIND_BEAUTY);
    Image image;
    ToneMap toneMap;
    if (choice.falseColour) {
        const Image small =
            resizeToFit(std::move(source.image), int(f.max_width()), int(f.max_height()));
        const std::vector<float> values = falseColourValues(small, choice.quantity);
        FalseColourScale scale{f.logarithmic(), f.range_min(), f.range_max(), int(f.bands())};
        if (f.range_min() == 0 && f.range_max() == 0) {
            scale = automaticScale(values, f.logarithmic(), int(f.bands()));
        }
        FalseColourImage fc = applyFalseColour(values, small.width, small.height, choice.map, scale,
                                               unitOf(choice.quantity));
        image = std::move(fc.image);
        toneMap.exposure = kFalseColourPngExposure;
        frame.set_unit(unitOf(choice.quantity));
        frame.set_range_min(fc.legend.scale.min);
        frame.set_range_max(fc.legend.scale.max);
        // 256 colours from range_min to range_max, 8-bit sRGB, encoded as the frame's PNG is.
        std::vector<float> stops(256);
        for (int i = 0; i < 256; ++i) {
            stops[size_t(i)] = fc.legend.scale.denormalise((float(i) + 0.5f) / 256.0f);
        }
        FalseColourScale continuous = fc.legend.scale;
        continuous.contourBands = 0;
        const Image bar = applyFalseColour(stops, 256, 1, choice.map, continuous).image;
        const std::vector<float> display = displayEncode(bar.data, toneMap);
        std::string rgb(display.size(), '\0');
        for (size_t i = 0; i < display.size(); ++i) {
            rgb[i] = char(uint8_t(std::lround(display[i] * 255.0f)));
        }
        frame.set_legend_rgb(rgb);
        for (const LegendMark& t : fc.legend.ticks) {
            frame.add_ticks(t.value);
        }
    } else {
        image = resizeToFit(std::move(source.image), int(f.max_width()), int(f.max_height()));
        toneMap.exposure = f.fixed_exposure() ? f.exposure_ev() : automaticExposure(image);
    }
    frame.set_width(uint32_t(image.width));
    frame.set_height(uint32_t(image.height));
    frame.set_data(encodeImage(image, choice.encoding, toneMap));
    return frame;
}

std::optional<ProbeSource> probeSource(const LiveSession& live, uint32_t id) {
    const Probe* probe = live.probe(id);
    if (!probe) {
        return std::nullopt;
    }
    return ProbeSource{id, live.pass(), *probe, live.sharedScene()};
}

pb::ProbeUpdate buildProbeUpdate(const ProbeSource& source, const pb::ProbeSubscription& options,
                                 Precision precision) {
    const Probe& probe = source.probe;
    pb::ProbeUpdate u;
    u.set_tool_id(source.id);
    u.set_iteration(source.iteration);
    u.set_photons_emitted(probe.photonsEmitted());
    toProto(probe.totalFlux(), *u.mutable_total_flux());
    toProto(probe.irradiance(), *u.mutable_irradiance());
    u.set_illuminance_lux(double(luminance(probe.irradiance()) * kLumensPerWatt));
    u.set_irradiance_kind(probe.irradianceIsScalar() ? pb::IRRADIANCE_KIND_SCALAR
                                                     : pb::IRRADIANCE_KIND_PLANAR);
    u.set_resolution(uint32_t(probe.layout().resolution()));
    const bool stream = precision == Precision::Stream;
    if (!stream || options.cube_map()) {
        std::vector<float> radiance(size_t(probe.layout().texelCount()) * 3);
        for (uint32_t t = 0; t < probe.layout().texelCount(); ++t) {
            const Rgb r = probe.radiance(t);
            radiance[3 * t] = r.x, radiance[3 * t + 1] = r.y, radiance[3 * t + 2] = r.z;
        }
        if (stream) {
            u.set_radiance(encodeHalf(radiance));
            u.set_radiance_encoding(pb::RADIANCE_ENCODING_HALF);
        } else {
            u.set_radiance(std::string(reinterpret_cast<const char*>(radiance.data()),
                                       radiance.size() * sizeof(float)));
            u.set_radiance_encoding(pb::RADIANCE_ENCODING_FLOAT32);
            for (uint32_t t = 0; t < probe.layout().texelCount(); ++t) {
                u.add_counts(uint32_t(std::min<uint64_t>(probe.texelCount(t), UINT32_MAX)));
            }
        }
    }
    if (!stream || options.plot()) {
        SphericalPlotSettings settings;
        settings.subdivisions =
            options.plot_subdivisions() == 0 ? 3 : int(options.plot_subdivisions());
        if (settings.subdivisions > 6) {
            throw invalidArgument("probes.plot_subdivisions", "must be in [0, 6]");
        }
        settings.scale = options.plot_scale() > 0 && std::isfinite(options.plot_scale())
                             ? options.plot_scale()
                             : automaticPlotScale(probe, settings.subdivisions);
        const SphericalPlot plot = makeSphericalPlot(probe, settings);
        pb::SphericalPlotMesh* mesh = u.mutable_plot();
        for (size_t i = 0; i < plot.positions.size(); ++i) {
            for (int c = 0; c < 3; ++c) {
                mesh->add_positions(plot.positions[i][c]);
                mesh->add_colours(plot.colours[i][c]);
            }
        }
        mesh->mutable_indices()->Add(plot.indices.begin(), plot.indices.end());
    }
    return u;
}

pb::LightPaths buildLightPaths(const ProbeSource& source, std::optional<float> epsilon,
                               ClusterBy by) {
    LightPathSettings settings;
    settings.by = by;
    if (epsilon) {
        if (!(*epsilon >= 0 && *epsilon < 1)) {
            throw invalidArgument("epsilon", "must be in [0, 1)");
        }
        settings.epsilon = *epsilon;
    }
    pb::LightPaths out;
    out.set_tool_id(source.id);
    out.set_iteration(source.iteration);
    for (const LightPath& path : clusterLightPaths(source.probe, settings)) {
        pb::LightPath* p = out.add_paths();
        p->set_share(path.share);
        toProto(path.flux, *p->mutable_flux());
        if (path.light != kNoId) {
            p->set_light_id(path.light);
        }
        for (const LightPathPoint& point : path.points) {
            pb::LightPathPoint* q = p->add_points();
            toProto(point.position, *q->mutable_position());
            q->set_event(toProto(point.event));
            if (point.object != kNoId) {
                q->set_object_id(point.object);
            }
        }
        for (const Rgb& c : path.segmentChroma) {
            toProto(c, *p->add_segment_chroma());
        }
        p->set_description(describeLightPath(path, *source.scene));
    }
    return out;
}

std::optional<VolumeSource> volumeSource(const LiveSession& live, uint32_t id,
                                         Precision precision) {
    const Volume* volume = live.volume(id);
    if (!volume) {
        return std::nullopt;
    }
    const int n = volume->resolution();
    VolumeSource out{id, live.pass(), n, volume->box(), {}, {}};
    const size_t voxels = size_t(n) * size_t(n) * size_t(n);
    out.radiance.resize(voxels * 3);
    for (size_t v = 0; v < voxels; ++v) {
        const Rgb r = volume->radiance(v);
        out.radiance[3 * v] = r.x, out.radiance[3 * v + 1] = r.y, out.radiance[3 * v + 2] = r.z;
    }
    if (precision == Precision::Export) {
        out.counts.resize(voxels);
        for (size_t v = 0; v < voxels; ++v) {
            out.counts[v] = volume->count(v);
        }
    }
    return out;
}

pb::VolumeUpdate buildVolumeUpdate(const VolumeSource& source, Precision precision) {
    pb::VolumeUpdate u;
    u.set_tool_id(source.id);
    u.set_iteration(source.iteration);
    u.set_resolution(uint32_t(source.resolution));
    const VolumeBox& box = source.box;
    toProto(box.centre, *u.mutable_centre());
    toProto(box.halfExtent, *u.mutable_half_extent());
    toProto(box.axes[0], *u.mutable_axis_x());
    toProto(box.axes[1], *u.mutable_axis_y());
    toProto(box.axes[2], *u.mutable_axis_z());
    const std::vector<float>& radiance = source.radiance;
    const float max = radiance.empty() ? 0 : *std::max_element(radiance.begin(), radiance.end());
    u.set_max_radiance(max);
    if (precision == Precision::Export) {
        u.set_encoding(pb::VOLUME_ENCODING_FLOAT32);
        u.set_radiance(std::string(reinterpret_cast<const char*>(radiance.data()),
                                   radiance.size() * sizeof(float)));
        u.set_raw_bytes(radiance.size() * sizeof(float));
        u.mutable_counts()->Add(source.counts.begin(), source.counts.end());
        return u;
    }
    std::string raw(radiance.size(), '\0');
    for (size_t i = 0; i < radiance.size(); ++i) {
        const float l = max > 0 ? radiance[i] / max : 0;
        const float code =
            l > std::exp2(-kLog8Stops) ? 255.0f * (1.0f + std::log2(l) / kLog8Stops) : 0;
        raw[i] = char(uint8_t(std::clamp(std::lround(code), 0L, 255L)));
    }
    u.set_encoding(pb::VOLUME_ENCODING_LOG8_ZLIB);
    u.set_raw_bytes(raw.size());
    u.set_radiance(compress(raw));
    return u;
}

std::vector<float> decodeLog8Volume(const std::string& compressed, size_t voxels,
                                    float maxRadiance) {
    std::string raw(voxels * 3, '\0');
    uLongf size = uLongf(raw.size());
    if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                   reinterpret_cast<const Bytef*>(compressed.data()),
                   uLong(compressed.size())) != Z_OK ||
        size != raw.size()) {
        throw std::runtime_error("volume payload does not decompress to 3 bytes per voxel");
    }
    std::vector<float> out(raw.size());
    for (size_t i = 0; i < raw.size(); ++i) {
        const auto code = uint8_t(raw[i]);
        out[i] =
            code == 0 ? 0 : maxRadiance * std::exp2((float(code) / 255.0f - 1.0f) * kLog8Stops);
    }
    return out;
}

std::optional<ParticleSource> particleSource(const LiveSession& live, uint32_t id) {
    const ParticleField* field = live.emitter(id);
    if (!field) {
        return std::nullopt;
    }
    return ParticleSource{id, live.pass(), field->spawned(), field->particles()};
}

pb::ParticleStates buildParticleStates(const ParticleSource& source) {
    pb::ParticleStates out;
    out.set_tool_id(source.id);
    out.set_iteration(source.iteration);
    out.set_spawned(source.spawned);
    for (const Particle& p : source.particles) {
        pb::Particle* q = out.add_particles();
        q->set_id(p.id);
        toProto(p.position, *q->mutable_position());
        toProto(p.velocity, *q->mutable_velocity());
        q->set_age(uint32_t(p.age));
        for (const Vec3& t : p.trail) {
            q->add_trail(t.x), q->add_trail(t.y), q->add_trail(t.z);
        }
    }
    return out;
}

} // namespace ls::server
