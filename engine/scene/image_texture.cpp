#include "scene/image_texture.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "io/exr.h"
#include "scene/file.h"

// PNG: tinygltf already links stb_image; its LoadImageData is the decoder glTF images go
// through, so PNG files in JSON scenes use the same one (after the chunk checks below).
// JPEG: libjpeg-turbo's TurboJPEG API (libturbojpeg0-dev in Debian), not stb_image, whose
// progressive-JPEG decoder read past its buffers on a 297-byte file fuzz_texture found
// (fuzz/regressions/texture/jpeg-progressive-stb-segv.jpg); libjpeg-turbo is the decoder
// the JPEG world fuzzes and maintains.
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <stb_image.h>
#include <tiny_gltf.h>
#include <turbojpeg.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace lantern {

namespace {

void check_size(long long width, long long height, const std::string& file,
                const std::string& where) {
    if (width < 1 || height < 1) throw InputError(file, where, 0, 0, "image has no pixels");
    if (width > max_texture_size || height > max_texture_size ||
        uint64_t(width) * uint64_t(height) > max_texture_pixels)
        throw InputError(file, where, 0, 0,
                         "image is " + std::to_string(width) + "×" + std::to_string(height) +
                             ", larger than textures may be (" + std::to_string(max_texture_size) +
                             " pixels per side, " + std::to_string(max_texture_pixels) +
                             " pixels in all)");
    // The decoder's 8- or 16-bit RGBA and the float texels made from it.
    check_memory_budget(uint64_t(width) * uint64_t(height) * (8 + sizeof(glm::vec4)),
                        "decoding the " + std::to_string(width) + "×" + std::to_string(height) +
                            " image",
                        file, where);
}

// A PNG's size from its IHDR chunk, which stb_image reports only as "unknown image type"
// when the size is beyond what it decodes; false when the bytes do not start like a PNG.
bool png_header_size(const unsigned char* bytes, size_t size, long long& width, long long& height) {
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size < 24 || std::memcmp(bytes, signature, 8) != 0 || std::memcmp(bytes + 12, "IHDR", 4) != 0)
        return false;
    auto be32 = [&](size_t at) {
        return (uint32_t(bytes[at]) << 24) | (uint32_t(bytes[at + 1]) << 16) |
               (uint32_t(bytes[at + 2]) << 8) | uint32_t(bytes[at + 3]);
    };
    width = be32(16);
    height = be32(20);
    return true;
}

// Every chunk's declared length must fit in the file: stb_image grows its buffer to the
// IDAT lengths a file declares before it reads them, so a 133-byte file declaring a 1.3 GB
// IDAT chunk made it allocate 1.3 GB (found by fuzz_texture; 1.8 s under AddressSanitizer).
void check_png_chunks(const unsigned char* bytes, size_t size, const std::string& file,
                      const std::string& where) {
    size_t at = 8;
    while (at + 8 <= size) {
        const uint32_t length = (uint32_t(bytes[at]) << 24) | (uint32_t(bytes[at + 1]) << 16) |
                                (uint32_t(bytes[at + 2]) << 8) | uint32_t(bytes[at + 3]);
        std::string type;
        for (size_t k = 4; k < 8; ++k) {
            const unsigned char c = bytes[at + k];
            type += (c >= 0x20 && c < 0x7f) ? char(c) : '?';
        }
        const uint64_t left = size - at - 8;
        if (uint64_t(length) + 4 > left)
            throw InputError(file, where, 0, 0,
                             "PNG chunk '" + type + "' at byte " + std::to_string(at) + " declares " +
                                 std::to_string(length) + " bytes, but the file has " +
                                 std::to_string(left >= 4 ? left - 4 : 0) +
                                 " left (truncated or corrupt PNG)");
        if (type == "IEND") return;
        at += 12 + size_t(length);
    }
}

// 8- or 16-bit RGBA as stb_image decodes it (through tinygltf) to linear floats.
Texture texture_from_decoded(const tinygltf::Image& image, bool srgb) {
    Texture t;
    t.kind = TextureKind::image;
    t.width = uint32_t(image.width);
    t.height = uint32_t(image.height);
    t.srgb_decoded = srgb;
    const size_t count = size_t(t.width) * t.height;
    const bool wide = image.bits == 16;
    const float max_value = wide ? 65535.0f : 255.0f;
    t.texels.resize(count);
    // A table makes sRGB decoding of 8-bit images cheap and exact to the function.
    float table[256];
    for (int i = 0; i < 256; ++i)
        table[i] = srgb ? srgb_to_linear(float(i) / 255.0f) : float(i) / 255.0f;
    for (size_t i = 0; i < count; ++i) {
        float c[4];
        for (int k = 0; k < 4; ++k) {
            size_t index = i * 4 + size_t(k);
            if (wide) {
                uint16_t v;
                std::memcpy(&v, image.image.data() + index * 2, sizeof v);
                c[k] = float(v) / max_value;
                if (srgb && k < 3) c[k] = srgb_to_linear(c[k]);
            } else {
                uint8_t v = image.image[index];
                c[k] = k < 3 ? table[v] : float(v) / max_value;
            }
        }
        t.texels[i] = glm::vec4(c[0], c[1], c[2], c[3]);
    }
    return t;
}

float sanitize(float v) {
    return std::isfinite(v) && v > 0.0f ? v : 0.0f;
}

// The size from the header alone, so that a hostile header cannot make the reader
// allocate gigabytes; a file OpenEXR cannot open is left to read_exr to report.
void check_exr_size(const std::string& path) {
    check_exr_header(path); // before OpenEXR allocates what a hostile header claims
    long long width = 0, height = 0;
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i& window = file.header().dataWindow();
        width = (long long)window.max.x - window.min.x + 1;
        height = (long long)window.max.y - window.min.y + 1;
    } catch (const std::exception&) {
        return;
    }
    check_size(width, height, path, "");
}

Texture load_exr_texture(const std::string& path) {
    check_exr_size(path);
    ExrFile exr = read_exr(path);
    check_size(exr.rgb.width, exr.rgb.height, path, "");
    Texture t;
    t.kind = TextureKind::image;
    t.width = exr.rgb.width;
    t.height = exr.rgb.height;
    t.texels.resize(exr.rgb.pixel_count());
    for (size_t i = 0; i < t.texels.size(); ++i) {
        const float* p = &exr.rgb.rgb[i * 3];
        t.texels[i] = glm::vec4(sanitize(p[0]), sanitize(p[1]), sanitize(p[2]), 1.0f);
    }
    return t;
}

} // namespace

float srgb_to_linear(float encoded) {
    if (encoded <= 0.04045f) return encoded / 12.92f;
    return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

bool is_image_file_name(const std::string& path) {
    std::string ext = lowercase_extension(path);
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".exr";
}

bool is_linear_image_file_name(const std::string& path) {
    return lowercase_extension(path) == ".exr";
}

namespace {

// A JPEG decoded by libjpeg-turbo to 8-bit RGBA, its size checked from the header first.
Texture decode_jpeg(const unsigned char* bytes, size_t size, bool srgb, const std::string& file,
                    const std::string& where) {
    tjhandle handle = tjInitDecompress();
    if (!handle) throw InputError(file, where, 0, 0, "cannot decode JPEG (libjpeg-turbo failed to start)");
    struct Release {
        tjhandle h;
        ~Release() { tjDestroy(h); }
    } release{handle};
    int w = 0, h = 0, subsampling = 0, colorspace = 0;
    if (tjDecompressHeader3(handle, bytes, (unsigned long)size, &w, &h, &subsampling, &colorspace) != 0)
        throw InputError(file, where, 0, 0,
                         std::string("cannot decode JPEG (") + tjGetErrorStr2(handle) + ")");
    check_size(w, h, file, where);
    tinygltf::Image image;
    image.width = w;
    image.height = h;
    image.component = 4;
    image.bits = 8;
    image.image.resize(size_t(w) * size_t(h) * 4);
    // TJFLAG_STOPONWARNING: a corrupt stream is an error, not a partly grey image.
    if (tjDecompress2(handle, bytes, (unsigned long)size, image.image.data(), w, 0, h, TJPF_RGBA,
                      TJFLAG_STOPONWARNING) != 0)
        throw InputError(file, where, 0, 0,
                         std::string("cannot decode JPEG (") + tjGetErrorStr2(handle) + ")");
    return texture_from_decoded(image, srgb);
}

} // namespace

Texture decode_image_texture(const unsigned char* bytes, size_t size, bool srgb,
                             const std::string& file, const std::string& where) {
    if (size == 0) throw InputError(file, where, 0, 0, "image data is empty");
    if (size > size_t(std::numeric_limits<int>::max()))
        throw InputError(file, where, 0, 0, "image data is too large (over 2 GiB)");
    // Check the size from the header before decoding, so a hostile header cannot make the
    // decoder allocate gigabytes.
    long long png_w = 0, png_h = 0;
    if (png_header_size(bytes, size, png_w, png_h)) {
        check_size(png_w, png_h, file, where);
        check_png_chunks(bytes, size, file, where);
    }
    if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
        return decode_jpeg(bytes, size, srgb, file, where);
    int w = 0, h = 0, comp = 0;
    if (!stbi_info_from_memory(bytes, int(size), &w, &h, &comp))
        throw InputError(file, where, 0, 0,
                         std::string("cannot decode image (") + stbi_failure_reason() +
                             "; expected a PNG or JPEG)");
    check_size(w, h, file, where);
    tinygltf::Image image;
    std::string err, warn;
    if (!tinygltf::LoadImageData(&image, 0, &err, &warn, 0, 0, bytes, int(size), nullptr) ||
        image.component != 4 || (image.bits != 8 && image.bits != 16) || image.width != w ||
        image.height != h)
        throw InputError(file, where, 0, 0, "cannot decode image (corrupt PNG or JPEG data)");
    return texture_from_decoded(image, srgb);
}

Texture load_image_texture(const std::string& path, bool srgb) {
    if (!is_image_file_name(path))
        throw InputError(path, "", 0, 0,
                         "unsupported image file type '" + lowercase_extension(path) +
                             "' (expected .png, .jpg, .jpeg or .exr)");
    if (is_linear_image_file_name(path)) {
        if (srgb) throw InputError(path, "", 0, 0, "OpenEXR images are linear, not sRGB");
        return load_exr_texture(path);
    }
    std::string bytes = read_whole_file(path);
    return decode_image_texture(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
                                srgb, path, "");
}

} // namespace lantern
