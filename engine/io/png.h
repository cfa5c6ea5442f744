// 8-bit sRGB previews of linear renders. PNG is for looking at, EXR is the record: this
// path is lossy by design (exposure, tone map, quantization).
#pragma once

#include "io/image.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lantern {

enum class ToneMap {
    clamp,  // values above 1 saturate; faithful below 1
    filmic, // ACES fitted curve (Narkowicz 2015), rolls highlights off smoothly
};

struct PngOptions {
    float exposure = 0.0f; // stops: pixels are multiplied by 2^exposure before tone mapping
    ToneMap tonemap = ToneMap::clamp;
};

// The exact sRGB transfer function (IEC 61966-2-1) for a linear value in [0, 1].
float srgb_encode(float linear);

// Tone maps one linear channel value (already exposed) to [0, 1].
float tonemap_value(float linear, ToneMap tonemap);

// Exposure, tone map, sRGB encode and round to 8 bits, per channel: 3 bytes per pixel,
// row 0 first. NaN and ±Inf become 0. Throws std::invalid_argument for a mis-sized image
// or a non-finite exposure.
std::vector<uint8_t> encode_srgb8(const Image& rgb, const PngOptions& options);

// Writes encode_srgb8(rgb, options) as an RGB PNG, atomically (see atomic_file.h).
// Throws std::invalid_argument for an empty image, InputError for a missing output
// directory and std::runtime_error naming the path when encoding or writing fails.
void write_png(const std::string& path, const Image& rgb, const PngOptions& options);

// Writes bytes that are already display values (3 per pixel, row 0 first) as an RGB PNG,
// atomically; for false-colour pictures such as error heat maps.
void write_png_rgb8(const std::string& path, uint32_t width, uint32_t height,
                    const std::vector<uint8_t>& bytes);

} // namespace lantern
