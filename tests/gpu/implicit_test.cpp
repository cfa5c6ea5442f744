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
