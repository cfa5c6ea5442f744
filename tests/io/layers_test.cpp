// AOV layers under their conventional EXR names, frame placement of crops, and what
// write_render_files does with NaN and Inf.
#include "core/error.h"
#include "io/aov.h"
#include "io/exr.h"
#include "io/render_files.h"
#include "support.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

namespace fs = std::filesystem;
using namespace lantern;

namespace {

std::set<std::string> channel_names(const std::string& path) {
    Imf::InputFile file(path.c_str());
    std::set<std::string> names;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
        names.insert(it.name());
    return names;
}

Image ramp(uint32_t w, uint32_t h) {
    Image img = make_image(w, h);
    for (size_t i = 0; i < img.rgb.size(); ++i)
        img.rgb[i] = float(i) * 0.25f;
    return img;
}

} // namespace

TEST_CASE("AOV layers carry the conventional EXR channel names") {
    const size_t n = 6;
    std::vector<ImageLayer> layers = {
        make_aov_layer(Aov::alpha, n),  make_aov_layer(Aov::albedo, n),
        make_aov_layer(Aov::normal, n), make_aov_layer(Aov::depth, n),
        make_aov_layer(Aov::ao, n),     make_aov_layer(Aov::steps, n)};
    for (const ImageLayer& l : layers)
        CHECK(l.data.size() == n * l.channels.size());
    const std::string path = test::temp_dir("aov-names") + "/aov.exr";
    write_exr(path, ramp(3, 2), layers, {});
    CHECK(channel_names(path) == std::set<std::string>{"R", "G", "B", "A", "albedo.R", "albedo.G",
                                                       "albedo.B", "N.X", "N.Y", "N.Z", "Z", "ao",
                                                       "steps"});
}

TEST_CASE("layers named by what they hold are renamed conventionally") {
    ImageLayer normal{"Normal", {"x", "y", "z"}, std::vector<float>(3, 1.0f)};
    ImageLayer depth{"depth", {"value"}, {2.0f}};
    ImageLayer other{"variance", {"R", "G", "B"}, std::vector<float>(3, 0.5f)};
    ImageLayer wrong_shape{"normal", {"X", "Y"}, std::vector<float>(2, 0.0f)};
    std::vector<ImageLayer> out = conventional_layers({normal, depth, other, wrong_shape});
    CHECK(out[0].name == "N");
    CHECK(out[0].channels == std::vector<std::string>{"X", "Y", "Z"});
    CHECK(out[0].data == normal.data);
    CHECK(out[1].name == "");
    CHECK(out[1].channels == std::vector<std::string>{"Z"});
    CHECK(out[2].name == "variance");
    CHECK(out[3].name == "normal"); // not the shape of a normal: left alone
}

TEST_CASE("a crop keeps its place in the frame (data window inside display window)") {
    const std::string path = test::temp_dir("exr-crop") + "/crop.exr";
    Image img = ramp(4, 3);
    img.set(0, 0, {9.0f, 8.0f, 7.0f});
    ImageLayer depth = make_aov_layer(Aov::depth, img.pixel_count());
    depth.data[0] = 42.0f;
    write_exr(path, img, {depth}, {}, FramePlacement{10, 8, 5, 2});
    ExrFile back = read_exr(path);
    CHECK(back.rgb.width == 4);
    CHECK(back.rgb.height == 3);
    CHECK(back.rgb.rgb == img.rgb);
    CHECK(back.rgb.at(0, 0) == glm::vec3(9.0f, 8.0f, 7.0f));
    CHECK(back.layers.at(0).data.at(0) == 42.0f);
    CHECK(back.placement.frame_width == 10);
    CHECK(back.placement.frame_height == 8);
    CHECK(back.placement.x == 5);
    CHECK(back.placement.y == 2);
    {
        Imf::InputFile file(path.c_str());
        CHECK(file.header().dataWindow().min.x == 5);
        CHECK(file.header().dataWindow().max.y == 4);
        CHECK(file.header().displayWindow().max.x == 9);
    }
    // A whole frame reads back as placed at the origin of itself.
    write_exr(path, img, {}, {});
    ExrFile whole = read_exr(path);
    CHECK(whole.placement.is_whole_frame(4, 3));
    CHECK_THROWS_AS(write_exr(path, img, {}, {}, FramePlacement{5, 5, 2, 0}),
                    std::invalid_argument);
}

TEST_CASE("write_render_files clamps NaN and Inf to 0, counts them and records the count") {
    const std::string dir = test::temp_dir("render-files");
    Image beauty = ramp(2, 2);
    beauty.rgb[1] = std::nanf("");
    beauty.rgb[5] = std::numeric_limits<float>::infinity();
    beauty.rgb[6] = -std::numeric_limits<float>::infinity();
    std::vector<ImageLayer> layers = {
        ImageLayer{"normal", {"X", "Y", "Z"}, std::vector<float>(12, 0.5f)},
        make_aov_layer(Aov::depth, 4)};
    layers[0].data[3] = std::nanf("");
    RenderFiles files;
    files.exr = dir + "/r.exr";
    files.png = dir + "/r.png";
    ImageMetadata meta;
    meta.ints["lantern:spp"] = 4;
    NonfiniteCounts counts = write_render_files(files, beauty, layers, meta);
    CHECK(counts.beauty == 3);
    CHECK(counts.layers == 1);
    CHECK(counts.total() == 4);
    CHECK(fs::exists(files.png));
    ExrFile back = read_exr(files.exr);
    for (float v : back.rgb.rgb)
        CHECK(std::isfinite(v));
    CHECK(back.rgb.rgb[1] == 0.0f);
    CHECK(back.rgb.rgb[5] == 0.0f);
    CHECK(back.rgb.rgb[2] == 0.5f);
    CHECK(find_int(back.meta, "lantern:nonfinite") == 4);
    CHECK(find_int(back.meta, "lantern:spp") == 4);
    CHECK(channel_names(files.exr).count("N.X") == 1);
    CHECK(channel_names(files.exr).count("Z") == 1);
    REQUIRE(back.layers.size() == 2);
    CHECK(back.layers[1].name == "N");
    CHECK(back.layers[1].data[3] == 0.0f);
}
