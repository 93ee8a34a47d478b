// Labelled legend images; see legend_image.h.
#include "falsecolour/legend_image.h"

#include "image/image_files_module.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace ls {

namespace {

constexpr Rgb kTextColour{1, 1, 1};

const std::string& legendFont() {
    static const std::string font = kLegendFontFile;
    if (!std::filesystem::exists(font)) {
        throw std::runtime_error("the legend's numbers need the font " + font +
                                 " (Debian package fonts-dejavu-core; scripts/setup-debian.sh "
                                 "installs it)");
    }
    return font;
}

// Copies `from` into `into` with its top-left corner at (x, y).
void paste(Image& into, const Image& from, int x, int y) {
    for (int row = 0; row < from.height; ++row) {
        for (int column = 0; column < from.width; ++column) {
            const Rgb c = from.at(column, row);
            float* p = &into.data[3 * (size_t(y + row) * size_t(into.width) + size_t(x + column))];
            p[0] = c.x, p[1] = c.y, p[2] = c.z;
        }
    }
}

void write(Image& image, int x, int y, const std::string& text, int size, TextAlign align) {
    imageFiles().drawText(image, x, y, text, size, legendFont(), kTextColour, align);
}

} // namespace

std::string tickValueText(const LegendMark& tick, const std::string& unit) {
    const std::string suffix = " " + unit;
    const bool hasUnit =
        !unit.empty() && tick.label.size() > suffix.size() &&
        tick.label.compare(tick.label.size() - suffix.size(), suffix.size(), suffix) == 0;
    return hasUnit ? tick.label.substr(0, tick.label.size() - suffix.size()) : tick.label;
}

Image labelledLegend(const Legend& legend, const std::string& caption, int width) {
    Image image(width, kLegendHeight);
    paste(image, renderLegend(legend, width, kLegendBarRows), 0, 0);
    constexpr int edge = 24; // labels this close to an end are aligned to it, not centred
    for (const LegendMark& tick : legend.ticks) {
        const int x = int(std::lround(tick.position * float(width - 1)));
        const TextAlign align = x < edge            ? TextAlign::Left
                                : x >= width - edge ? TextAlign::Right
                                                    : TextAlign::Centre;
        write(image, x, kLegendValueBaseline, tickValueText(tick, legend.unit), 14, align);
    }
    write(image, width / 2, kLegendCaptionBaseline, caption, 15, TextAlign::Centre);
    return image;
}

Image withLegendBeside(const Image& image, const Legend& legend, const std::string& caption) {
    if (image.height < kBesideLegendMinHeight) {
        throw std::runtime_error("--legend beside: the image must be at least " +
                                 std::to_string(kBesideLegendMinHeight) + " px high");
    }
    constexpr int top = 24, bottom = 8, left = 4, barWidth = 32;
    Image out(image.width + kBesideLegendWidth, image.height);
    paste(out, image, 0, 0);
    const int barLength = image.height - top - bottom;
    paste(out, renderLegend(legend, barWidth, barLength), image.width + left, top);
    for (const LegendMark& tick : legend.ticks) {
        const int y = top + barLength - 1 - int(std::lround(tick.position * float(barLength - 1)));
        write(out, image.width + left + barWidth + 4, y + 5, tickValueText(tick, legend.unit), 13,
              TextAlign::Left);
    }
    write(out, image.width + left, 16, caption, 12, TextAlign::Left);
    return out;
}

} // namespace ls
