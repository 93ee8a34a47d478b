// False-colour files of a render; see false_colour_output.h.
#include "false_colour_output.h"

#include "falsecolour/false_colour.h"
#include "falsecolour/legend_image.h"
#include "image/image_io.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace ls::cli {

namespace {

FalseColourScale parseRange(const FalseColourOptions& o, const std::vector<float>& values) {
    if (o.range == "auto") {
        return automaticScale(values, o.logarithmic, o.bands);
    }
    const auto comma = o.range.find(',');
    try {
        FalseColourScale scale;
        scale.logarithmic = o.logarithmic;
        scale.contourBands = o.bands;
        scale.min = std::stof(o.range.substr(0, comma));
        scale.max = std::stof(o.range.substr(comma + 1));
        scale.validate();
        return scale;
    } catch (const std::exception& e) {
        throw std::runtime_error("--range: expected 'auto' or MIN,MAX with MIN < MAX (and MIN > 0 "
                                 "for --log), got '" +
                                 o.range + "'");
    }
}

std::string stem(const std::string& path) {
    const auto dot = path.find_last_of('.');
    const auto slash = path.find_last_of('/');
    return dot == std::string::npos || (slash != std::string::npos && dot < slash)
               ? path
               : path.substr(0, dot);
}

} // namespace

std::string writeFalseColour(const SppmRenderer& renderer, const FalseColourOptions& o,
                             const std::string& output) {
    const FalseColourQuantity quantity = parseFalseColourQuantity(o.scalar);
    const Image source =
        quantity == FalseColourQuantity::Illuminance ? renderer.irradiance() : renderer.image();
    const char* unit = unitOf(quantity);
    const std::vector<float> values = falseColourValues(source, quantity);
    const ColourMapId map = parseColourMap(o.map);
    const FalseColourImage fc =
        applyFalseColour(values, source.width, source.height, map, parseRange(o, values), unit);
    const ToneMap asIs{kFalseColourPngExposure};
    const ImageMetadata metadata = {{"lightscope:false_colour_scalar", o.scalar},
                                    {"lightscope:false_colour_unit", unit},
                                    {"lightscope:colour_map", fc.legend.colourMapName}};
    const std::string caption = std::string(o.scalar == "mean" ? "RGB mean" : o.scalar) + " (" +
                                unit + (fc.legend.scale.logarithmic ? "), log scale" : ")");
    writeImage(output,
               o.legend == "beside" ? withLegendBeside(fc.image, fc.legend, caption) : fc.image,
               asIs, metadata);
    const std::string base = stem(output);
    writeImage(base + "-legend.png", labelledLegend(fc.legend, caption, 512), asIs);
    nlohmann::json ticks = nlohmann::json::array(), edges = nlohmann::json::array();
    for (const LegendMark& t : fc.legend.ticks) {
        ticks.push_back({{"value", t.value}, {"position", t.position}, {"label", t.label}});
    }
    for (const LegendMark& t : fc.legend.bandEdges) {
        edges.push_back({{"value", t.value}, {"position", t.position}, {"label", t.label}});
    }
    const nlohmann::json legend = {{"scalar", o.scalar},
                                   {"unit", unit},
                                   {"colour_map", fc.legend.colourMapName},
                                   {"min", fc.legend.scale.min},
                                   {"max", fc.legend.scale.max},
                                   {"logarithmic", fc.legend.scale.logarithmic},
                                   {"ticks", ticks},
                                   {"band_edges", edges}};
    std::ofstream(base + "-legend.json") << legend.dump(2) << '\n';
    char summary[256];
    std::snprintf(summary, sizeof summary,
                  "false colour: %s %s, %s, %.4g to %.4g %s (%s); legend %s-legend.png/.json",
                  o.scalar.c_str(), unit, fc.legend.colourMapName.c_str(),
                  double(fc.legend.scale.min), double(fc.legend.scale.max), unit,
                  fc.legend.scale.logarithmic ? "log" : "linear", base.c_str());
    return summary;
}

} // namespace ls::cli
