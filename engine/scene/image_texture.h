// Image textures: decoding PNG, JPEG and OpenEXR files (or bytes, for images inside glTF
// files) into the linear RGBA texels of a Texture. Colour images stored in sRGB are decoded
// to linear here, once, so that shading code only ever sees linear values.
#pragma once

#include "scene/scene.h"

#include <cstddef>
#include <string>

namespace lantern {

// The largest width or height, and pixel count, we accept. Texels are stored as four floats
// (16 bytes), so the largest image takes 256 MiB; more would not fit a GPU buffer.
constexpr uint32_t max_texture_size = 16384;
constexpr uint64_t max_texture_pixels = uint64_t(1) << 24; // 4096 × 4096

// The exact sRGB decoding function (IEC 61966-2-1) of a stored value in [0, 1].
float srgb_to_linear(float encoded);

// Whether the file's extension is one load_image_texture reads (.png, .jpg, .jpeg, .exr).
bool is_image_file_name(const std::string& path);
// Whether its values are linear by nature (OpenEXR), so that sRGB decoding makes no sense.
bool is_linear_image_file_name(const std::string& path);

// Reads an image file into a TextureKind::image texture. `srgb` decodes the colour
// channels (not alpha) from sRGB; it must be false for OpenEXR files. EXR values that are
// negative or not finite become 0. Throws InputError(path, ...) when the file cannot be
// read or decoded, or is larger than max_texture_size or max_texture_pixels.
Texture load_image_texture(const std::string& path, bool srgb);

// The same for an encoded PNG or JPEG held in memory (an image inside a glTF file):
// errors are InputError(file, where, ...), `where` being a JSON path like "images[2]".
Texture decode_image_texture(const unsigned char* bytes, size_t size, bool srgb,
                             const std::string& file, const std::string& where);

} // namespace lantern
