// SDF objects on the GPU: the generated GLSL of whole trees against the CPU evaluator at
// random points (kernels/sdf_eval.comp compiled at load time with the scene's functions), and the
// demo scenes rendered by the GPU against Embree.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "cpu/path_tracer.h"
#include "gpu/path_tracer.h"
#include "io/compare.h"
#include "scene/loader.h"
#include "sdf/codegen.h"
#include "sdf/evaluate.h"
#include "vk/buffer.h"
#include "vk/pipeline.h"
#include "vk/shader_compiler.h"

#include <glm/gtc/matrix_transform.hpp>

#include <random>

using namespace lantern;

namespace {


// Every node kind, with transforms (a non-uniform scale among them) and materials.
const char* every_node = R"({
  "materials": {"a": {"type": "diffuse"}, "b": {"type": "mirror"}, "c": {"type": "glass"}},
  "sdf": [
    {"material": "a", "root": {"type": "smooth_union", "radius": 0.2, "children": [
      {"type": "twist", "rate": 1.2, "child": {"type": "box", "half_size": [0.3, 0.8, 0.3]}},
      {"type": "bend", "rate": 0.7, "material": "b", "child": {"type": "capsule", "a": [-0.8, 0, 0], "b": [0.8, 0, 0], "radius": 0.15}},
      {"type": "repeat_limited", "period": [0.6, 0, 0], "copies": [2, 0, 0], "transform": {"translate": [0, 1, 0]},
       "child": {"type": "sphere", "radius": 0.2}},
      {"type": "displace", "amplitude": 0.05, "frequency": 3, "material": "c",
       "child": {"type": "torus", "major_radius": 0.7, "minor_radius": 0.1}},
      {"type": "round", "radius": 0.05, "child": {"type": "cone", "radius": 0.4, "height": 0.8, "transform": {"translate": [1, 0.5, 0]}}},
      {"type": "onion", "thickness": 0.03, "child": {"type": "octahedron", "size": 0.5, "transform": {"translate": [-1, 0, 0.5]}}},
      {"type": "difference", "children": [
        {"type": "ellipsoid", "radii": [0.5, 0.3, 0.4], "transform": {"translate": [0, -1, 0]}},
        {"type": "capped_cylinder", "radius": 0.1, "half_height": 1, "material": "b"}]},
      {"type": "smooth_intersection", "radius": 0.1, "children": [
        {"type": "rounded_box", "half_size": [0.4, 0.4, 0.4], "radius": 0.1},
        {"type": "sphere", "radius": 0.5, "transform": {"scale": [1.5, 0.8, 1], "rotate": [10, 20, 30]}}],
       "transform": {"translate": [0, 0, -1]}},
      {"type": "smooth_difference", "radius": 0.1, "children": [
        {"type": "bezier", "points": [[-1, 0, 1], [0, 1, 1], [0.5, -1, 1], [1, 0, 1]], "radius": 0.1, "segments": 24},
        {"type": "bezier", "points": [[-1, 0.2, 1], [0, 1.2, 1], [0.5, -0.8, 1], [1, 0.2, 1]], "radius": 0.05,
         "method": "adaptive", "max_depth": 7, "flatness": 0.002}]}]}},
    {"material": "b", "bounds": {"min": [-3, -2, -3], "max": [3, 2, 3]},
     "root": {"type": "intersection", "children": [
       {"type": "repeat", "period": [1.5, 0, 1.5], "child": {"type": "cylinder", "radius": 0.2}},
       {"type": "plane", "normal": [0, 1, 0.2], "offset": 0.5}]}}
  ]})";

} // namespace

TEST_CASE("sdf trees: the generated GLSL computes the CPU evaluator's field", "[sdf]") {
    vk::Context& ctx = test::gpu_context();
    Scene scene = load_scene_json(every_node, "every-node.json", "");
    REQUIRE(scene.sdf_objects.size() == 2);
    std::vector<uint32_t> spirv = vk::compile_kernel(
        "kernels/sdf_eval.comp", {{sdf::kGeneratedInclude, sdf::scene_glsl(scene.sdf_objects)}});
    vk::ComputePipeline pipeline(ctx, spirv.data(), spirv.size() * sizeof(uint32_t), 1,
                                 2 * sizeof(uint32_t), "sdf_eval");
    const uint32_t count = 10000;
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    for (uint32_t object = 0; object < 2; ++object) {
        const SdfObject& o = scene.sdf_objects[object];
        std::vector<glm::vec4> points(count);
        for (auto& p : points)
            p = glm::vec4(u(rng), u(rng), u(rng), 0.0f);
        vk::Buffer buffer(ctx, count * sizeof(glm::vec4), "points");
        buffer.upload_vector(points);
        pipeline.bind({&buffer});
        uint32_t push[2] = {count, object};
        ctx.submit_and_wait([&](VkCommandBuffer cmd) {
            pipeline.record_dispatch(cmd, (count + 63) / 64, 1, 1, push);
        });
        std::vector<glm::vec4> out = buffer.download_vector<glm::vec4>(count);
        double worst = 0.0;
        size_t material_mismatches = 0;
        for (uint32_t i = 0; i < count; ++i) {
            uint32_t m;
            float d = sdf::field(o, glm::vec3(points[i]), &m);
            worst = std::max(worst, double(std::abs(out[i].x - d)));
            if (glm::floatBitsToUint(out[i].y) != m) ++material_mismatches;
            CHECK(out[i].z == Approx(sdf::safe_distance(o, glm::vec3(points[i]))).margin(1e-4));
        }
        INFO("object " << object << ": largest difference " << worst << ", materials differing "
                       << material_mismatches);
        CHECK(worst <= 1e-4);
        // Only where two children are equally near can rounding pick the other.
        CHECK(material_mismatches <= count / 1000);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("sdf scenes: the GPU renders the demo scenes as Embree does", "[sdf]") {
    for (const char* name : {"csg", "smooth-blend", "twisted-box", "cube-grid", "soft-shadows"}) {
        Scene scene =
            load_scene_file(test::source_path(std::string("scenes/sdf/") + name + ".json"));
        scene.film.width = scene.film.height = 32;
        for (const char* integrator : {"whitted", "path"}) {
            scene.integrator = integrator;
            Image gpu = test::render_image(Backend::gpu, scene, 2);
            Image cpu = test::render_image(Backend::embree, scene, 2);
            INFO(name << " (" << integrator << ")");
            CHECK_BACKENDS_AGREE(gpu, cpu);
            CHECK(mean_rgb(cpu).y > 0.02);
        }
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("sdf scenes: camera-ray step counts agree, and the step view shows them", "[sdf]") {
    Scene scene = load_scene_file(test::source_path("scenes/sdf/twisted-box.json"));
    scene.film.width = scene.film.height = 32;
    RenderOptions o;
    o.spp = 1;
    auto steps_of = [](const std::vector<ImageLayer>& layers) {
        for (const ImageLayer& l : layers)
            if (l.channels.size() == 1 && l.channels[0] == "steps") return l.data;
        return std::vector<float>();
    };
    const std::vector<ImageLayer> gpu_layers =
        render_scene(scene, Backend::gpu, &test::gpu_context(), o).layers;
    const std::vector<ImageLayer> cpu_layers = render_scene(scene, Backend::embree, nullptr, o).layers;
    std::vector<float> g = steps_of(gpu_layers), c = steps_of(cpu_layers);
    REQUIRE(g.size() == 32u * 32u);
    REQUIRE(c.size() == g.size());
    double gs = 0, cs = 0;
    size_t marched = 0;
    for (size_t i = 0; i < g.size(); ++i) {
        gs += g[i];
        cs += c[i];
        if (c[i] > 0) ++marched;
    }
    INFO("mean steps: gpu " << gs / g.size() << ", embree " << cs / c.size());
    CHECK(marched > g.size() / 10);
    CHECK(gs == Approx(cs).epsilon(0.02));
    // The view: the ramp of those counts, the same on both backends.
    scene.integrator = "sdf-steps";
    Image gpu_view = test::render_image(Backend::gpu, scene, 1), cpu_view = test::render_image(Backend::embree, scene, 1);
    CHECK_BACKENDS_AGREE(gpu_view, cpu_view);
    CHECK(mean_rgb(cpu_view).x > 0.0);
    CHECK_NO_VALIDATION_MESSAGES();
}

namespace {

// `sdf` (analytic spheres replaced by SDF ones) renders alike on the GPU and in Embree, and
// within `max_shape_mse` (relative MSE) of `analytic` in Embree.
void check_like_analytic(const Scene& sdf, const Scene& analytic, uint32_t spp,
                         double max_shape_mse) {
    Image gpu = test::render_image(Backend::gpu, sdf, spp);
    Image cpu = test::render_image(Backend::embree, sdf, spp);
    // Glass and mirror SDF spheres: refracted rays leave a surface the marches placed within
    // their epsilon, differently per backend (measured 1.3e-5, means 2e-4).
    CHECK_BACKENDS_AGREE(gpu, cpu, 3e-5, 5e-4);
    ImageDiff shapes = compare_images(cpu, test::render_image(Backend::embree, analytic, spp));
    INFO("SDF vs analytic spheres: relative MSE " << shapes.relative_mse);
    CHECK(shapes.relative_mse <= max_shape_mse);
    CHECK_NO_VALIDATION_MESSAGES();
}

} // namespace

TEST_CASE("sdf scenes: every material on SDF spheres, as on analytic ones", "[sdf]") {
    // The materials showcase with each analytic sphere replaced by the same SDF sphere.
    const Scene analytic = test::showcase_with_spheres_replaced(32, [](Scene& s, const Sphere& sp) {
        s.spheres.push_back(sp);
    });
    const Scene scene = test::showcase_with_spheres_replaced(
        32, [](Scene& s, const Sphere& sp) { test::add_sdf_sphere(s, sp); });
    check_like_analytic(scene, analytic, 4, 1e-2);
}

TEST_CASE("sdf scenes: a uv texture maps onto an SDF sphere as onto an analytic one", "[sdf]") {
    // SDF hits take spherical texture coordinates about their box's centre: a checker
    // (a function of uv) on an SDF sphere centred in its box looks as on the analytic one.
    auto scene_text = [](const std::string& shape) {
        return R"({
          "camera": { "position": [0, 0.4, -3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 45 },
          "film": { "width": 32, "height": 32, "spp": 2, "seed": 1 },
          "integrator": { "type": "whitted", "max_depth": 2, "ambient": 0.3 },
          "textures": { "check": { "type": "checker", "color_a": [0.9, 0.2, 0.1],
                                   "color_b": [0.1, 0.3, 0.9], "scale": 8 } },
          "materials": { "m": { "type": "diffuse", "albedo": [1, 1, 1], "base_color_texture": "check" } },
          "lights": [ { "type": "point", "position": [-2, 3, -3], "intensity": 20 } ],
          )" + shape + "}";
    };
    Scene analytic = load_scene_json(
        scene_text(R"("shapes": [ { "type": "sphere", "center": [0.2, 0, 0.1], "radius": 0.9, "material": "m" } ])"),
        "analytic.json", "");
    Scene sdf = load_scene_json(
        scene_text(R"("sdf": [ { "material": "m", "root": { "type": "sphere", "radius": 0.9,
                         "transform": { "translate": [0.2, 0, 0.1] } } } ])"),
        "sdf.json", "");
    REQUIRE(sdf.sdf_objects.size() == 1);
    check_like_analytic(sdf, analytic, 2, 1e-3);
}
