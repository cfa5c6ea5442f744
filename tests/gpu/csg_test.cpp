// CSG shapes on the GPU (shaders/shared/integrators/csg.h in the traversals): the demo scene
// against Embree on every integrator that renders it (radiosity refuses CSG shapes), CSG spheres against analytic ones
// under every material, and a CSG tree against the same tree as an SDF object.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "cpu/embree_scene.h"
#include "gpu/ray_tracer.h"
#include "io/compare.h"
#include "csg_rays.h"
#include "render/flat_scene.h"
#include "scene/loader.h"
#include "shared/data/sdf_hit.h"
#include "shared/math/surface.h"

#include <glm/gtc/matrix_transform.hpp>

#include <random>
#include <sstream>

using namespace lantern;

TEST_CASE("csg scenes: the GPU renders the demo as Embree does", "[csg]") {
    Scene scene = load_scene_file(test::source_path("scenes/geometry/csg-part.json"));
    REQUIRE(scene.csg_shapes.size() == 4);
    scene.film.width = 32;
    scene.film.height = 24;
    for (const char* integrator : {"path", "whitted", "ao", "ssao", "photon"}) {
        scene.integrator = integrator;
        Image gpu = test::render_image(Backend::gpu, scene, 2);
        Image cpu = test::render_image(Backend::embree, scene, 2);
        INFO(integrator);
        if (std::string(integrator) == "path")
            // A few paths part on float rounding (GLSL against C++ maths), as in sdf_test's
            // path scene: relative MSE 9e-5 and mean 1.8e-4 measured.
            CHECK_BACKENDS_AGREE(gpu, cpu, 1.2e-4, 2.5e-4);
        else if (std::string(integrator) == "photon")
            CHECK_BACKENDS_AGREE(gpu, cpu, 1.5e-6); // 1.1e-6 measured
        else
            CHECK_BACKENDS_AGREE(gpu, cpu);
        CHECK(mean_rgb(cpu).y > 0.02);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("csg scenes: every material on CSG spheres, as on analytic ones", "[csg]") {
    // The materials showcase with each analytic sphere replaced by a CSG shape of one sphere.
    const Scene analytic = test::showcase_with_spheres_replaced(32, [](Scene& s, const Sphere& sp) {
        s.spheres.push_back(sp);
    });
    const Scene scene = test::showcase_with_spheres_replaced(
        32, [](Scene& s, const Sphere& sp) { test::add_csg_sphere(s, sp); });
    const uint32_t spp = 4;
    Image gpu = test::render_image(Backend::gpu, scene, spp);
    Image cpu = test::render_image(Backend::embree, scene, spp);
    CHECK_BACKENDS_AGREE(gpu, cpu);
    ImageDiff shapes = compare_images(cpu, test::render_image(Backend::embree, analytic, spp));
    INFO("CSG vs analytic spheres: relative MSE " << shapes.relative_mse);
    CHECK(shapes.relative_mse <= 2e-4);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("csg scenes: a CSG tree renders as the same tree as an SDF object", "[csg]") {
    // The sphere-cube part of scenes/sdf/csg.json, as a CSG shape in one scene and as the SDF
    // object in the other; the SDF's surface is within its march epsilon of the exact one.
    const std::string tree = R"({"type": "difference", "children": [
        {"type": "intersection", "children": [
          {"type": "box", "half_size": [0.75, 0.75, 0.75]}, {"type": "sphere", "radius": 1.0}]},
        {"type": "union", "material": "blue", "children": [
          {"type": "capped_cylinder", "radius": 0.45, "half_height": 1.2},
          {"type": "capped_cylinder", "radius": 0.45, "half_height": 1.2, "transform": {"rotate": [90, 0, 0]}},
          {"type": "torus", "major_radius": 0.8, "minor_radius": 0.15, "transform": {"rotate": [0, 0, 90]}}]}]})";
    auto scene_with = [&](bool as_csg) {
        std::string text = R"({
          "camera": { "position": [3.2, 2.4, -4.2], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 30 },
          "film": { "width": 32, "height": 32, "spp": 2, "seed": 0 },
          "integrator": { "type": "whitted", "max_depth": 2, "ambient": 0.2 },
          "background": [0.3, 0.3, 0.3],
          "materials": { "red": { "type": "diffuse", "albedo": [0.8, 0.15, 0.1] },
                         "blue": { "type": "diffuse", "albedo": [0.15, 0.3, 0.8] } },
          "lights": [ { "type": "point", "position": [3, 5, -2], "intensity": 40 } ],
          )";
        text += as_csg ? R"("shapes": [{"type": "csg", "material": "red", "root": )" + tree + "}]}"
                       : R"("sdf": [{"material": "red", "root": )" + tree + "}]}";
        return load_scene_json(text, as_csg ? "csg.json" : "sdf.json", "");
    };
    Scene csg = scene_with(true), sdf = scene_with(false);
    REQUIRE(csg.csg_shapes.size() == 1);
    REQUIRE(sdf.sdf_objects.size() == 1);
    Image exact = test::render_image(Backend::embree, csg, 2);
    CHECK_BACKENDS_AGREE(test::render_image(Backend::gpu, csg, 2), exact);
    ImageDiff d = compare_images(test::render_image(Backend::embree, sdf, 2), exact);
    INFO("CSG vs SDF: relative MSE " << d.relative_mse);
    CHECK(d.relative_mse <= 2.5e-5);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("csg: rays from outside and from inside hit on the GPU what they hit in Embree",
          "[csg]") {
    Scene scene = load_scene_file(test::source_path("scenes/geometry/csg-part.json"));
    FlatScene flat = flatten_scene(scene);
    cpu::EmbreeScene embree(flat);
    // Centred on (0, 0.2, 0): from well outside (5 across each way) and near the shapes.
    const test::CsgRays set = test::csg_rays(flat, embree, glm::vec3(0.0f, 0.2f, 0.0f), 5.0f,
                                             glm::vec3(2.2f, 0.9f, 2.0f), 16384, 3);
    const std::vector<shader::GpuRay>& rays = set.rays;
    const size_t outside = set.outside;
    const size_t full_reach = rays.size() / 2;
    std::vector<shader::GpuHit> c = embree.trace(rays, false);
    std::vector<shader::GpuHit> c_any = embree.trace(rays, true);
    for (BvhLayout layout : {BvhLayout::bvh2, BvhLayout::bvh8q}) {
        gpu::RayTracer gpu_tracer(test::gpu_context(), scene, layout);
        std::vector<shader::GpuHit> g = gpu_tracer.trace(rays, false);
        std::vector<shader::GpuHit> g_any = gpu_tracer.trace(rays, true);
        size_t csg_hits = 0, differ = 0, inward = 0, occlusion_differs = 0;
        std::ostringstream mismatches;
        double worst_t = 0.0, worst_normal = 0.0;
        for (size_t i = 0; i < rays.size(); ++i) {
            // Shadow rays: hit or not, the same.
            if ((g_any[i].prim == shader::INVALID_ID) != (c_any[i].prim == shader::INVALID_ID))
                ++occlusion_differs;
            if (g[i].prim != c[i].prim) {
                if (++differ <= 4)
                    mismatches << "; ray " << i << ": GPU " << g[i].prim << " at " << g[i].t
                               << ", Embree " << c[i].prim << " at " << c[i].t;
                continue;
            }
            if (c[i].prim == shader::INVALID_ID ||
                shader::prim_kind(flat.primitives[c[i].prim]) != shader::PRIM_CSG)
                continue;
            ++csg_hits;
            glm::vec3 n = shader::sdf_decode_normal(c[i].u);
            worst_t = std::max(worst_t, double(std::abs(g[i].t - c[i].t) / c[i].t));
            worst_normal = std::max(worst_normal,
                                    1.0 - double(glm::dot(shader::sdf_decode_normal(g[i].u), n)));
            CHECK(g[i].v == c[i].v); // the material
            // A ray from just inside leaves: the face it hits faces along it.
            size_t k = i % full_reach;
            if (k >= outside && (k - outside) % 2 == 0 &&
                glm::dot(n, glm::vec3(rays[i].direction_tmax)) <= 0.0f)
                ++inward;
        }
        INFO(layout_name(layout) << ": " << csg_hits << " CSG hits; " << differ
                                 << " rays hit different primitives" << mismatches.str()
                                 << "; largest relative t difference " << worst_t
                                 << ", normal 1 - cos " << worst_normal << "; " << inward
                                 << " rays from inside leave through an inward face; "
                                 << occlusion_differs << " shadow rays differ");
        CHECK(csg_hits > rays.size() / 10);
        CHECK(differ == 0);
        CHECK(occlusion_differs == 0);
        CHECK(inward == 0);
        CHECK(worst_t < 1e-5);
        CHECK(worst_normal < 1e-6); // (the 14-bit octahedral code of the normal)
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("csg scenes: many samples in one render still agree (lavapipe's loop limit)", "[csg]") {
    // llvmpipe ends every loop of an invocation once 65,535 iterations have run in it
    // (engine/gpu/passes.h): at 16 samples per pass the later samples' interval walks were
    // cut short (Whitted 4.5e-4 off Embree, measured). One sample per pass on a CPU device:
    // 2.3e-5 measured (a few rays part on rounding, as in the path test above).
    test::check_scene_file_agrees_within("scenes/geometry/csg-part.json", 48, 24, 16, "whitted",
                                         6e-5, 4e-4);
}
