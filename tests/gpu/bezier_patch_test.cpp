// Bezier patches tessellated on the GPU (kernels/bezier_tessellate.comp): the same triangles
// as the C++ tessellator (identical indices, and on lavapipe identical positions, normals to an ulp), a
// watertight closed model from the GPU's own output, and the teapot demo rendered on the GPU
// as Embree renders it (each backend tessellating for itself).
#include "gpu_support.h"
#include "render_support.h"
#include "patch_models.h"
#include "support.h"

#include "geometry/bezier_tessellation.h"
#include "geometry/mesh_analysis.h"
#include "gpu/bezier_tessellator.h"
#include "io/compare.h"
#include "scene/loader.h"

#include <glm/geometric.hpp>

using namespace lantern;

namespace {

struct Difference {
    float position = 0.0f, normal = 0.0f, uv = 0.0f;
};

Difference compare(const TriangleMesh& a, const TriangleMesh& b) {
    Difference d;
    for (size_t i = 0; i < a.positions.size(); ++i) {
        d.position = std::max(d.position, glm::length(a.positions[i] - b.positions[i]));
        d.normal = std::max(d.normal, glm::length(a.normals[i] - b.normals[i]));
        d.uv = std::max(d.uv, glm::length(a.uvs[i] - b.uvs[i]));
    }
    return d;
}

} // namespace

TEST_CASE("bezier patches: the GPU cuts the teapot as the C++ tessellator does", "[patch]") {
    Scene scene = load_scene_file(test::source_path("scenes/geometry/teapot.json"));
    REQUIRE(scene.bezier_patches.size() == 1);
    BezierPatchSet set = scene.bezier_patches[0];
    struct Case {
        TessellationMode mode;
        float tolerance;
        uint32_t segments;
    };
    for (Case c : {Case{TessellationMode::pixels, 0.5f, 0}, Case{TessellationMode::world, 0.002f, 0},
                   Case{TessellationMode::segments, 0.0f, 33}}) {
        set.tessellation.mode = c.mode;
        set.tessellation.tolerance = c.tolerance;
        set.tessellation.segments = c.segments;
        const TessellationPlan plan = plan_tessellation(set, scene.camera, scene.film, "test");
        const TriangleMesh cpu = tessellate_on_cpu(set, plan);
        const TriangleMesh gpu = gpu::tessellate_on_gpu(test::gpu_context(), set, plan);
        INFO(plan.triangle_count << " triangles");
        REQUIRE(gpu.indices.size() == cpu.indices.size());
        REQUIRE(gpu.positions.size() == cpu.positions.size());
        CHECK(gpu.indices == cpu.indices);
        const Difference d = compare(gpu, cpu);
        // The same arithmetic in the same order: positions bit for bit on lavapipe
        // (measured), normals to an ulp of normalize (1.03e-7 measured), which is what lets
        // the two backends' images agree to traversal rounding.
        CHECK(d.position == 0.0f);
        INFO("normals differ by up to " << double(d.normal));
        CHECK(d.normal < 2e-7f);
        CHECK(d.uv == 0.0f);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("bezier patches: the GPU's tessellation of a closed model is watertight", "[patch]") {
    BezierPatchSet set = test::rounded_box(glm::vec3(3.0f, 1.0f, 0.5f));
    set.tessellation.mode = TessellationMode::world;
    set.tessellation.tolerance = 0.003f;
    const TessellationPlan plan = plan_tessellation(set, Camera{}, Film{}, "test");
    const TriangleMesh gpu = gpu::tessellate_on_gpu(test::gpu_context(), set, plan);
    const MeshAnalysis a = analyse_mesh(gpu.positions, gpu.indices);
    INFO(gpu.triangle_count() << " triangles");
    CHECK(a.boundary_edges == 0);
    CHECK(a.nonmanifold_edges == 0);
    CHECK(a.degenerate_faces == 0);
    CHECK(a.euler == 2);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("bezier patches: the teapot renders on the GPU as on Embree", "[patch]") {
    // Measured: relative MSE 3.4e-12 (path), 1.6e-13 (whitted): the tessellations are
    // identical, so only the traversals' rounding parts the images.
    test::check_scene_file_agrees("scenes/geometry/teapot.json", 48, 36, 4, {{"path", 1e-10}, {"whitted", 1e-10}});
}
