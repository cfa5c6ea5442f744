// The "textures" section and the environment: procedural patterns, image files decoded to
// linear texels (sRGB for colours, linear for data), and the errors of bad textures.
#include "image_fixtures.h"
#include "scene/image_texture.h"
#include "scene_test_util.h"

#include "io/exr.h"

#include <stb_image.h>

#include <cmath>
#include <filesystem>
#include <limits>

using namespace lantern;
using lantern::test::check_scene_error_at;
using lantern::test::expect_input_error;
using lantern::test::png_bytes;
using lantern::test::temp_dir;
using lantern::test::write_file;

namespace {

// A 2×2 RGB PNG: red, mid green / blue, white (row 0 first).
std::string quad_png() {
    return png_bytes(2, 2, 3, {255, 0, 0, 0, 128, 0, 0, 0, 255, 255, 255, 255});
}

// A scene file in `dir` with `body` as its JSON, loaded from there.
Scene load_in(const std::string& dir, const std::string& body) {
    std::string path = dir + "/scene.json";
    write_file(path, body);
    return load_scene_file(path);
}

InputError error_in(const std::string& dir, const std::string& body) {
    return expect_input_error([&] { load_in(dir, body); });
}

void write_exr_2x1(const std::string& path) {
    Image image = make_image(2, 1);
    image.set(0, 0, {2.0f, 0.5f, 0.25f});
    image.set(1, 0, {-1.0f, std::numeric_limits<float>::quiet_NaN(), 3.0f});
    write_exr(path, image, {}, ImageMetadata{});
}

} // namespace

TEST_CASE("textures: procedural patterns and their defaults", "[textures]") {
    Scene s = load_scene_json(R"({"textures": {
        "bricks": {"type": "brick"},
        "tiles":  {"type": "brick", "color_a": [0.1, 0.2, 0.3], "color_b": [1, 1, 1],
                   "scale": 4, "mortar": 0.05},
        "board":  {"type": "checker", "scale": 2},
        "clouds": {"type": "perlin", "octaves": 6, "scale": 3},
        "oak":    {"type": "wood"}
      }})",
                              "t.json", "");
    REQUIRE(s.textures.size() == 5);
    const Texture& bricks = s.textures[0];
    CHECK(bricks.name == "bricks");
    CHECK(bricks.kind == TextureKind::brick);
    CHECK(bricks.scale == 10.0f); // the notes' 10 × u, 10 × v
    CHECK(bricks.param == 0.1f);  // and their 0.1 mortar
    CHECK(bricks.texels.empty());
    const Texture& tiles = s.textures[1];
    CHECK(tiles.color_a == glm::vec3(0.1f, 0.2f, 0.3f));
    CHECK(tiles.color_b == glm::vec3(1.0f));
    CHECK(tiles.scale == 4.0f);
    CHECK(tiles.param == 0.05f);
    CHECK(s.textures[2].kind == TextureKind::checker);
    CHECK(s.textures[2].scale == 2.0f);
    CHECK(s.textures[3].kind == TextureKind::perlin);
    CHECK(s.textures[3].param == 6.0f);
    CHECK(s.textures[3].scale == 3.0f);
    CHECK(s.textures[4].kind == TextureKind::wood);
    CHECK(s.textures[4].param == 1.0f);
    // Early wood darker than late wood.
    CHECK(s.textures[4].color_a.x < s.textures[4].color_b.x);
}

TEST_CASE("textures: bad procedural textures", "[textures][errors]") {
    check_scene_error_at(R"({"textures": {"t": {"type": "marble"}}})", "textures.t.type",
                         "\"marble\"",
                         "unknown texture type 'marble' (expected one of: image, brick, checker, "
                         "perlin, wood, voronoi)");
    check_scene_error_at(R"({"textures": {"t": {"type": "voronoi", "pattern": "f3"}}})",
                         "textures.t.pattern", "\"f3\"",
                         "unknown Voronoi pattern 'f3' (expected f1, borders or cells)");
    check_scene_error_at(R"({"textures": {"t": {"type": "voronoi", "octaves": 2}}})",
                         "textures.t.octaves", "\"octaves\"", "unknown key 'octaves'");
    check_scene_error_at(R"({"textures": {"t": {"type": "checker", "mortar": 0.1}}})",
                         "textures.t.mortar", "\"mortar\"", "unknown key 'mortar'");
    check_scene_error_at(R"({"textures": {"t": {"type": "perlin", "octaves": 9}}})",
                         "textures.t.octaves", "9", "expected an integer in [1, 8]");
    check_scene_error_at(R"({"textures": {"t": {"type": "wood", "octaves": 1.5}}})",
                         "textures.t.octaves", "1.5", "expected an integer");
    check_scene_error_at(R"({"textures": {"t": {"type": "brick", "scale": 0}}})",
                         "textures.t.scale", "0}", "expected a number > 0");
    check_scene_error_at(R"({"textures": {"t": {"type": "brick", "mortar": 1}}})",
                         "textures.t.mortar", "1}", "expected a mortar width below 1");
    check_scene_error_at(R"({"textures": {"t": {"type": "brick", "color_a": [0, 2, 0]}}})",
                         "textures.t.color_a[1]", "2,", "expected a number in [0, 1]");
    check_scene_error_at(R"({"textures": {"t": {"scale": 1}}})", "textures.t", "{\"scale\"",
                         "missing required key 'type'");
    check_scene_error_at(R"({"textures": []})", "textures", "[]",
                         "expected an object but found an array");
}

TEST_CASE("textures: images decode to linear texels, sRGB for colours only", "[textures]") {
    std::string dir = temp_dir("textures");
    write_file(dir + "/quad.png", quad_png());
    Scene s = load_in(dir, R"({
      "textures": {
        "colour":   {"type": "image", "file": "quad.png"},
        "bumps":    {"type": "image", "file": "quad.png"},
        "forced":   {"type": "image", "file": "quad.png", "srgb": false},
        "unused":   {"type": "image", "file": "quad.png"}
      },
      "materials": {
        "a": {"type": "metal_rough", "base_color_texture": "colour", "normal_texture": "bumps",
              "metal_rough_texture": "bumps"},
        "b": {"type": "diffuse", "base_color_texture": "forced"}
      }})");
    REQUIRE(s.textures.size() == 4);
    for (const Texture& t : s.textures) {
        CHECK(t.kind == TextureKind::image);
        CHECK(t.width == 2);
        CHECK(t.height == 2);
        REQUIRE(t.texels.size() == 4);
    }
    const float mid_srgb = srgb_to_linear(128.0f / 255.0f);
    CHECK(mid_srgb == Approx(0.2158605f).epsilon(1e-5));
    const Texture& colour = s.textures[0];
    CHECK(colour.srgb_decoded);
    CHECK(colour.texels[0] == glm::vec4(1, 0, 0, 1)); // row 0 first
    CHECK(colour.texels[1].y == Approx(mid_srgb));
    CHECK(colour.texels[2] == glm::vec4(0, 0, 1, 1));
    CHECK(colour.texels[3] == glm::vec4(1, 1, 1, 1));
    // A normal (and metallic-roughness) map keeps its stored values.
    CHECK_FALSE(s.textures[1].srgb_decoded);
    CHECK(s.textures[1].texels[1].y == Approx(128.0f / 255.0f));
    CHECK_FALSE(s.textures[2].srgb_decoded);
    CHECK(s.textures[2].texels[1].y == Approx(128.0f / 255.0f));
    // An image nobody uses is taken to be a colour.
    CHECK(s.textures[3].srgb_decoded);
}

TEST_CASE("textures: an image's wrap modes, filter and uv transform", "[textures]") {
    std::string dir = temp_dir("textures-sampler");
    write_file(dir + "/quad.png", quad_png());
    Scene s = load_in(dir, R"({
      "textures": {
        "plain": {"type": "image", "file": "quad.png"},
        "set":   {"type": "image", "file": "quad.png", "wrap": ["clamp", "mirror"],
                  "filter": "nearest",
                  "uv_transform": {"offset": [0.5, 0], "rotation": 90, "scale": [2, 3]}},
        "both":  {"type": "image", "file": "quad.png", "wrap": "mirror",
                  "uv_transform": {"scale": 4}}
      }})");
    REQUIRE(s.textures.size() == 3);
    CHECK(s.textures[0].wrap_u == TextureWrap::repeat);
    CHECK_FALSE(s.textures[0].nearest);
    CHECK(s.textures[0].uv_matrix == glm::mat2(1.0f));
    const Texture& t = s.textures[1];
    CHECK(t.wrap_u == TextureWrap::clamp);
    CHECK(t.wrap_v == TextureWrap::mirror);
    CHECK(t.nearest);
    // As glTF's KHR_texture_transform: u' = 3 v + 0.5, v' = -2 u for a quarter turn.
    const glm::vec2 uv = t.uv_matrix * glm::vec2(0.25f, 0.5f) + t.uv_offset;
    CHECK(uv.x == Approx(2.0f));
    CHECK(uv.y == Approx(-0.5f));
    CHECK(s.textures[2].wrap_v == TextureWrap::mirror);
    CHECK(s.textures[2].uv_matrix == glm::mat2(4.0f));
    check_scene_error_at(R"({"textures": {"t": {"type": "image", "file": "quad.png", "wrap": "tile"}}})",
                         "textures.t.wrap", "\"tile\"",
                         "unknown wrap mode 'tile' (expected one of: repeat, clamp, mirror)");
    check_scene_error_at(R"({"textures": {"t": {"type": "image", "file": "quad.png", "filter": "cubic"}}})",
                         "textures.t.filter", "\"cubic\"", "unknown filter 'cubic'");
    check_scene_error_at(R"({"textures": {"t": {"type": "image", "file": "quad.png",
                         "uv_transform": {"scale": [1, 0]}}}})",
                         "textures.t.uv_transform.scale", "[1, 0]", "expected a nonzero scale");
}

TEST_CASE("textures: OpenEXR images are linear", "[textures]") {
    std::string dir = temp_dir("textures-exr");
    write_exr_2x1(dir + "/sky.exr");
    Scene s = load_in(dir, R"({"textures": {"hdr": {"type": "image", "file": "sky.exr"}},
                             "materials": {"m": {"type": "diffuse", "emission_texture": "hdr"}}})");
    REQUIRE(s.textures.size() == 1);
    const Texture& t = s.textures[0];
    CHECK_FALSE(t.srgb_decoded);
    REQUIRE(t.texels.size() == 2);
    CHECK(t.texels[0] == glm::vec4(2.0f, 0.5f, 0.25f, 1.0f));
    // Negative and NaN values cannot be radiance.
    CHECK(t.texels[1] == glm::vec4(0.0f, 0.0f, 3.0f, 1.0f));

    InputError e = error_in(dir, R"({"textures": {"hdr": {"type": "image", "file": "sky.exr",
                                                          "srgb": true}}})");
    CHECK(e.json_path == "textures.hdr.srgb");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("OpenEXR images are linear"));
}

TEST_CASE("textures: missing, broken and ambiguous image files", "[textures][errors]") {
    std::string dir = temp_dir("textures-bad");
    write_file(dir + "/quad.png", quad_png());
    write_file(dir + "/broken.png", "this is not a PNG file at all");
    write_file(dir + "/photo.bmp", "BM");
    {
        InputError e =
            error_in(dir, R"({"textures": {"t": {"type": "image", "file": "nope.png"}}})");
        INFO(e.what());
        CHECK(e.json_path == "textures.t.file");
        CHECK(e.line == 1);
        CHECK(e.column == 46);
        CHECK_THAT(e.what_is_wrong, Catch::Contains("image file 'nope.png' not found"));
        CHECK_THAT(e.what_is_wrong, Catch::Contains(dir + "/nope.png"));
    }
    {
        InputError e =
            error_in(dir, R"({"textures": {"t": {"type": "image", "file": "broken.png"}}})");
        INFO(e.what());
        CHECK(e.json_path == "textures.t.file");
        CHECK_THAT(e.what_is_wrong, Catch::Contains("cannot read image"));
        CHECK_THAT(e.what_is_wrong, Catch::Contains("broken.png"));
        CHECK_THAT(e.what_is_wrong, Catch::Contains("cannot decode image"));
    }
    {
        InputError e =
            error_in(dir, R"({"textures": {"t": {"type": "image", "file": "photo.bmp"}}})");
        CHECK(e.json_path == "textures.t.file");
        CHECK_THAT(
            e.what_is_wrong,
            Catch::Contains("expected a .png, .jpg, .jpeg or .exr file but found 'photo.bmp'"));
    }
    {
        // One image as both a colour and a normal map: sRGB or not is ambiguous.
        InputError e = error_in(dir, R"({"textures": {"t": {"type": "image", "file": "quad.png"}},
            "materials": {"m": {"type": "diffuse", "base_color_texture": "t",
                                "normal_texture": "t"}}})");
        CHECK(e.json_path == "textures.t.file");
        CHECK_THAT(e.what_is_wrong, Catch::Contains("used both as a colour"));
        // Saying which resolves it.
        Scene s = load_in(dir, R"({"textures": {"t": {"type": "image", "file": "quad.png",
                                                     "srgb": true}},
            "materials": {"m": {"type": "diffuse", "base_color_texture": "t",
                                "normal_texture": "t"}}})");
        CHECK(s.textures[0].srgb_decoded);
    }
    {
        // A header claiming a 20000-pixel-wide image is refused before anything is decoded.
        std::string huge = png_bytes(1, 1, 3, {1, 2, 3});
        huge[16] = 0;
        huge[17] = 0;
        huge[18] = char(0x4e);
        huge[19] = char(0x20); // width 20000, big-endian
        write_file(dir + "/huge.png", huge);
        InputError e =
            error_in(dir, R"({"textures": {"t": {"type": "image", "file": "huge.png"}}})");
        INFO(e.what());
        CHECK(e.json_path == "textures.t.file");
        CHECK_THAT(e.what_is_wrong,
                   Catch::Contains("image is 20000×1, larger than textures may be"));
    }
    {
        // A chunk longer than the file: stb_image would allocate what the IDAT length declares
        // (1.3 GB here) before finding the data missing. The same for a file cut short.
        std::string claims = png_bytes(2, 2, 3, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
        REQUIRE(claims.compare(37, 4, "IDAT") == 0);
        const std::string cut = claims.substr(0, claims.size() - 20);
        claims[33] = char(0x4e);
        claims[34] = char(0x2e);
        claims[35] = char(0x44);
        claims[36] = char(0x4c);
        write_file(dir + "/claims.png", claims);
        write_file(dir + "/cut.png", cut);
        for (const char* name : {"claims.png", "cut.png"}) {
            InputError e = error_in(dir, std::string(R"({"textures": {"t": {"type": "image", "file": ")") +
                                             name + R"("}}})");
            INFO(e.what());
            CHECK(e.json_path == "textures.t.file");
            CHECK_THAT(e.what_is_wrong, Catch::Contains("PNG chunk 'IDAT' at byte 33 declares"));
            CHECK_THAT(e.what_is_wrong, Catch::Contains("(truncated or corrupt PNG)"));
        }
        InputError e = error_in(dir, R"({"textures": {"t": {"type": "image", "file": "claims.png"}}})");
        CHECK_THAT(e.what_is_wrong, Catch::Contains("declares 1311654988 bytes"));
    }
    check_scene_error_at(R"({"textures": {"t": {"type": "image"}}})", "textures.t", "{\"type\"",
                         "missing required key 'file'");
    check_scene_error_at(R"({"textures": {"t": {"type": "image", "file": "a.png", "srgb": 1}}})",
                         "textures.t.file", "\"a.png\"", "image file 'a.png' not found");
}

TEST_CASE("environment: an equirectangular image replaces the background", "[textures]") {
    std::string dir = temp_dir("environment");
    write_exr_2x1(dir + "/sky.exr");
    write_file(dir + "/quad.png", quad_png());
    Scene s = load_in(dir, R"({"textures": {"b": {"type": "brick"}},
                             "environment": {"file": "sky.exr", "intensity": 2.5}})");
    REQUIRE(s.textures.size() == 2);
    CHECK(s.environment.texture == 1);
    CHECK(s.environment.intensity == 2.5f);
    CHECK(s.textures[1].width == 2);
    CHECK(s.textures[1].texels[0].x == 2.0f);
    CHECK(s.background == glm::vec3(0.0f));
    CHECK(s.has_emitters()); // the sky lights the scene
    // An 8-bit environment holds sRGB-encoded radiance.
    Scene png = load_in(dir, R"({"environment": {"file": "quad.png"}})");
    CHECK(png.environment.intensity == 1.0f);
    CHECK(png.textures[png.environment.texture].srgb_decoded);
    Scene dark = load_in(dir, R"({"environment": {"file": "sky.exr", "intensity": 0}})");
    CHECK_FALSE(dark.has_emitters());

    InputError both =
        error_in(dir, R"({"background": [1, 1, 1], "environment": {"file": "sky.exr"}})");
    CHECK(both.json_path == "environment");
    CHECK_THAT(both.what_is_wrong, Catch::Contains("cannot be combined with 'background'"));
    InputError missing = error_in(dir, R"({"environment": {"file": "none.exr"}})");
    CHECK(missing.json_path == "environment.file");
    CHECK_THAT(missing.what_is_wrong, Catch::Contains("image file 'none.exr' not found"));
    check_scene_error_at(R"({"environment": {"file": "sky.exr", "intensity": -1}})",
                         "environment.file", "\"sky.exr\"", "not found");
    check_scene_error_at(R"({"environment": {"image": "sky.exr"}})", "environment.image",
                         "\"image\"", "unknown key 'image'");
    InputError negative = error_in(dir, R"({"environment": {"file": "sky.exr", "intensity": -1}})");
    CHECK(negative.json_path == "environment.intensity");
    CHECK_THAT(negative.what_is_wrong, Catch::Contains("expected a number >= 0"));
}

TEST_CASE("textures: JPEGs decode by libjpeg-turbo as stb_image decodes them, and broken ones are errors",
          "[textures][errors]") {
    // Every JPEG seed of the fuzz corpus (baseline, optimised, restart markers, grey,
    // progressive), against stb_image's decode of the same bytes: two decoders, one image
    // (their IDCTs and chroma upsampling differ a little: the mean is compared).
    size_t compared = 0;
    for (const auto& entry : std::filesystem::directory_iterator(test::source_path("fuzz/corpus/texture"))) {
        const std::string path = entry.path().string();
        if (entry.path().extension() != ".jpg") continue;
        const std::string bytes = test::read_file(path);
        const Texture t = decode_image_texture(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
                                               false, path, "");
        int w = 0, h = 0, comp = 0;
        unsigned char* ref = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                                   int(bytes.size()), &w, &h, &comp, 4);
        REQUIRE(ref != nullptr);
        INFO(path);
        REQUIRE(int(t.width) == w);
        REQUIRE(int(t.height) == h);
        double sum = 0.0;
        for (size_t i = 0; i < t.texels.size(); ++i)
            for (int c = 0; c < 3; ++c) sum += std::abs(t.texels[i][c] - ref[4 * i + size_t(c)] / 255.0f);
        stbi_image_free(ref);
        const double mean = sum / double(3 * t.texels.size());
        INFO("mean difference " << mean * 255.0 << " / 255");
        // Measured: 0 for grey, 0.03–0.16 / 255 for 4:4:4 and 4:2:0, 0.90 / 255 for 4:2:2
        // (the two upsample chroma differently).
        CHECK(mean < 1.2 / 255.0);
        ++compared;
    }
    CHECK(compared == 6);
    // The progressive JPEG that made stb_image read past its buffers, and a truncated one:
    // errors naming the file.
    const std::string crash = test::source_path("fuzz/regressions/texture/jpeg-progressive-stb-segv.jpg");
    const std::string bytes = test::read_file(crash);
    InputError e = test::expect_input_error([&] {
        decode_image_texture(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), true, crash, "");
    });
    CHECK(e.file == crash);
    CHECK_THAT(e.what_is_wrong, Catch::Contains("cannot decode JPEG"));
    const std::string good = test::read_file(test::source_path("fuzz/corpus/texture/jpeg-baseline-420.jpg"));
    const std::string cut = good.substr(0, good.size() / 2);
    e = test::expect_input_error([&] {
        decode_image_texture(reinterpret_cast<const unsigned char*>(cut.data()), cut.size(), true, "cut.jpg", "");
    });
    CHECK_THAT(e.what_is_wrong, Catch::Contains("cannot decode JPEG"));
}
