// Implicit surfaces polygonised on the GPU (kernels/implicit_polygonise.comp): the octree
// and the triangles of the C++ code, in the same order, with vertices to float rounding,
// and the demo rendered on the GPU as
// on Embree (each backend polygonising for itself).
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "cpu/embree_scene.h"
#include "csg_rays.h"
#include "geometry/implicit_polygonise.h"
#include "gpu/ray_tracer.h"
#include "render/flat_scene.h"
#include "shared/data/sdf_hit.h"
#include "shared/math/surface.h"
#include "gpu/implicit_polygoniser.h"
#include "io/compare.h"
#include "io/flip.h"
#include "integrator/integrator.h"
#include "scene/loader.h"

#include <glm/geometric.hpp>

#include <random>
#include <sstream>

using namespace lantern;

TEST_CASE("implicit: the GPU polygonises the demo's shapes as the C++ code does", "[implicit]") {
    const Scene scene = load_scene_file(test::source_path("scenes/geometry/metaballs.json"));
    gpu::ImplicitPolygoniser polygoniser(test::gpu_context());
    for (const ImplicitSurface& s : scene.implicit_surfaces) {
        const ImplicitPlan plan = plan_implicit(s);
        const TriangleMesh cpu = polygonise_on_cpu(s, plan, scene.source);
        const TriangleMesh gpu = polygoniser.run(s, plan, scene.source);
        INFO(s.name << ": " << cpu.triangle_count() << " triangles");
        REQUIRE(gpu.positions.size() == cpu.positions.size());
        float position = 0, normal = 0;
        for (size_t i = 0; i < cpu.positions.size(); ++i) {
            position = std::max(position, glm::length(gpu.positions[i] - cpu.positions[i]));
            normal = std::max(normal, glm::length(gpu.normals[i] - cpu.normals[i]));
        }
        INFO("positions differ by up to " << position << ", normals by " << normal);
        // Measured on lavapipe: metaballs bit for bit; soft objects' positions bit for bit,
        // normals 4.4e-7; blobby molecules (GLSL's exp against the C library's) positions
        // 6.2e-7, normals 2.4e-6. The same triangles in the same order in every case.
        CHECK(position < 1e-6f);
        CHECK(normal < 4e-6f);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("implicit: the demo renders on the GPU as on Embree", "[implicit]") {
    // Measured: relative MSE 4.9e-11 (path), 1.4e-12 (whitted).
    test::check_scene_file_agrees("scenes/geometry/metaballs.json", 48, 36, 4, {{"path", 1e-9}, {"whitted", 1e-9}});
}

TEST_CASE("implicit: the traced demo renders on the GPU as on Embree", "[implicit]") {
    // Both shapes: the polygonised one and the one traced directly (shared/geometry/
    // implicit_trace.h in the traversals and in Embree's user geometry).
    // Measured on lavapipe, 48x24 at 4 spp: relative MSE 2.3e-12 (path), 2.9e-14 (whitted).
    test::check_scene_file_agrees("scenes/geometry/metaballs-traced.json", 48, 24, 4,
                                  {{"path", 1e-10}, {"whitted", 1e-12}});
    // Ambient occlusion's rays are short and binary: where one grazes the traced surface, the
    // root's last bits (GLSL's sqrt and division against C++'s) decide it. Measured: relative
    // MSE 3.0e-6, means 4.3e-5 apart (one AO ray of a pixel or two).
    test::check_scene_file_agrees_within("scenes/geometry/metaballs-traced.json", 48, 24, 4, "ao",
                                         1e-5, 1e-4);
}

TEST_CASE("implicit: tessellate_scene polygonises all but the traced shapes, on both backends",
          "[implicit]") {
    for (Backend backend : {Backend::embree, Backend::gpu}) {
        Scene scene = load_scene_file(test::source_path("scenes/geometry/metaballs-traced.json"));
        REQUIRE(scene.implicit_surfaces.size() == 2);
        const size_t meshes = scene.meshes.size();
        const TessellationReport report = tessellate_scene(
            scene, backend, backend == Backend::gpu ? &test::gpu_context() : nullptr);
        INFO(backend_name(backend));
        CHECK(report.implicit == 1);
        CHECK(scene.meshes.size() == meshes + 1);
        REQUIRE(scene.implicit_surfaces.size() == 1);
        CHECK(scene.implicit_surfaces[0].name == "traced");
        CHECK_FALSE(has_surfaces_to_tessellate(scene));
    }
}

TEST_CASE("implicit: polygonised images converge on the traced one as the octree refines",
          "[implicit]") {
    // The demo's wax shape alone, traced and polygonised at 16 to 128 cells across: at the
    // same samples (so the same random numbers), the perceptual error to the traced image
    // halves with each halving of the cell (the polygonisation error), and is small at 128.
    Scene base = load_scene_file(test::source_path("scenes/geometry/metaballs-traced.json"));
    base.film.width = 96;
    base.film.height = 48;
    REQUIRE(base.implicit_surfaces.size() == 2);
    auto with = [&](bool traced, uint32_t resolution) {
        Scene s = base;
        ImplicitSurface shape = s.implicit_surfaces[1];
        shape.traced = traced;
        shape.resolution = resolution;
        s.implicit_surfaces = {shape};
        return test::render_image(Backend::embree, s, 4);
    };
    const Image traced = with(true, 0);
    std::vector<double> flip;
    for (uint32_t resolution : {16u, 32u, 64u, 128u}) {
        flip.push_back(flip_error(with(false, resolution), traced).mean);
        INFO(resolution << " cells: FLIP " << flip.back());
        CHECK(flip.back() > 0.0);
    }
    INFO("FLIP at 16, 32, 64, 128 cells: " << flip[0] << ", " << flip[1] << ", " << flip[2] << ", " << flip[3]);
    for (size_t i = 1; i < flip.size(); ++i) CHECK(flip[i] < 0.7 * flip[i - 1]);
    CHECK(flip.back() < 0.004);
}

TEST_CASE("implicit: rays from outside and from the traced surface hit on the GPU what they hit in Embree",
          "[implicit]") {
    Scene scene = load_scene_file(test::source_path("scenes/geometry/metaballs-traced.json"));
    scene.implicit_surfaces.erase(scene.implicit_surfaces.begin()); // the traced one alone
    REQUIRE(scene.implicit_surfaces.size() == 1);
    REQUIRE(scene.implicit_surfaces[0].traced);
    FlatScene flat = flatten_scene(scene);
    cpu::EmbreeScene embree(flat);
    const test::CsgRays set = test::csg_rays(flat, embree, glm::vec3(-1.55f, 0.95f, 0.0f), 5.0f,
                                             glm::vec3(1.4f, 0.9f, 1.2f), 8192, 5);
    const std::vector<shader::GpuRay>& rays = set.rays;
    const size_t outside = set.outside;
    std::vector<shader::GpuHit> c = embree.trace(rays, false);
    std::vector<shader::GpuHit> c_any = embree.trace(rays, true);
    for (BvhLayout layout : {BvhLayout::bvh2, BvhLayout::bvh8q}) {
        gpu::RayTracer gpu_tracer(test::gpu_context(), scene, layout);
        std::vector<shader::GpuHit> g = gpu_tracer.trace(rays, false);
        std::vector<shader::GpuHit> g_any = gpu_tracer.trace(rays, true);
        size_t hits = 0, differ = 0, occlusion_differs = 0;
        std::ostringstream mismatches;
        double worst_t = 0.0, worst_normal = 0.0;
        for (size_t i = 0; i < rays.size(); ++i) {
            if ((g_any[i].prim == shader::INVALID_ID) != (c_any[i].prim == shader::INVALID_ID))
                ++occlusion_differs;
            if (g[i].prim != c[i].prim) {
                if (++differ <= 4)
                    mismatches << "; ray " << i << (i % (rays.size() / 2) >= outside ? " (from the surface)" : "")
                               << ": GPU " << g[i].prim << " at " << g[i].t << ", Embree "
                               << c[i].prim << " at " << c[i].t;
                continue;
            }
            if (c[i].prim == shader::INVALID_ID ||
                shader::prim_kind(flat.primitives[c[i].prim]) != shader::PRIM_CSG)
                continue;
            ++hits;
            // (Absolute below t = 1: rays leaving the surface hit it again very near.)
            worst_t = std::max(worst_t, double(std::abs(g[i].t - c[i].t) / std::max(c[i].t, 1.0f)));
            worst_normal = std::max(worst_normal, 1.0 - double(glm::dot(shader::sdf_decode_normal(g[i].u),
                                                                       shader::sdf_decode_normal(c[i].u))));
            CHECK(g[i].v == c[i].v);
        }
        INFO(layout_name(layout) << ": " << rays.size() << " rays, " << hits << " hits on the traced surface; " << differ
                                 << " rays hit different primitives" << mismatches.str()
                                 << "; largest t difference (relative above 1) " << worst_t
                                 << ", normal 1 - cos " << worst_normal << "; "
                                 << occlusion_differs << " shadow rays differ");
        CHECK(hits > rays.size() / 10);
        CHECK(differ == 0);
        CHECK(occlusion_differs == 0);
        CHECK(worst_t < 1e-6);
        CHECK(worst_normal < 1e-6);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("implicit: many samples in one render of the traced demo still agree (lavapipe's loop limit)",
          "[implicit]") {
    // llvmpipe ends every loop of an invocation once 65,535 iterations have run in it
    // (engine/gpu/passes.h): at 16 samples per pass the first root finder's later samples
    // were cut short (relative MSE 8.7e-4 against Embree, measured). One sample per pass on
    // a CPU device now.
    test::check_scene_file_agrees_within("scenes/geometry/metaballs-traced.json", 48, 24, 16,
                                         "whitted", 1e-10, 1e-6); // 3.8e-13 measured
}
