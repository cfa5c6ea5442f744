// The FLIP-like perceptual error: zero for equal images, larger for larger visible changes.
#include "io/flip.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace lantern;

namespace {

Image filled(uint32_t w, uint32_t h, glm::vec3 c) {
    Image img = make_image(w, h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            img.set(x, y, c);
    return img;
}

// A grey image with deterministic noise of the given amplitude.
Image noisy(uint32_t w, uint32_t h, float amplitude) {
    Image img = filled(w, h, glm::vec3(0.4f));
    uint32_t state = 12345u;
    for (float& v : img.rgb) {
        state = state * 1664525u + 1013904223u;
        v += amplitude * (float(state >> 8) / float(1u << 24) - 0.5f);
    }
    return img;
}

} // namespace

TEST_CASE("FLIP is 0 for identical images and large for black against white") {
    Image a = noisy(24, 16, 0.2f);
    FlipResult same = flip_error(a, a);
    CHECK(same.mean == 0.0);
    CHECK(same.max == 0.0);
    REQUIRE(same.error.size() == 24 * 16);

    FlipResult bw = flip_error(filled(16, 16, glm::vec3(0.0f)), filled(16, 16, glm::vec3(1.0f)));
    INFO("black vs white " << bw.mean);
    CHECK(bw.mean > 0.9);
    CHECK(bw.max <= 1.0);
    // Green against blue is the largest colour difference there is.
    FlipResult gb = flip_error(filled(16, 16, {0, 1, 0}), filled(16, 16, {0, 0, 1}));
    CHECK(gb.mean == Approx(1.0).margin(1e-4));
}

TEST_CASE("FLIP grows with the amount of noise and sees edges") {
    Image ref = filled(32, 32, glm::vec3(0.4f));
    double e1 = flip_error(noisy(32, 32, 0.02f), ref).mean;
    double e2 = flip_error(noisy(32, 32, 0.1f), ref).mean;
    double e3 = flip_error(noisy(32, 32, 0.4f), ref).mean;
    INFO(e1 << " " << e2 << " " << e3);
    CHECK(e1 > 0.0);
    CHECK(e1 < e2);
    CHECK(e2 < e3);

    // A thin bright line the reference lacks is visible where it is, not far away.
    Image line = ref;
    for (uint32_t y = 0; y < 32; ++y)
        line.set(16, y, glm::vec3(0.9f));
    FlipResult f = flip_error(line, ref);
    CHECK(f.error[5 * 32 + 16] > 0.3f);
    CHECK(f.error[5 * 32 + 1] < 0.05f);
}

TEST_CASE("FLIP compares display values: exposure matters, and sizes must match") {
    Image a = filled(8, 8, glm::vec3(4.0f)), b = filled(8, 8, glm::vec3(8.0f));
    CHECK(flip_error(a, b).mean == Approx(0.0).margin(1e-6)); // both clip to white
    FlipOptions dark;
    dark.display.exposure = -4.0f;
    CHECK(flip_error(a, b, dark).mean > 0.1);
    CHECK_THROWS_AS(flip_error(filled(2, 2, glm::vec3(0)), filled(2, 3, glm::vec3(0))),
                    std::invalid_argument);
}

TEST_CASE("the error heat map runs from dark to bright") {
    std::vector<uint8_t> bytes = error_heatmap({0.0f, 0.5f, 1.0f});
    REQUIRE(bytes.size() == 9);
    auto lum = [&](int i) {
        return 0.2126 * bytes[3 * i] + 0.7152 * bytes[3 * i + 1] + 0.0722 * bytes[3 * i + 2];
    };
    CHECK(lum(0) < 10);
    CHECK(lum(0) < lum(1));
    CHECK(lum(1) < lum(2));
    CHECK(lum(2) > 200);
}
