// Subdivision surfaces (scene/subdivision.h, refined when the scene loads) on the GPU: the
// demo renders as on Embree.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "io/compare.h"
#include "scene/loader.h"

using namespace lantern;

TEST_CASE("subdivision: the demo renders on the GPU as on Embree", "[subdivision]") {
    Scene scene = load_scene_file(test::source_path("scenes/geometry/subdivision.json"));
    scene.film.width = 48;
    scene.film.height = 36;
    for (const char* integrator : {"path", "whitted"}) {
        scene.integrator = integrator;
        const Image gpu = test::render_image(Backend::gpu, scene, 4);
        const Image cpu = test::render_image(Backend::embree, scene, 4);
        INFO(integrator);
        // Measured: relative MSE 3.3e-10 (path: a few paths part on rounding), 4.5e-14 (whitted).
        CHECK_BACKENDS_AGREE(gpu, cpu, 1e-9, 1e-6);
        CHECK(mean_rgb(cpu).y > 0.05);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}
