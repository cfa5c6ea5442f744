// NURBS surfaces tessellated on the GPU (kernels/nurbs_tessellate.comp): the same grid and
// triangles as the C++ tessellator, positions bit for bit and normals to an ulp (on
// lavapipe), and the demo rendered on
// the GPU as on Embree (each backend tessellating for itself).
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "geometry/nurbs_tessellation.h"
#include "gpu/nurbs_tessellator.h"
#include "io/compare.h"
#include "scene/loader.h"

#include <glm/geometric.hpp>

using namespace lantern;

TEST_CASE("nurbs: the GPU tessellates the demo's surfaces as the C++ code does", "[nurbs]") {
    const Scene scene = load_scene_file(test::source_path("scenes/geometry/nurbs-vase.json"));
    REQUIRE(scene.nurbs_surfaces.size() == 2);
    gpu::NurbsTessellator tessellator(test::gpu_context());
    for (NurbsSurface s : scene.nurbs_surfaces) {
        for (uint32_t segments : {0u, 5u}) {
            if (segments) {
                s.tessellation.mode = TessellationMode::segments;
                s.tessellation.segments = segments;
            }
            const NurbsPlan plan = plan_nurbs(s, scene.camera, scene.film, scene.source);
            const TriangleMesh cpu = tessellate_nurbs_on_cpu(s, plan);
            const TriangleMesh gpu = tessellator.run(s, plan);
            INFO(s.name << ", " << cpu.triangle_count() << " triangles");
            REQUIRE(gpu.positions.size() == cpu.positions.size());
            CHECK(gpu.indices == cpu.indices);
            float position = 0, normal = 0;
            for (size_t i = 0; i < cpu.positions.size(); ++i) {
                position = std::max(position, glm::length(gpu.positions[i] - cpu.positions[i]));
                normal = std::max(normal, glm::length(gpu.normals[i] - cpu.normals[i]));
                CHECK(gpu.uvs[i] == cpu.uvs[i]);
            }
            INFO("positions differ by up to " << position << ", normals by " << normal);
            // As for the Bezier patches: positions bit for bit on lavapipe, normals to an ulp
            // of normalize (8.9e-8 measured).
            CHECK(position == 0.0f);
            CHECK(normal < 2e-7f);
        }
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("nurbs: the demo renders on the GPU as on Embree", "[nurbs]") {
    // Measured: relative MSE 2.3e-12 (path), 2.8e-13 (whitted).
    test::check_scene_file_agrees("scenes/geometry/nurbs-vase.json", 48, 36, 4, {{"path", 1e-10}, {"whitted", 1e-10}});
}
