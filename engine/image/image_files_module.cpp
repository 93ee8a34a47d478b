// The OpenImageIO module: file and in-memory image formats and text drawing (see
// image_files_module.h). Built as a shared module on its own; it uses no engine code.
#include "image/image_files_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <stdexcept>

namespace ls {

namespace {

OIIO::ImageSpec specOf(const Image& pixels, bool eightBit) {
    return OIIO::ImageSpec(pixels.width, pixels.height, 3,
                           eightBit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
}

// The pixels as 8-bit values, [0, 1] to [0, 255] rounded, as OIIO converts them (NaN to 0). Here
// and on this thread: OIIO 2.4 converts each scanline of a PNG with its thread pool, a thousand
// thread switches a second for frames that the server's encoder threads build in parallel
// already.
std::vector<unsigned char> eightBitPixels(const Image& pixels) {
    std::vector<unsigned char> out(pixels.data.size());
    for (size_t i = 0; i < out.size(); ++i) {
        const float v = pixels.data[i];
        out[i] = static_cast<unsigned char>((v > 0.0f ? std::min(v, 1.0f) : 0.0f) * 255.0f + 0.5f);
    }
    return out;
}

// Writes the pixels into an opened output: 8-bit ones converted here, float ones as they are.
bool writePixels(OIIO::ImageOutput& out, const Image& pixels, bool eightBit) {
    if (!eightBit) {
        return out.write_image(OIIO::TypeDesc::FLOAT, pixels.data.data());
    }
    const std::vector<unsigned char> bytes = eightBitPixels(pixels);
    return out.write_image(OIIO::TypeDesc::UINT8, bytes.data());
}

void writeFile(const std::string& path, const Image& pixels, bool eightBit,
               const ImageMetadata& metadata) {
    OIIO::ImageSpec spec = specOf(pixels, eightBit);
    for (const auto& [key, value] : metadata) {
        spec.attribute(key, value);
    }
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        throw std::runtime_error(path + ": cannot write this image format (" + OIIO::geterror() +
                                 ")");
    }
    if (!out->open(path, spec) || !writePixels(*out, pixels, eightBit) || !out->close()) {
        throw std::runtime_error(path + ": " + out->geterror());
    }
}

std::string encode(const Image& pixels, bool jpeg) {
    const char* name = jpeg ? "frame.jpg" : "frame.png";
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput proxy(bytes);
    auto out = OIIO::ImageOutput::create(name, &proxy);
    if (!out) {
        throw std::runtime_error(std::string("no encoder for ") + name + ": " + OIIO::geterror());
    }
    OIIO::ImageSpec spec = specOf(pixels, true);
    spec.attribute("oiio:ColorSpace", "sRGB");
    if (jpeg) {
        spec.attribute("CompressionQuality", 90);
    } else {
        spec.attribute("png:compressionLevel", 3); // fast: frames are streamed, not archived
    }
    if (!out->open(name, spec) || !writePixels(*out, pixels, true) || !out->close()) {
        throw std::runtime_error(std::string("encoding ") + name + ": " + out->geterror());
    }
    return std::string(bytes.begin(), bytes.end());
}

Image read(const std::string& path, uint64_t maxPixels) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        throw std::runtime_error(path + ": " + OIIO::geterror());
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 ||
        uint64_t(spec.width) * uint64_t(spec.height) > maxPixels) {
        throw ImageTooLarge(std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                            " pixels, more than the " + std::to_string(maxPixels) +
                            " pixels allowed (or none)");
    }
    Image image(spec.width, spec.height);
    std::vector<float> all(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data())) {
        throw std::runtime_error(path + ": " + in->geterror());
    }
    for (size_t i = 0; i < size_t(spec.width) * size_t(spec.height); ++i) {
        for (int c = 0; c < 3; ++c) {
            image.data[3 * i + size_t(c)] =
                all[i * size_t(spec.nchannels) + size_t(std::min(c, spec.nchannels - 1))];
        }
    }
    return image;
}

void drawText(Image& image, int x, int y, const std::string& text, int size,
              const std::string& fontFile, Rgb colour, TextAlign align) {
    OIIO::ImageBuf canvas(specOf(image, false), image.data.data());
    const float rgb[3] = {colour.x, colour.y, colour.z};
    const auto alignX = align == TextAlign::Left     ? OIIO::ImageBufAlgo::TextAlignX::Left
                        : align == TextAlign::Centre ? OIIO::ImageBufAlgo::TextAlignX::Center
                                                     : OIIO::ImageBufAlgo::TextAlignX::Right;
    if (!OIIO::ImageBufAlgo::render_text(canvas, x, y, text, size, fontFile, rgb, alignX)) {
        throw std::runtime_error("drawing text with the font " + fontFile + ": " +
                                 canvas.geterror());
    }
}

const ImageFilesModule kModule{kImageFilesAbi, writeFile, encode, read, drawText};

} // namespace

} // namespace ls

extern "C" __attribute__((visibility("default"))) const ls::ImageFilesModule*
lightscope_image_files_module() {
    return &ls::kModule;
}
