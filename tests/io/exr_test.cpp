#include "core/error.h"
#include "io/exr.h"
#include "support.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfTiledOutputFile.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace fs = std::filesystem;
using namespace lantern;

namespace {

uint32_t bits_of(float v) {
    uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

// Values that a lossy or half-float path would change: subnormals, signed zero, extremes.
Image tricky_image() {
    Image img = make_image(5, 3);
    const float specials[] = {0.0f, -0.0f, 1.0f, 0.1f, 1e-40f, -3.4e38f, 3.4e38f,
                              std::numeric_limits<float>::min(), 65504.5f, 1.0f / 3.0f};
    for (size_t i = 0; i < img.rgb.size(); ++i) {
        img.rgb[i] = specials[i % 10] * (i % 3 == 2 ? -1.0f : 1.0f) + float(i) * 1e-7f * (i % 2);
    }
    return img;
}

ImageLayer make_layer(std::string name, std::vector<std::string> channels, uint32_t pixels,
                      float base) {
    ImageLayer layer{std::move(name), std::move(channels), {}};
    layer.data.resize(layer.channels.size() * pixels);
    for (size_t i = 0; i < layer.data.size(); ++i) layer.data[i] = base + float(i) * 0.37f;
    return layer;
}

} // namespace

TEST_CASE("EXR round trip keeps floats bit-exact, layers and metadata") {
    const std::string dir = test::temp_dir("exr-roundtrip");
    const std::string path = dir + "/out.exr";
    Image img = tricky_image();
    img.set(4, 0, {7.0f, 8.0f, 9.0f}); // marks the top-right pixel: row 0 must stay on top
    const uint32_t n = uint32_t(img.pixel_count());
    std::vector<ImageLayer> layers = {
        make_layer("albedo", {"R", "G", "B"}, n, 0.25f),
        make_layer("N", {"X", "Y", "Z"}, n, -1.0f),
        make_layer("", {"Z"}, n, 10.0f),
    };
    ImageMetadata meta;
    meta.ints = {{"lantern:spp", 1024}, {"lantern:seed", 42}, {"lantern:negative", -7}};
    meta.strings = {{"lantern:scene", "scenes/cornell-box.json"},
                    {"lantern:device", "NVIDIA H100"},
                    {"lantern:backend", "vulkan"},
                    {"lantern:integrator", "path"}};

    write_exr(path, img, layers, meta);
    ExrFile back = read_exr(path);

    REQUIRE(back.rgb.width == img.width);
    REQUIRE(back.rgb.height == img.height);
    REQUIRE(back.rgb.rgb.size() == img.rgb.size());
    for (size_t i = 0; i < img.rgb.size(); ++i) {
        INFO("index " << i << " value " << img.rgb[i]);
        CHECK(bits_of(back.rgb.rgb[i]) == bits_of(img.rgb[i]));
    }
    CHECK(back.rgb.at(4, 0) == glm::vec3(7.0f, 8.0f, 9.0f));

    // Layers come back sorted by name, "" first, channels in canonical order.
    REQUIRE(back.layers.size() == 3);
    CHECK(back.layers[0].name == "");
    CHECK(back.layers[0].channels == std::vector<std::string>{"Z"});
    CHECK(back.layers[0].data == layers[2].data);
    CHECK(back.layers[1].name == "N");
    CHECK(back.layers[1].channels == std::vector<std::string>{"X", "Y", "Z"});
    CHECK(back.layers[1].data == layers[1].data);
    CHECK(back.layers[2].name == "albedo");
    CHECK(back.layers[2].channels == std::vector<std::string>{"R", "G", "B"});
    CHECK(back.layers[2].data == layers[0].data);

    CHECK(back.meta.strings == meta.strings);
    CHECK(back.meta.ints == meta.ints);

    // Nothing but the output is left in the directory.
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

TEST_CASE("EXR metadata integers beyond 32 bits come back through find_int") {
    const std::string path = test::temp_dir("exr-bigint") + "/big.exr";
    ImageMetadata meta;
    meta.ints["lantern:seed"] = int64_t(1) << 40;
    meta.ints["lantern:spp"] = 4;
    write_exr(path, make_image(1, 1), {}, meta);
    ExrFile back = read_exr(path);
    CHECK(find_int(back.meta, "lantern:seed") == (int64_t(1) << 40));
    CHECK(find_int(back.meta, "lantern:spp") == 4);
    CHECK_FALSE(find_int(back.meta, "lantern:missing").has_value());
}

TEST_CASE("find_int only accepts whole decimal strings") {
    ImageMetadata meta;
    meta.strings = {{"a", "123"}, {"b", "12abc"}, {"c", ""}, {"d", "-5"}};
    CHECK(find_int(meta, "a") == 123);
    CHECK_FALSE(find_int(meta, "b").has_value());
    CHECK_FALSE(find_int(meta, "c").has_value());
    CHECK(find_int(meta, "d") == -5);
}

TEST_CASE("EXR writing turns NaN and Inf into 0") {
    const std::string path = test::temp_dir("exr-nan") + "/nan.exr";
    Image img = make_image(2, 1);
    img.rgb = {std::nanf(""), 1.0f, std::numeric_limits<float>::infinity(),
               -std::numeric_limits<float>::infinity(), 2.0f, 3.0f};
    ImageLayer depth{"", {"Z"}, {std::nanf(""), 5.0f}};
    write_exr(path, img, {depth}, {});
    ExrFile back = read_exr(path);
    CHECK(back.rgb.rgb == std::vector<float>{0.0f, 1.0f, 0.0f, 0.0f, 2.0f, 3.0f});
    REQUIRE(back.layers.size() == 1);
    CHECK(back.layers[0].data == std::vector<float>{0.0f, 5.0f});
    CHECK(std::isnan(img.rgb[0])); // the caller's image is untouched
}

TEST_CASE("EXR writing rejects inconsistent input") {
    const std::string path = test::temp_dir("exr-bad") + "/bad.exr";
    Image img = make_image(2, 2);
    CHECK_THROWS_AS(write_exr(path, Image{2, 2, {1.0f}}, {}, {}), std::invalid_argument);
    CHECK_THROWS_AS(write_exr(path, Image{}, {}, {}), std::invalid_argument);
    CHECK_THROWS_AS(write_exr(path, img, {ImageLayer{"albedo", {"R"}, {1.0f}}}, {}),
                    std::invalid_argument);
    CHECK_THROWS_AS(write_exr(path, img, {ImageLayer{"", {"G"}, std::vector<float>(4)}}, {}),
                    std::invalid_argument);
    CHECK_THROWS_AS(write_exr(path, img, {ImageLayer{"x", {"a.b"}, std::vector<float>(4)}}, {}),
                    std::invalid_argument);
    ImageMetadata clash;
    clash.strings["channels"] = "oops";
    CHECK_THROWS_AS(write_exr(path, img, {}, clash), std::invalid_argument);
    CHECK_FALSE(fs::exists(path));
}

TEST_CASE("EXR writing into a missing directory names it") {
    const std::string dir = test::temp_dir("exr-nodir") + "/does-not-exist";
    try {
        write_exr(dir + "/out.exr", make_image(1, 1), {}, {});
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Catch::Contains("does-not-exist"));
        CHECK_THAT(e.what(), Catch::Contains("does not exist"));
    }
}

TEST_CASE("Reading something that is not an EXR is an InputError naming the file") {
    const std::string dir = test::temp_dir("exr-notexr");
    const std::string text = dir + "/notes.exr";
    std::ofstream(text) << "this is not an image\n";
    try {
        read_exr(text);
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        CHECK(e.file == text);
        CHECK_THAT(e.what(), Catch::Contains("not an OpenEXR file"));
    }
    CHECK_THROWS_AS(read_exr(dir + "/missing.exr"), InputError);
    CHECK_THROWS_AS(read_exr(dir), InputError);
}

TEST_CASE("Reading a truncated EXR is an InputError, not an OpenEXR exception") {
    const std::string dir = test::temp_dir("exr-truncated");
    const std::string path = dir + "/cut.exr";
    Image img = make_image(64, 64);
    for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = std::sin(float(i));
    write_exr(path, img, {}, {});
    fs::resize_file(path, fs::file_size(path) / 2);
    try {
        read_exr(path);
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        CHECK(e.file == path);
    }
}

TEST_CASE("Reading an EXR without R, G and B is an InputError") {
    const std::string path = test::temp_dir("exr-norgb") + "/luma.exr";
    {
        // Written with OpenEXR directly: write_exr always produces RGB.
        const int w = 2, h = 2;
        std::vector<float> luma(w * h, 0.5f);
        Imf::Header header(w, h);
        header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
        Imf::FrameBuffer frame;
        frame.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(luma.data()),
                                     sizeof(float), sizeof(float) * w));
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(h);
    }
    try {
        read_exr(path);
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        CHECK(e.file == path);
        CHECK_THAT(e.what(), Catch::Contains("R G B"));
    }
}

namespace {

// Overwrites 4 bytes of a file (little-endian int) at the offset of the first `marker`
// plus `skip` bytes.
void patch_int(const std::string& path, const std::string& marker, size_t skip, int32_t value) {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(f)), {});
    size_t at = bytes.find(marker);
    REQUIRE(at != std::string::npos);
    f.seekp(std::streamoff(at + skip));
    f.write(reinterpret_cast<const char*>(&value), 4);
}

} // namespace

TEST_CASE("A header that claims more bytes or pixels than the file holds is an InputError") {
    // OpenEXR would allocate the claimed sizes before reading them (2 GB from a 1 KB file;
    // found by fuzz_texture), so read_exr refuses them first.
    const std::string dir = test::temp_dir("exr-claims");
    ImageMetadata meta;
    meta.strings["lantern:scene"] = "box.json";
    const std::string big_string = dir + "/string.exr";
    write_exr(big_string, make_image(4, 3), {}, meta);
    // "lantern:scene\0string\0" then the size.
    patch_int(big_string, std::string("lantern:scene\0string\0", 21), 21, 0x7fffff00);
    CHECK_THROWS_WITH(read_exr(big_string),
                      Catch::Contains("claims") && Catch::Contains("lantern:scene"));

    const std::string big_window = dir + "/window.exr";
    write_exr(big_window, make_image(4, 3), {}, {});
    // "dataWindow\0box2i\0" size (4 bytes) then xmin ymin xmax ymax: make it 60000 x 60000.
    patch_int(big_window, std::string("dataWindow\0box2i\0", 17), 17 + 4 + 8, 59999);
    patch_int(big_window, std::string("dataWindow\0box2i\0", 17), 17 + 4 + 12, 59999);
    CHECK_THROWS_WITH(read_exr(big_window), Catch::Contains("data window of 3600000000 pixels"));

    // A tiled file whose tiles are declared 65536 × 65536: OpenEXR sizes its tile buffers from
    // that when the file is opened, whatever the data window (4 × 3 here).
    const std::string big_tiles = dir + "/tiles.exr";
    {
        const int w = 4, h = 3;
        std::vector<float> v(size_t(w) * h, 0.5f);
        Imf::Header header(w, h);
        header.setTileDescription(Imf::TileDescription(16, 16, Imf::ONE_LEVEL));
        Imf::FrameBuffer frame;
        for (const char* c : {"R", "G", "B"}) {
            header.channels().insert(c, Imf::Channel(Imf::FLOAT));
            frame.insert(c, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(v.data()), sizeof(float),
                                       sizeof(float) * w));
        }
        Imf::TiledOutputFile file(big_tiles.c_str(), header);
        file.setFrameBuffer(frame);
        file.writeTiles(0, file.numXTiles() - 1, 0, file.numYTiles() - 1);
    }
    REQUIRE_NOTHROW(read_exr(big_tiles));
    // "tiles\0tiledesc\0" size (4 bytes), then the tile width and height.
    patch_int(big_tiles, std::string("tiles\0tiledesc\0", 15), 15 + 4, 65536);
    patch_int(big_tiles, std::string("tiles\0tiledesc\0", 15), 15 + 8, 65536);
    CHECK_THROWS_WITH(read_exr(big_tiles), Catch::Contains("tiles.exr") &&
                                               Catch::Contains("its tiles of 4294967296 pixels") &&
                                               Catch::Contains("more than the memory budget"));
}

TEST_CASE("Channels with an empty name or layer around their '.' are an InputError") {
    // Written with OpenEXR directly, as another program might: "N." and ".Z" next to R, G,
    // B. Read as layers they would be written back as "N." and "Z" (fuzz_exr found merge
    // failing on the first with an internal error; its input is fuzz/regressions/exr/).
    const std::string dir = test::temp_dir("exr-dots");
    for (const char* odd : {"N.", ".Z"}) {
        const std::string path = dir + "/odd.exr";
        {
            const int w = 2, h = 1;
            std::vector<float> v(w * h, 0.5f);
            Imf::Header header(w, h);
            Imf::FrameBuffer frame;
            for (const char* c : {"R", "G", "B", odd}) {
                header.channels().insert(c, Imf::Channel(Imf::FLOAT));
                frame.insert(c, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(v.data()),
                                           sizeof(float), sizeof(float) * w));
            }
            Imf::OutputFile file(path.c_str(), header);
            file.setFrameBuffer(frame);
            file.writePixels(h);
        }
        INFO(odd);
        try {
            read_exr(path);
            FAIL("expected an InputError");
        } catch (const InputError& e) {
            CHECK(e.file == path);
            CHECK_THAT(e.what(), Catch::Contains(std::string("channel '") + odd + "' has an empty"));
        }
    }
}
