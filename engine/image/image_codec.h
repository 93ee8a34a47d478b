// In-memory image encodings for streaming: PNG and JPEG (tone-mapped 8-bit sRGB, the same display
// mapping as writeImage), little-endian half floats, and box-filtered downsizing to a maximum size.
#pragma once

#include "image/image_io.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ls {

enum class ImageEncoding : uint8_t { Png, Jpeg, Half };

// "png", "jpeg" (or "jpg") or "half"; throws std::invalid_argument otherwise.
ImageEncoding parseImageEncoding(std::string_view name);

// The encoded bytes. Half: width x height x 3 binary16 values, linear, row 0 at the top.
// Throws std::runtime_error if the encoder fails.
std::string encodeImage(const Image& image, ImageEncoding encoding, const ToneMap& toneMap);

// Little-endian binary16 of each value (round to nearest even; overflow gives infinity).
std::string encodeHalf(std::span<const float> values);
// The values of encodeHalf's bytes (a trailing odd byte is ignored).
std::vector<float> decodeHalf(std::string_view bytes);

// The image box-filtered down (area-weighted) so it fits in maxWidth x maxHeight with its aspect
// ratio kept; returned unchanged (not copied, when moved in) when it already fits or a limit is 0.
Image resizeToFit(Image image, int maxWidth, int maxHeight);

} // namespace ls
