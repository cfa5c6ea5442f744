// Implicit surfaces polygonised on the GPU (kernels/implicit_polygonise.comp): the octree
// and the triangles of the C++ code, in the same order, with vertices to float rounding,
// and the demo rendered on the GPU as
// on Embree (each backend polygonising for itself).
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "geometry/implicit_polygonise.h"
#include "gpu/implicit_polygoniser.h"
#include "io/compare.h"
#include "io/flip.h"
#include "integrator/integrator.h"
#include "scene/loader.h"

#include <glm/geometric.hpp>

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
    Scene scene = load_scene_file(test::source_path("scenes/geometry/metaballs-traced.json"));
    scene.film.width = 48;
    scene.film.height = 24;
    scene.integrator = "ao";
    const Image gpu = test::render_image(Backend::gpu, scene, 4);
    const Image cpu = test::render_image(Backend::embree, scene, 4);
    CHECK_BACKENDS_AGREE(gpu, cpu, 1e-5, 1e-4);
    CHECK(mean_rgb(cpu).y > 0.5);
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
