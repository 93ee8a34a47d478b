// The table of functions of the OpenImageIO module (liblightscope_image_files.so), loaded on first
// use by image_io.cpp and image_codec.cpp so that only programs that read or write image files
// load OpenImageIO and its dependencies. Tone mapping stays in the engine: the module receives
// pixels ready to store.
#pragma once

#include "image/image_io.h"

#include <cstdint>
#include <string>

namespace ls {

enum class TextAlign : int { Left, Centre, Right };

struct ImageFilesModule {
    int abiVersion;
    // Writes `pixels` to `path` in the format of its extension: as 8-bit values (pixels in
    // [0, 1], already display-encoded) or as 32-bit floats; metadata as string attributes.
    void (*write)(const std::string& path, const Image& pixels, bool eightBit,
                  const ImageMetadata& metadata);
    // PNG (or JPEG) bytes of display-encoded pixels in [0, 1].
    std::string (*encode)(const Image& pixels, bool jpeg);
    // Any file OpenImageIO reads, as RGB floats (one channel repeated, extra channels dropped).
    // An image of more than maxPixels pixels is refused from its header, before any is read.
    Image (*read)(const std::string& path, uint64_t maxPixels);
    // Draws `text` with the TrueType font `fontFile`, `size` pixels high, its baseline at y and
    // aligned at x as `align` says.
    void (*drawText)(Image& image, int x, int y, const std::string& text, int size,
                     const std::string& fontFile, Rgb colour, TextAlign align);
};

inline constexpr int kImageFilesAbi = 2;
inline constexpr const char* kImageFilesEntry = "lightscope_image_files_module";

// The module, loaded on first call; throws std::runtime_error when it cannot be loaded.
const ImageFilesModule& imageFiles();

} // namespace ls
