// The curvature view (engine/integrator/curvature.h): its colour ramp, and the torus demo
// on both backends: red where the torus curves like a sphere, blue in its hole, grey on the
// floor (boundary vertices only).
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "integrator/curvature.h"
#include "integrator/integrator.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace lantern;

TEST_CASE("curvature view: the ramp runs blue, white, red and clamps, and no curvature is grey") {
    const glm::vec3 zero = curvature_colour(0.0, 2.0);
    const glm::vec3 plus = curvature_colour(2.0, 2.0), minus = curvature_colour(-2.0, 2.0);
    CHECK(zero == glm::vec3(1.0f));
    CHECK(plus.r > 0.8f);
    CHECK(plus.b < 0.2f);
    CHECK(minus.b > 0.8f);
    CHECK(minus.r < 0.2f);
    CHECK(curvature_colour(20.0, 2.0) == plus);
    CHECK(curvature_colour(-20.0, 2.0) == minus);
    const glm::vec3 half = curvature_colour(1.0, 2.0);
    CHECK(half.r == Approx(1.0f + 0.5f * (plus.r - 1.0f)));
    const glm::vec3 none = curvature_colour(std::nan(""), 2.0);
    CHECK(none.r == none.g);
    CHECK(none.g == none.b);
    CHECK(none.r < 0.5f);
}

TEST_CASE("curvature view: the torus demo agrees on both backends, red outside, blue in the hole") {
    Scene scene = load_scene_file(test::source_path("scenes/geometry/curvature.json"));
    scene.film.width = 64;
    scene.film.height = 48;
    Scene adapted = scene;
    adapt_scene_to_integrator(adapted);
    // The torus (R 1, r 0.4): K from -1 / (r (R - r)) = -4.17 to 1 / (r (R + r)) = 1.79; a
    // third of its vertices have K < -1.79, so the 95th percentile of |K| lies between.
    CHECK(adapted.curvature_view_scale > 1.79f);
    CHECK(adapted.curvature_view_scale < 4.17f);
    const Image gpu = test::render_image(Backend::gpu, scene, 2);
    const Image cpu = test::render_image(Backend::embree, scene, 2);
    CHECK_BACKENDS_AGREE(gpu, cpu);
    // The camera sees more of the outside (K > 0) than of the hole (K < 0), and the floor.
    size_t red = 0, blue = 0, grey = 0;
    for (size_t i = 0; i < cpu.pixel_count(); ++i) {
        const glm::vec3 c(cpu.rgb[3 * i], cpu.rgb[3 * i + 1], cpu.rgb[3 * i + 2]);
        if (c.r > c.b + 0.1f) ++red;
        if (c.b > c.r + 0.1f) ++blue;
        if (c.r > 0.05f && std::abs(c.r - c.g) < 1e-3f * c.r && std::abs(c.g - c.b) < 1e-3f * c.r)
            ++grey;
    }
    INFO(red << " red, " << blue << " blue, " << grey << " grey pixels of " << cpu.pixel_count());
    CHECK(blue > cpu.pixel_count() / 50);
    CHECK(double(red) > 1.1 * double(blue)); // 521 and 439 measured; swapped signs fail
    CHECK(grey > cpu.pixel_count() / 10);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("curvature view: mean curvature colours the whole torus red, on both backends") {
    // H = (1/r + cos v / (R + r cos v)) / 2 on the torus (R 1, r 0.4) runs from 1.79 outside
    // to 0.42 in the hole: positive everywhere, where K is negative in the hole. The scale is
    // the 95th percentile of |H|, so between the two.
    Scene scene = load_scene_file(test::source_path("scenes/geometry/curvature.json"));
    scene.film.width = 64;
    scene.film.height = 48;
    scene.curvature_view_mean = true;
    Scene adapted = scene;
    adapt_scene_to_integrator(adapted);
    CHECK(adapted.curvature_view_scale > 0.42f);
    CHECK(adapted.curvature_view_scale < 1.79f);
    const Image gpu = test::render_image(Backend::gpu, scene, 2);
    const Image cpu = test::render_image(Backend::embree, scene, 2);
    CHECK_BACKENDS_AGREE(gpu, cpu);
    size_t red = 0, blue = 0;
    for (size_t i = 0; i < cpu.pixel_count(); ++i) {
        const glm::vec3 c(cpu.rgb[3 * i], cpu.rgb[3 * i + 1], cpu.rgb[3 * i + 2]);
        if (c.r > c.b + 0.1f) ++red;
        if (c.b > c.r + 0.1f) ++blue;
    }
    INFO(red << " red, " << blue << " blue pixels of " << cpu.pixel_count());
    CHECK(blue == 0);
    CHECK(red > cpu.pixel_count() / 20);
}
