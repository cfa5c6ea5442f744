// tessellate_scene: Bezier patch shapes into meshes, on the backend that will render them
// (geometry/bezier_tessellation.h plans; the GPU's kernels or the same code in C++ cut).
#include "integrator/integrator.h"

#include "geometry/bezier_tessellation.h"
#include "gpu/bezier_tessellator.h"

#include <chrono>
#include <stdexcept>

namespace lantern {

TessellationReport tessellate_scene(Scene& scene, Backend backend, vk::Context* ctx) {
    if (backend == Backend::gpu && !ctx && !scene.bezier_patches.empty())
        throw std::logic_error("tessellating on the GPU needs a Vulkan context");
    const auto start = std::chrono::steady_clock::now();
    TessellationReport report;
    for (const BezierPatchSet& set : scene.bezier_patches) {
        const TessellationPlan plan = plan_tessellation(set, scene.camera, scene.film, scene.source);
        TriangleMesh mesh = backend == Backend::gpu ? gpu::tessellate_on_gpu(*ctx, set, plan)
                                                    : tessellate_on_cpu(set, plan);
        report.patches += set.patch_count();
        report.triangles += mesh.triangle_count();
        scene.meshes.push_back(std::move(mesh));
    }
    scene.bezier_patches.clear();
    report.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return report;
}

} // namespace lantern
