#include "io/png.h"
#include "support.h"

#include <catch2/catch.hpp>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb/stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <cmath>
#include <limits>
#include <memory>

using namespace lantern;

namespace {

// Writes one row of grey pixels with the given linear values and reads back the red
// channel of each, through a real PNG file.
std::vector<int> png_round_trip(const std::vector<float>& values, const PngOptions& options) {
    Image img = make_image(uint32_t(values.size()), 1);
    for (uint32_t x = 0; x < img.width; ++x) img.set(x, 0, glm::vec3(values[x]));
    const std::string path = test::temp_dir("png") + "/row.png";
    write_png(path, img, options);
    int w = 0, h = 0, n = 0;
    std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load(path.c_str(), &w, &h, &n, 3),
                                                     stbi_image_free);
    REQUIRE(pixels);
    REQUIRE(w == int(values.size()));
    REQUIRE(h == 1);
    REQUIRE(n == 3);
    std::vector<int> out;
    for (int x = 0; x < w; ++x) {
        // Grey in, grey out.
        CHECK(pixels.get()[3 * x] == pixels.get()[3 * x + 1]);
        CHECK(pixels.get()[3 * x] == pixels.get()[3 * x + 2]);
        out.push_back(pixels.get()[3 * x]);
    }
    return out;
}

} // namespace

TEST_CASE("PNG applies the exact sRGB transfer function") {
    const float nan = std::nanf("");
    const float inf = std::numeric_limits<float>::infinity();
    // 0.0031308 is the linear/power boundary; both sides of it land on 10.
    std::vector<float> in = {0.0f, 0.5f, 0.0031308f, 0.0031309f, 0.001f, 0.18f,
                             1.0f, 2.0f, -1.0f,     nan,        inf,    -inf};
    std::vector<int> expected = {0, 188, 10, 10, 3, 118, 255, 255, 0, 0, 0, 0};
    CHECK(png_round_trip(in, {}) == expected);
}

TEST_CASE("PNG exposure is in stops") {
    PngOptions plus_one;
    plus_one.exposure = 1.0f;
    CHECK(png_round_trip({0.25f, 0.09f}, plus_one) == std::vector<int>{188, 118});
    PngOptions minus_two;
    minus_two.exposure = -2.0f;
    CHECK(png_round_trip({2.0f}, minus_two) == std::vector<int>{188});
}

TEST_CASE("PNG filmic tone map follows the ACES fit and rolls highlights off") {
    PngOptions filmic;
    filmic.tonemap = ToneMap::filmic;
    // ACES fit: 1.0 → 0.8038, 0.18 → 0.2669, 4 → 0.9734 before sRGB encoding.
    CHECK(png_round_trip({0.0f, 0.18f, 1.0f, 4.0f, 1e30f}, filmic) ==
          std::vector<int>{0, 141, 232, 252, 255});
    CHECK(tonemap_value(std::numeric_limits<float>::infinity(), ToneMap::filmic) == 1.0f);
}

TEST_CASE("sRGB encoding is continuous and monotone") {
    float previous = srgb_encode(0.0f);
    for (int i = 1; i <= 1000; ++i) {
        float v = srgb_encode(float(i) / 1000.0f);
        CHECK(v > previous);
        previous = v;
    }
    CHECK(srgb_encode(0.0031308f) == Approx(srgb_encode(0.00313081f)).margin(1e-6));
    CHECK(srgb_encode(1.0f) == Approx(1.0f).margin(1e-6));
}

TEST_CASE("PNG rejects empty images and non-finite exposure") {
    const std::string path = test::temp_dir("png-bad") + "/bad.png";
    CHECK_THROWS_AS(write_png(path, Image{}, {}), std::invalid_argument);
    PngOptions bad;
    bad.exposure = std::nanf("");
    CHECK_THROWS_AS(write_png(path, make_image(1, 1), bad), std::invalid_argument);
}
