// Scenes of known radiance (../shared/reference/analytic.md), written once and run on each
// backend. Only the pixels that see the objects are measured (a mask from the first-hit depth
// layer): the sky around them is the answer already, and would dilute an error on them.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "io/compare.h"
#include "scene/loader.h"

using namespace lantern;

namespace {

// The mean over the pixels that see a surface is within `tolerance` (relative) of
// `expected`. Returns the mean.
double check_surface_mean(const RenderOutput& out, double expected, double tolerance) {
    const std::vector<uint8_t> mask = test::surface_mask(out);
    size_t seen = 0;
    for (uint8_t m : mask) seen += m;
    const double mean = test::masked_mean(out.beauty, mask);
    INFO("mean over the " << seen << " pixels that see the objects: " << mean << ", expected "
                          << expected << " within " << tolerance * 100 << "%");
    CHECK(seen > 0);
    CHECK(std::abs(mean - expected) <= tolerance * expected);
    return mean;
}

} // namespace

TEST_CASE("furnace: inside an emitting sphere of albedo 0.5 and Le 0.5, L = 1 (within 1%)") {
    const Backend backend = test::each_backend();
    Scene scene = load_scene_file(test::source_path("scenes/furnace/emitting-sphere.json"));
    check_surface_mean(test::render(backend, scene, 64), 1.0, 0.01);
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("furnace: a point light of intensity pi in a sphere of albedo 0.5, L = 1 (within 1%)") {
    const Backend backend = test::each_backend();
    Scene scene = load_scene_file(test::source_path("scenes/furnace/point-light-sphere.json"));
    check_surface_mean(test::render(backend, scene, 64), 1.0, 0.01);
    // direct light alone: a / r² = 0.5
    scene.max_depth = 1;
    check_surface_mean(test::render(backend, scene, 16), 0.5, 0.01);
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("white furnace: albedo-1 objects under a uniform sky of 1 are invisible") {
    const Backend backend = test::each_backend();
    Scene scene = load_scene_file(test::source_path("scenes/furnace/white-furnace.json"));
    const RenderOutput out = test::render(backend, scene, 64);
    check_surface_mean(out, 1.0, 0.01);
    // paths that leave before Russian roulette starts return exactly the background
    size_t exact = 0;
    for (float v : out.beauty.rgb) exact += std::abs(v - 1.0f) < 1e-4f;
    CHECK(exact > out.beauty.rgb.size() / 2);
    // albedo 0.5: darker, never brighter
    for (auto& m : scene.materials) m.albedo = glm::vec3(0.5f);
    const RenderOutput darker = test::render(backend, scene, 16);
    const double m = test::masked_mean(darker.beauty, test::surface_mask(darker));
    CHECK(m < 0.95);
    CHECK(m > 0.3);
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("depth limit: at max_depth 1 a sphere of albedo 0.5 under a uniform sky of 1 shows 0.5") {
    // The sky is reached only by the ray the last vertex samples: a path tracer that stops
    // before tracing it (as Lantern's did until the Mitsuba references caught it) shows 0.
    const Backend backend = test::each_backend();
    Scene scene = load_scene_json(R"({
        "camera": {"position": [0, 0, -4], "look_at": [0, 0, 0], "fov": 30},
        "film": {"resolution": [24, 24]},
        "integrator": {"type": "path", "max_depth": 1},
        "background": [1, 1, 1],
        "materials": {"grey": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
        "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "grey"}]})",
                                  "depth-limit.json", ".");
    const RenderOutput out = test::render(backend, scene, 16);
    // Each sample is albedo × sky exactly; only silhouette pixels mix in the sky.
    size_t exact = 0, seen = 0;
    const std::vector<uint8_t> mask = test::surface_mask(out);
    for (size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        ++seen;
        exact += std::abs(out.beauty.rgb[i * 3] - 0.5f) < 1e-5f;
    }
    INFO(exact << " of the " << seen << " pixels that see the sphere are 0.5");
    CHECK(seen > 200);
    CHECK(exact > seen * 7 / 10); // 81 % measured; the rest are silhouette pixels
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}
