#include "io/png.h"

#include "io/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

// Static, so that our copy of stb_image_write cannot clash at link time with another one
// (tinygltf, for instance, can bring its own) in the same executable.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace lantern {

float srgb_encode(float linear) {
    if (linear <= 0.0031308f) return 12.92f * linear;
    return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float tonemap_value(float linear, ToneMap tonemap) {
    if (std::isnan(linear) || linear <= 0.0f) return 0.0f;
    switch (tonemap) {
    case ToneMap::clamp:
        return std::min(linear, 1.0f);
    case ToneMap::filmic: {
        // The curve tends to 2.51/2.43 > 1, so it reaches white at a finite input; capping
        // the input keeps x² finite (and the result 1) for huge or infinite values.
        const float x = std::min(linear, 1.0e6f);
        const float a = 2.51f, b = 0.03f, c = 2.43f, d = 0.59f, e = 0.14f;
        return std::clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0f, 1.0f);
    }
    }
    return 0.0f;
}

std::vector<uint8_t> encode_srgb8(const Image& rgb, const PngOptions& options) {
    check_image(rgb, "PNG image");
    if (!std::isfinite(options.exposure)) {
        throw std::invalid_argument("PNG exposure must be finite");
    }
    const float scale = std::exp2(options.exposure);
    std::vector<uint8_t> bytes(rgb.rgb.size());
    for (size_t i = 0; i < rgb.rgb.size(); ++i) {
        const float v = rgb.rgb[i];
        // Checked before scaling: an Inf pixel is a bug to hide, not a highlight to show.
        if (!std::isfinite(v)) {
            bytes[i] = 0;
            continue;
        }
        const float encoded = srgb_encode(tonemap_value(v * scale, options.tonemap));
        bytes[i] = uint8_t(std::lround(std::clamp(encoded, 0.0f, 1.0f) * 255.0f));
    }
    return bytes;
}

void write_png_rgb8(const std::string& path, uint32_t width, uint32_t height,
                    const std::vector<uint8_t>& bytes) {
    if (width == 0 || height == 0) {
        throw std::invalid_argument("cannot write an empty image to " + path);
    }
    // stb takes int sizes and an int row stride.
    if (width > uint32_t(std::numeric_limits<int>::max() / 3) ||
        height > uint32_t(std::numeric_limits<int>::max())) {
        throw std::invalid_argument("image too large for PNG: " + path);
    }
    if (bytes.size() != size_t(width) * height * 3) {
        throw std::invalid_argument("PNG bytes for " + path + " do not match its size");
    }
    write_atomically(path, [&](const std::string& temp_path) {
        const int w = int(width), h = int(height);
        if (stbi_write_png(temp_path.c_str(), w, h, 3, bytes.data(), 3 * w) == 0) {
            throw std::runtime_error("cannot write PNG file " + path);
        }
    });
}

void write_png(const std::string& path, const Image& rgb, const PngOptions& options) {
    check_image(rgb, "PNG image for " + path);
    write_png_rgb8(path, rgb.width, rgb.height, encode_srgb8(rgb, options));
}

} // namespace lantern
