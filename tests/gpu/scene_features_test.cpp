// Kernels specialised per scene (gpu/scene_kernel.h, shared/data/scene_features.h): what a
// scene's features say it uses, and that a kernel compiled for less than a scene uses would
// be caught (the agreement tests compare the specialised GPU kernels with the Embree twin,
// which has everything).
#include "render_support.h"
#include "support.h"

#include "gpu/scene_kernel.h"
#include "render/flat_scene.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

using namespace lantern;

TEST_CASE("scene features: a Cornell box kernel has diffuse shading and emitters only", "[gpu][features]") {
    const FlatScene flat = flatten_scene(builtin_cornell_box());
    const gpu::SceneFeatures f = gpu::scene_features(flat, 0 /* INTEGRATOR_PATH */);
    CHECK(f.material_types == 1u << 0); // MATERIAL_DIFFUSE
    CHECK(f.texture_kinds == 0u);
    CHECK_FALSE(f.spheres);
    CHECK_FALSE(f.punctual_lights);
    CHECK_FALSE(f.environment_map);
    CHECK(f.integrator == 0u);
    const std::string glsl = gpu::scene_features_glsl(f);
    CHECK_THAT(glsl, Catch::Contains("#define SCENE_MATERIAL_TYPES 0x00000001u") &&
                         Catch::Contains("#define SCENE_TEXTURE_KINDS 0x00000000u") &&
                         Catch::Contains("#define SCENE_INTEGRATOR 0u"));
    // The Cornell box's kernels are compiled with these features, not the shipped ones.
    const auto files = gpu::scene_kernel_files(flat, true, 0);
    REQUIRE(files.size() == 1);
    CHECK(files[0].path == gpu::kSceneFeaturesInclude);
    CHECK(files[0].text == glsl);
}

TEST_CASE("scene features: every material type, texture kind and light a scene has is in its kernel", "[gpu][features]") {
    const Scene scene = load_scene_file(test::source_path("scenes/materials-showcase.json"));
    const FlatScene flat = flatten_scene(scene);
    const gpu::SceneFeatures f = gpu::scene_features(flat);
    uint32_t types = 0, kinds = 0;
    for (const auto& m : flat.materials) types |= 1u << shader::floatBitsToUint(m.base_color.w);
    for (const auto& t : flat.textures) kinds |= 1u << shader::floatBitsToUint(t.info.x);
    CHECK(f.material_types == types);
    CHECK(f.texture_kinds == kinds);
    CHECK(__builtin_popcount(f.material_types) >= 4); // the showcase has several
    CHECK(f.spheres == (flat.sphere_count > 0));
    CHECK(f.integrator == gpu::kAnyIntegrator);
}

TEST_CASE("scene features: a specialised kernel renders what the generic kernel renders, bit for bit", "[gpu][features]") {
    // The glass Cornell box (diffuse, glass, quad emitters) and the materials showcase (most
    // material types and textures): what specialising leaves out must never change a pixel.
    for (const char* file : {"scenes/cornell-box-glass.json", "scenes/materials-showcase.json"}) {
        INFO(file);
        Scene scene = load_scene_file(test::source_path(file));
        scene.film.width = scene.film.height = 24;
        const RenderOutput specialised = test::render(Backend::gpu, scene, 2);
        gpu::set_generic_kernels(true);
        const RenderOutput generic = test::render(Backend::gpu, scene, 2);
        gpu::set_generic_kernels(false);
        REQUIRE(specialised.beauty.rgb.size() == generic.beauty.rgb.size());
        CHECK(specialised.beauty.rgb == generic.beauty.rgb);
        REQUIRE(specialised.film.has_value());
        CHECK(specialised.film->sums == generic.film->sums);
    }
}
