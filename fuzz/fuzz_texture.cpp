// Fuzzes image-texture decoding (PNG and JPEG through stb_image, OpenEXR through OpenEXR)
// as a scene's "textures" section reaches it. Any input must give a texture or an
// InputError. The file name's extension follows the input's magic bytes, as a user's file
// would be named.
#include "core/error.h"
#include "scene/image_texture.h"

#include <unistd.h>

#include "fuzz_support.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

namespace {

std::string input_path(const char* ext) {
    static const lantern::fuzz::ScratchDir dir("texture");
    return (dir.path() / (std::string("input") + ext)).string();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const char* ext = ".png";
    if (size >= 4 && std::memcmp(data, "\x76\x2f\x31\x01", 4) == 0)
        ext = ".exr";
    else if (size >= 2 && data[0] == 0xff && data[1] == 0xd8)
        ext = ".jpg";
    const std::string path = input_path(ext);
    if (!lantern::fuzz::write_input(path, data, size)) return 0;
    try {
        lantern::load_image_texture(path, std::strcmp(ext, ".exr") != 0);
    } catch (const lantern::InputError&) {
    }
    return 0;
}
