#include "io/compare.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace lantern;

namespace {

Image filled(uint32_t w, uint32_t h, float value) {
    Image img = make_image(w, h);
    for (float& v : img.rgb) v = value;
    return img;
}

} // namespace

TEST_CASE("compare_images on constant images") {
    ImageDiff d = compare_images(filled(4, 2, 1.0f), filled(4, 2, 0.5f));
    CHECK(d.pixels == 8);
    CHECK(d.rmse == Approx(0.5));
    CHECK(d.relative_mse == Approx(0.25 / (0.25 + 1e-2)));
    CHECK(d.max_abs_error == Approx(0.5));
    CHECK(d.mean_a == Approx(1.0));
    CHECK(d.mean_b == Approx(0.5));

    ImageDiff same = compare_images(filled(3, 3, 0.7f), filled(3, 3, 0.7f));
    CHECK(same.rmse == 0.0);
    CHECK(same.relative_mse == 0.0);
    CHECK(same.max_abs_error == 0.0);
}

TEST_CASE("compare_images with one differing channel") {
    Image a = filled(2, 2, 0.0f);
    Image b = filled(2, 2, 0.0f);
    a.set(1, 1, {0.0f, 2.0f, 0.0f}); // one of 12 values differs by 2 against a black reference
    ImageDiff d = compare_images(a, b);
    CHECK(d.rmse == Approx(std::sqrt(4.0 / 12.0)));
    CHECK(d.relative_mse == Approx(4.0 / 1e-2 / 12.0));
    CHECK(d.max_abs_error == Approx(2.0));
    CHECK(d.mean_a == Approx(2.0 / 12.0));
    CHECK(d.mean_b == 0.0);
}

TEST_CASE("compare_images lets NaN through so thresholds fail") {
    Image a = filled(2, 1, 0.0f);
    a.rgb[0] = std::nanf("");
    ImageDiff d = compare_images(a, filled(2, 1, 0.0f));
    CHECK(std::isnan(d.rmse));
    CHECK(std::isnan(d.max_abs_error));
}

TEST_CASE("compare_images rejects mismatched sizes") {
    CHECK_THROWS_AS(compare_images(filled(2, 2, 0.0f), filled(2, 3, 0.0f)),
                    std::invalid_argument);
    CHECK_THROWS_AS(compare_images(filled(4, 1, 0.0f), filled(1, 4, 0.0f)),
                    std::invalid_argument);
    CHECK_THROWS_AS(compare_images(Image{2, 2, {}}, filled(2, 2, 0.0f)), std::invalid_argument);
    ImageDiff empty = compare_images(Image{}, Image{});
    CHECK(empty.pixels == 0);
    CHECK(empty.rmse == 0.0);
}

TEST_CASE("mean_rgb averages each channel") {
    Image img = make_image(2, 1);
    img.set(0, 0, {1.0f, 2.0f, 3.0f});
    img.set(1, 0, {3.0f, 4.0f, 5.0f});
    glm::dvec3 m = mean_rgb(img);
    CHECK(m.x == Approx(2.0));
    CHECK(m.y == Approx(3.0));
    CHECK(m.z == Approx(4.0));
    CHECK(mean_rgb(Image{}) == glm::dvec3(0.0));
}
