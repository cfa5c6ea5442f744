// GPU (our BVH in GLSL) vs Embree on the same Scene IR, rays and random numbers.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "io/compare.h"
#include "scene/loader.h"

using namespace lantern;

TEST_CASE("primary hits agree with Embree on the Cornell box") {
    Scene scene = builtin_cornell_box();
    scene.film.width = scene.film.height = 256;
    test::HitAgreement a = test::compare_primary_hits(scene);
    INFO("same primitive: " << a.same_prim << " / " << a.rays);
    CHECK(a.same_fraction() >= 0.9999);
    CHECK(a.hits > a.rays * 9 / 10);
    CHECK(a.max_rel_t_error <= 1e-5);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("primary hits agree with Embree on the Stanford bunny") {
    std::string path = test::shared_data_path("meshes/bunny.glb");
    SKIP_WITHOUT(path);
    Scene scene = load_scene_file(path);
    scene.film.width = scene.film.height = 256;
    test::HitAgreement a = test::compare_primary_hits(scene);
    INFO("same primitive: " << a.same_prim << " / " << a.rays << ", hits " << a.hits);
    CHECK(a.same_fraction() >= 0.9999);
    CHECK(a.hits > a.rays / 10);
    CHECK(a.max_rel_t_error <= 1e-5);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("primary hits agree with Embree on analytic spheres") {
    Scene scene = load_scene_file(test::source_path("scenes/furnace/white-furnace.json"));
    scene.film.width = scene.film.height = 128;
    test::HitAgreement a = test::compare_primary_hits(scene);
    CHECK(a.same_fraction() >= 0.9999);
    CHECK(a.hits > 1000);
    CHECK(a.max_rel_t_error <= 1e-5);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("the path-traced Cornell box agrees with Embree (same seed, 64x64, 16 spp)") {
    Scene scene = builtin_cornell_box();
    scene.film.width = scene.film.height = 64;
    Image gpu = test::render_image(Backend::gpu, scene, 16);
    Image cpu = test::render_image(Backend::embree, scene, 16);
    CHECK_BACKENDS_AGREE(gpu, cpu);
    CHECK(mean_rgb(cpu).y > 0.05);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("the agreement check fails for a uniform 1% bias on one backend, and for 0.1%") {
    Scene scene = builtin_cornell_box();
    scene.film.width = scene.film.height = 32;
    Image gpu = test::render_image(Backend::gpu, scene, 4);
    Image cpu = test::render_image(Backend::embree, scene, 4);
    const test::Agreement honest = test::backends_agree(gpu, cpu);
    INFO(honest.why);
    REQUIRE(honest.ok);
    for (float bias : {1.01f, 1.001f}) {
        Image biased = gpu;
        for (float& v : biased.rgb) v *= bias;
        const test::Agreement a = test::backends_agree(biased, cpu);
        INFO("bias " << bias << ": " << a.why);
        CHECK_FALSE(a.ok);
    }
    // One channel only: the relative MSE of a 1% bias on green alone is 1/3 of the whole's.
    Image green = gpu;
    for (size_t i = 1; i < green.rgb.size(); i += 3) green.rgb[i] *= 1.01f;
    const test::Agreement g = test::backends_agree(green, cpu);
    INFO("green biased by 1%: " << g.why);
    CHECK_FALSE(g.ok);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("the same scene, seed and device give a bit-identical image") {
    Scene scene = builtin_cornell_box();
    scene.film.width = scene.film.height = 32;
    Image a = test::render_image(Backend::gpu, scene, 4);
    Image b = test::render_image(Backend::gpu, scene, 4);
    CHECK(a.rgb == b.rgb);
    scene.film.seed = 99;
    Image c = test::render_image(Backend::gpu, scene, 4);
    CHECK(a.rgb != c.rgb);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("passes merge exactly: 8 spp + 8 spp at offset 8 equals 16 spp") {
    Scene scene = builtin_cornell_box();
    scene.film.width = scene.film.height = 32;
    Image first = test::render_image(Backend::gpu, scene, 8, 0);
    Image second = test::render_image(Backend::gpu, scene, 8, 8);
    Image whole = test::render_image(Backend::gpu, scene, 16, 0);
    double max_err = 0.0;
    for (size_t i = 0; i < whole.rgb.size(); ++i) {
        double merged = 0.5 * (double(first.rgb[i]) + double(second.rgb[i]));
        max_err = std::max(max_err, std::abs(merged - whole.rgb[i]) / (1e-3 + std::abs(whole.rgb[i])));
    }
    CHECK(max_err < 1e-4);
    CHECK_NO_VALIDATION_MESSAGES();
}
