// Scenes of known radiance (../shared/reference/analytic.md), on both backends.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "io/compare.h"
#include "scene/loader.h"

using namespace lantern;

namespace {

void check_mean(const Image& image, double expected, double tolerance, const char* backend) {
    glm::dvec3 m = mean_rgb(image);
    INFO(backend << ": mean " << m.x << " " << m.y << " " << m.z << ", expected " << expected);
    CHECK(std::abs(m.x - expected) <= tolerance * expected);
    CHECK(std::abs(m.y - expected) <= tolerance * expected);
    CHECK(std::abs(m.z - expected) <= tolerance * expected);
}

} // namespace

TEST_CASE("furnace: inside an emitting sphere of albedo 0.5 and Le 0.5, L = 1 (within 1%)") {
    Scene scene = load_scene_file(test::source_path("scenes/furnace/emitting-sphere.json"));
    check_mean(test::render_gpu(scene, 64), 1.0, 0.01, "gpu");
    check_mean(test::render_embree(scene, 64), 1.0, 0.01, "embree");
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("furnace: a point light of intensity pi in a sphere of albedo 0.5, L = 1 (within 1%)") {
    Scene scene = load_scene_file(test::source_path("scenes/furnace/point-light-sphere.json"));
    check_mean(test::render_gpu(scene, 64), 1.0, 0.01, "gpu");
    check_mean(test::render_embree(scene, 64), 1.0, 0.01, "embree");
    // direct light alone: a / r² = 0.5
    scene.max_depth = 1;
    check_mean(test::render_gpu(scene, 16), 0.5, 0.02, "gpu, direct only");
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("white furnace: albedo-1 objects under a uniform sky of 1 are invisible") {
    Scene scene = load_scene_file(test::source_path("scenes/furnace/white-furnace.json"));
    Image gpu = test::render_gpu(scene, 64);
    check_mean(gpu, 1.0, 0.01, "gpu");
    // paths that leave before Russian roulette starts return exactly the background
    size_t exact = 0;
    for (float v : gpu.rgb) exact += std::abs(v - 1.0f) < 1e-4f;
    CHECK(exact > gpu.rgb.size() / 2);
    check_mean(test::render_embree(scene, 64), 1.0, 0.01, "embree");
    // albedo 0.5: darker, never brighter
    for (auto& m : scene.materials) m.albedo = glm::vec3(0.5f);
    Image darker = test::render_gpu(scene, 16);
    CHECK(mean_rgb(darker).x < 0.95);
    CHECK(mean_rgb(darker).x > 0.3);
    CHECK_NO_VALIDATION_MESSAGES();
}
