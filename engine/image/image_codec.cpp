// In-memory PNG/JPEG/half encodings and downsizing; see image_codec.h.
#include "image/image_codec.h"

#include "image/display_mapping.h"
#include "image/image_files_module.h"

#include <Imath/half.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ls {

ImageEncoding parseImageEncoding(std::string_view name) {
    if (name == "png") {
        return ImageEncoding::Png;
    }
    if (name == "jpeg" || name == "jpg") {
        return ImageEncoding::Jpeg;
    }
    if (name == "half") {
        return ImageEncoding::Half;
    }
    throw std::invalid_argument("unknown image encoding '" + std::string(name) +
                                "' (expected png, jpeg or half)");
}

std::string encodeHalf(std::span<const float> values) {
    std::string out(values.size() * 2, '\0');
    for (size_t i = 0; i < values.size(); ++i) {
        const uint16_t bits = Imath::half(values[i]).bits();
        out[2 * i] = char(bits & 0xFF);
        out[2 * i + 1] = char(bits >> 8);
    }
    return out;
}

std::vector<float> decodeHalf(std::string_view bytes) {
    std::vector<float> out(bytes.size() / 2);
    for (size_t i = 0; i < out.size(); ++i) {
        Imath::half h;
        h.setBits(uint16_t(uint8_t(bytes[2 * i]) | (uint8_t(bytes[2 * i + 1]) << 8)));
        out[i] = float(h);
    }
    return out;
}

std::string encodeImage(const Image& image, ImageEncoding encoding, const ToneMap& toneMap) {
    if (encoding == ImageEncoding::Half) {
        return encodeHalf(image.data);
    }
    return imageFiles().encode(displayEncode(image, toneMap), encoding == ImageEncoding::Jpeg);
}

Image resizeToFit(Image image, int maxWidth, int maxHeight) {
    if (maxWidth <= 0 || maxHeight <= 0 || (image.width <= maxWidth && image.height <= maxHeight)) {
        return image;
    }
    const double scale = std::min(double(maxWidth) / image.width, double(maxHeight) / image.height);
    const int w = std::max(1, int(std::floor(image.width * scale)));
    const int h = std::max(1, int(std::floor(image.height * scale)));
    Image out(w, h);
    const double sx = double(image.width) / w, sy = double(image.height) / h;
    // Each output pixel averages the source area it covers, partial source pixels by coverage.
    for (int y = 0; y < h; ++y) {
        const double y0 = y * sy, y1 = (y + 1) * sy;
        for (int x = 0; x < w; ++x) {
            const double x0 = x * sx, x1 = (x + 1) * sx;
            double sum[3] = {0, 0, 0}, weight = 0;
            for (int j = int(y0); j < std::min(image.height, int(std::ceil(y1))); ++j) {
                const double wy = std::min(y1, j + 1.0) - std::max(y0, double(j));
                for (int i = int(x0); i < std::min(image.width, int(std::ceil(x1))); ++i) {
                    const double wxy = wy * (std::min(x1, i + 1.0) - std::max(x0, double(i)));
                    const Rgb c = image.at(i, j);
                    sum[0] += wxy * c.x, sum[1] += wxy * c.y, sum[2] += wxy * c.z;
                    weight += wxy;
                }
            }
            float* p = &out.data[3 * (size_t(y) * size_t(w) + size_t(x))];
            for (int c = 0; c < 3; ++c) {
                p[c] = float(sum[c] / weight);
            }
        }
    }
    return out;
}

} // namespace ls
