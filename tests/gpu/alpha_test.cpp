// Alpha-tested triangles (glTF alphaMode MASK and BLEND) on the GPU against Embree: the
// GPU's traversals test alpha in a kernel compiled for the scene
// (shaders/generated/scene_features.glsl), Embree in filter functions, both through
// shared/integrators/texture_eval.h alpha_passes. Closest hits, shadow rays and the whole
// path tracer must agree; and the cut-outs must matter (the same scene opaque differs).
// The models are those of tests/reference/gltf/ (Blender checks what they show).
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "io/compare.h"
#include "scene/loader.h"

using namespace lantern;

namespace {

Scene model(const std::string& name, uint32_t size) {
    Scene scene = load_model_scene(test::source_path("tests/reference/gltf/" + name + ".gltf"));
    scene.film.width = scene.film.height = size;
    return scene;
}

Scene opaque(Scene scene) {
    for (Material& m : scene.materials)
        m.alpha_mode = AlphaMode::opaque;
    return scene;
}

} // namespace

TEST_CASE("alpha: primary hits through MASK cut-outs and BLEND agree with Embree") {
    for (const char* name : {"alpha-mask", "alpha-blend"}) {
        INFO(name);
        Scene scene = model(name, 96);
        test::HitAgreement a = test::compare_primary_hits(scene);
        INFO("same primitive: " << a.same_prim << " / " << a.rays);
        // MASK: only where alpha is at the cutoff to rounding. BLEND: its hash reads the
        // hit's barycentrics and the direction quantised to 1/4096, and rounding moves about
        // one ray in a thousand across a cell edge (11 of 9216 here).
        CHECK(a.same_fraction() >= (std::string(name) == "alpha-mask" ? 0.9999 : 0.998));
        CHECK(a.max_rel_t_error <= 1e-5);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("alpha: path tracing under a sky through cut-outs agrees with Embree, and differs from opaque") {
    for (const char* name : {"alpha-mask", "alpha-blend"}) {
        INFO(name);
        Scene scene = model(name, 32);
        scene.max_depth = 3;
        Image gpu = test::render_image(Backend::gpu, scene, 8);
        Image cpu = test::render_image(Backend::embree, scene, 8);
        // BLEND decides a few rays differently, where rounding moves a hit across a hash cell
        // (as for 0.12 % of the primary rays above): their paths then differ, by about a
        // relative 4e-5 of MSE and 1.1e-4 of a channel's mean here.
        if (std::string(name) == "alpha-mask")
            CHECK_BACKENDS_AGREE(gpu, cpu);
        else
            CHECK_BACKENDS_AGREE(gpu, cpu, 1e-4, 3e-4);
        Image solid = test::render_image(Backend::embree, opaque(scene), 8);
        const double difference = test::backends_agree(cpu, solid).relative_mse;
        INFO("relative MSE against the opaque scene: " << difference);
        CHECK(difference > 0.01);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}
