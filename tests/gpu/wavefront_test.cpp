// The wavefront path tracer (gpu/wavefront.h, kernels/wavefront_*.comp) against the
// megakernel (kernels/pathtrace.comp) and Embree. Both GPU kernels run the same integrator
// functions (shared/integrators/path_integrator.h: path_begin, path_missed, path_hit) with
// the same random-number dimensions, and both add samples as exact integer sums, so the
// wavefront must give the megakernel's sums bit for bit on every scene, whatever order its
// paths end in: that is what these tests ask (and the megakernel's agreement with Embree is
// asked by the other tests of this directory). One test asks Embree directly. The same holds
// for the Whitted integrator's stages (whitted_missed, whitted_hit over a ray stack) and the
// sdf-steps view.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "gpu/path_tracer.h"
#include "integrator/integrator.h"
#include "render/flat_scene.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

using namespace lantern;

namespace {

struct KernelPair {
    RenderOutput mega, wavefront;
};

// `scene` rendered by both kernels from one prepared scene, with the path integrator (or
// `integrator_name`).
KernelPair render_both(Scene scene, uint32_t spp, RenderOptions options = {},
                       const std::string& integrator_name = "path") {
    scene.integrator = integrator_name;
    vk::Context& ctx = test::gpu_context();
    if (has_surfaces_to_tessellate(scene)) tessellate_scene(scene, Backend::gpu, &ctx);
    PreparedScene prepared(scene, Backend::gpu, &ctx);
    auto integrator = make_integrator(integrator_name, prepared);
    options.spp = spp;
    KernelPair out;
    options.path_kernel = PathKernel::mega;
    out.mega = integrator->render(options);
    options.path_kernel = PathKernel::wavefront;
    out.wavefront = integrator->render(options);
    return out;
}

void check_identical(const KernelPair& k) {
    REQUIRE(k.mega.film.has_value());
    REQUIRE(k.wavefront.film.has_value());
    CHECK(k.wavefront.film->sums == k.mega.film->sums);
    CHECK(k.wavefront.beauty.rgb == k.mega.beauty.rgb);
    REQUIRE(k.wavefront.layers.size() == k.mega.layers.size());
    for (size_t i = 0; i < k.mega.layers.size(); ++i) {
        INFO("layer " << k.mega.layers[i].name);
        CHECK(k.wavefront.layers[i].data == k.mega.layers[i].data);
    }
}

// Each file at 20x16 by both kernels with `integrator`: the same sums, and light in them.
void check_files_identical(std::initializer_list<const char*> files, uint32_t spp,
                           const std::string& integrator) {
    for (const char* file : files) {
        INFO(file);
        Scene scene = load_scene_file(test::source_path(file));
        scene.film.width = 20;
        scene.film.height = 16;
        const KernelPair k = render_both(scene, spp, {}, integrator);
        check_identical(k);
        double sum = 0.0;
        for (float c : k.wavefront.beauty.rgb) sum += c;
        CHECK(sum > 0.0);
    }
}

} // namespace

TEST_CASE("wavefront: every path-traced scene gives the megakernel's sums bit for bit", "[gpu][wavefront]") {
    // Each scene brings something else through the stages: several material types (bins),
    // textures, glass media, punctual and area lights, an environment map, spheres, SDF
    // objects, CSG shapes, implicit surfaces traced directly, tessellated patches and
    // curves, alpha-tested and blended triangles, instances, vertex colours.
    check_files_identical({"scenes/cornell-box.json",
                           "scenes/cornell-box-glass.json",
                           "scenes/materials-showcase.json",
                           "scenes/caustic.json",
                           "scenes/furnace/white-furnace.json",
                           "scenes/furnace/point-light-sphere.json",
                           "scenes/sdf/smooth-blend.json",
                           "scenes/geometry/csg-part.json",
                           "scenes/geometry/metaballs-traced.json",
                           "scenes/geometry/curves.json",
                           "scenes/geometry/teapot.json",
                           "tests/data/scenes/open-box-sky.json",
                           "tests/reference/gltf/alpha-mask.gltf",
                           "tests/reference/gltf/alpha-blend.gltf",
                           "tests/reference/gltf/textured.gltf",
                           "tests/reference/gltf/instanced.gltf"},
                          3, "path");
}

TEST_CASE("wavefront: a vertex's shadow rays add their light in the megakernel's order", "[gpu][wavefront]") {
    // The shading kernels defer next-event estimation's rays to the shadow kernel, which
    // sums what they let through in the order they were made: with three punctual lights and
    // the area light, four terms, whose float sum depends on that order (tried: the shadow
    // kernel summing them last to first changes the sums; with two terms it could not).
    Scene scene = builtin_cornell_box();
    scene.film.width = 20;
    scene.film.height = 16;
    // (Millimetres: the box spans 0..556 by 0..548 by 0..559.)
    const glm::vec3 at[] = {{150.0f, 450.0f, 200.0f}, {400.0f, 300.0f, 350.0f}, {278.0f, 100.0f, 100.0f}};
    for (int i = 0; i < 3; ++i) {
        PointLight light;
        light.position = at[i];
        light.intensity = glm::vec3(3e4f + 1e4f * float(i), 2.5e4f, 2e4f);
        scene.point_lights.push_back(light);
    }
    check_identical(render_both(scene, 3));
}

TEST_CASE("wavefront: SDF and CSG hits are shaded by the kernel of their node's material type", "[gpu][wavefront]") {
    // The materials showcase with every sphere an SDF sphere, then a CSG shape whose one
    // solid is the sphere, of the sphere's material (the shape's own is the first material):
    // such a hit names its material in v, not in its primitive, and a hit binned by its
    // primitive's material is shaded by a kernel compiled without its type (tried: the CSG
    // scene's sums then differ).
    auto sdf = test::showcase_with_spheres_replaced(
        20, [](Scene& s, const Sphere& sp) { test::add_sdf_sphere(s, sp); });
    auto csg = test::showcase_with_spheres_replaced(
        20, [](Scene& s, const Sphere& sp) { test::add_csg_sphere(s, sp, 0); });
    for (Scene* scene : {&sdf, &csg}) {
        scene->film.height = 16;
        check_identical(render_both(*scene, 2));
    }
}

TEST_CASE("wavefront: the path-traced Cornell box agrees with Embree (same seed, 64x64, 16 spp)", "[gpu][wavefront]") {
    Scene scene = builtin_cornell_box();
    scene.film.width = scene.film.height = 64;
    RenderOptions options;
    options.spp = 16;
    options.path_kernel = PathKernel::wavefront;
    const Image gpu = render_scene(scene, Backend::gpu, &test::gpu_context(), options).beauty;
    const Image embree = test::render_image(Backend::embree, scene, 16);
    const test::Agreement a = test::backends_agree(gpu, embree);
    INFO(a.why);
    CHECK(a.ok);
}

TEST_CASE("wavefront: batches, bands, crops and passes do not change a bit", "[gpu][wavefront]") {
    Scene scene = load_scene_file(test::source_path("scenes/materials-showcase.json"));
    scene.film.width = 24;
    scene.film.height = 18;
    const KernelPair whole = render_both(scene, 4);
    check_identical(whole);
    // 64 slots: the 1,728 paths of the pass run as 27 batches; bands of 100 pixels; one
    // sample per pass.
    RenderOptions small;
    small.wavefront_paths = 64;
    small.band_pixels = 100;
    small.samples_per_pass = 1;
    const KernelPair split = render_both(scene, 4, small);
    CHECK(split.wavefront.stats.bands > 1);
    CHECK(split.wavefront.stats.passes == 4);
    CHECK(split.wavefront.film->sums == whole.mega.film->sums);
    // A crop's pixels are the frame's.
    RenderOptions crop;
    crop.crop = {5, 3, 11, 7};
    const KernelPair part = render_both(scene, 4, crop);
    check_identical(part);
    for (uint32_t y = 0; y < 7; ++y)
        for (uint32_t x = 0; x < 11; ++x)
            for (uint32_t c = 0; c < 3; ++c)
                CHECK(part.wavefront.beauty.rgb[(y * 11 + x) * 3 + c] ==
                      whole.mega.beauty.rgb[((y + 3) * 24 + x + 5) * 3 + c]);
}

TEST_CASE("wavefront: two runs give the same bits", "[gpu][wavefront]") {
    Scene scene = load_scene_file(test::source_path("scenes/cornell-box-glass.json"));
    scene.film.width = scene.film.height = 16;
    const KernelPair a = render_both(scene, 2);
    const KernelPair b = render_both(scene, 2);
    CHECK(a.wavefront.film->sums == b.wavefront.film->sums);
}

TEST_CASE("wavefront: the Whitted integrator's stages give the megakernel's sums bit for bit", "[gpu][wavefront]") {
    // Every Whitted scene file, and the path scenes with Whitted's ray trees through glass
    // (refraction before reflection on the stack), mirrors, Gooch shading and textures (ray
    // cones). Tried: pushing the reflection first, and a stack one entry shorter than
    // max_depth (whitted_stack_entries), each change the sums.
    check_files_identical({"scenes/sdf/csg.json", "scenes/sdf/cube-grid.json",
                           "scenes/sdf/smooth-blend.json", "scenes/sdf/soft-shadows.json",
                           "scenes/sdf/twisted-box.json", "scenes/cornell-box-glass.json",
                           "scenes/materials-showcase.json", "scenes/caustic.json",
                           "tests/reference/gltf/textured.gltf"},
                          2, "whitted");
}

TEST_CASE("wavefront: Whitted trees deeper and shallower than the stack, and through a medium", "[gpu][wavefront]") {
    // The glass Cornell box with its sphere's glass attenuating (sigma on the refracted
    // rays), at depths whose trees need the whole stack (max_depth entries) and beyond it
    // (the 16 entries of WHITTED_STACK, where both kernels drop the rays that do not fit).
    Scene scene = load_scene_file(test::source_path("scenes/cornell-box-glass.json"));
    scene.film.width = 20;
    scene.film.height = 16;
    for (Material& m : scene.materials)
        if (m.type == MaterialType::glass) {
            m.attenuation_color = glm::vec3(0.6f, 0.8f, 0.9f);
            m.attenuation_distance = 100.0f;
        }
    for (uint32_t depth : {1u, 3u, 6u, 24u}) {
        INFO("max_depth " << depth);
        scene.max_depth = depth;
        check_identical(render_both(scene, 2, {}, "whitted"));
    }
    // Between two glass spheres a reflection meets the glass again and again, each time
    // leaving its refracted ray on the stack, until one escapes to the floor or the sky: the
    // trees fill all max_depth entries (tried: a stack of max_depth - 1 entries changes the
    // sums; with one sphere, where the first reflection leaves the glass, it does not).
    Scene pair = load_scene_json(R"({
      "camera": {"position": [0, 0.3, -6], "look_at": [0, 0, 0], "fov": 30},
      "film": {"width": 24, "height": 16},
      "integrator": {"type": "whitted", "max_depth": 4},
      "background": [0.9, 0.8, 0.7],
      "materials": {"glass": {"type": "glass", "ior": 1.5},
                    "floor": {"type": "diffuse", "albedo": [0.7, 0.3, 0.2]}},
      "shapes": [{"type": "sphere", "material": "glass", "center": [-1.02, 0, 0], "radius": 1},
                 {"type": "sphere", "material": "glass", "center": [1.02, 0, 0], "radius": 1},
                 {"type": "quad", "material": "floor",
                  "corners": [[-9, -1, -9], [-9, -1, 9], [9, -1, 9], [9, -1, -9]]}]})",
                                 "pair.json", "");
    for (uint32_t depth : {3u, 4u, 5u}) {
        INFO("two spheres, max_depth " << depth);
        pair.max_depth = depth;
        check_identical(render_both(pair, 2, {}, "whitted"));
    }
}

TEST_CASE("wavefront: the sdf-steps view gives the megakernel's sums bit for bit", "[gpu][wavefront]") {
    check_files_identical({"scenes/sdf/smooth-blend.json", "scenes/sdf/cube-grid.json"}, 2,
                          "sdf-steps");
}

TEST_CASE("wavefront: Whitted batches, bands and passes do not change a bit", "[gpu][wavefront]") {
    // 64 slots, so the pass runs as many batches, each its own loop of submissions.
    Scene scene = load_scene_file(test::source_path("scenes/cornell-box-glass.json"));
    scene.film.width = 24;
    scene.film.height = 18;
    const KernelPair whole = render_both(scene, 3, {}, "whitted");
    check_identical(whole);
    RenderOptions small;
    small.wavefront_paths = 64;
    small.band_pixels = 100;
    small.samples_per_pass = 1;
    const KernelPair split = render_both(scene, 3, small, "whitted");
    CHECK(split.wavefront.stats.bands > 1);
    CHECK(split.wavefront.film->sums == whole.mega.film->sums);
}

TEST_CASE("wavefront: auto takes the wavefront on a CPU device where it measured faster", "[gpu][wavefront]") {
    vk::Context& ctx = test::gpu_context();
    const bool cpu = ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    const PathKernel many_types = cpu ? PathKernel::wavefront : PathKernel::mega;
    auto kernel_for = [&](const char* file) {
        return gpu::default_path_kernel(ctx, flatten_scene(load_scene_file(test::source_path(file))));
    };
    CHECK(kernel_for("scenes/cornell-box.json") == PathKernel::mega);
    CHECK(kernel_for("scenes/cornell-box-glass.json") == PathKernel::mega); // two types
    CHECK(kernel_for("scenes/materials-showcase.json") == many_types);
    CHECK(kernel_for("scenes/sdf/smooth-blend.json") == many_types); // SDF objects
    // A process's one render (the CLI): below 4 M samples the megakernel's creation costs
    // more than it gains on a CPU device (256², 16 spp: 1 M).
    const FlatScene box = flatten_scene(load_scene_file(test::source_path("scenes/cornell-box.json")));
    CHECK(gpu::default_path_kernel(ctx, box, 256u * 256u * 16u) == many_types);
    CHECK(gpu::default_path_kernel(ctx, box, gpu::kWavefrontOneRenderSamples) == PathKernel::mega);
    CHECK(gpu::default_path_kernel(ctx, box, 0) == PathKernel::mega);
    // For the Whitted and photon stages (no SDF rule) the material types' rule holds, and
    // the one-render rule, but an SDF scene keeps the megakernel for many renders.
    const FlatScene showcase =
        flatten_scene(load_scene_file(test::source_path("scenes/materials-showcase.json")));
    CHECK(gpu::default_path_kernel(ctx, showcase, 0, false) == many_types);
    const FlatScene sdf =
        flatten_scene(load_scene_file(test::source_path("scenes/sdf/smooth-blend.json")));
    CHECK(gpu::default_path_kernel(ctx, sdf, 0, false) == PathKernel::mega);
    CHECK(gpu::default_path_kernel(ctx, sdf, 128u * 128u * 4u, false) ==
          many_types);
    setenv("LANTERN_PATH_KERNEL", "wavefront", 1);
    CHECK(kernel_for("scenes/cornell-box.json") == PathKernel::wavefront);
    setenv("LANTERN_PATH_KERNEL", "mega", 1);
    CHECK(kernel_for("scenes/materials-showcase.json") == PathKernel::mega);
    unsetenv("LANTERN_PATH_KERNEL");
}
