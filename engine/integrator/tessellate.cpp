// tessellate_scene: Bezier patch and NURBS shapes into meshes, on the backend that will render them
// (geometry/bezier_tessellation.h plans; the GPU's kernels or the same code in C++ cut).
#include "integrator/integrator.h"

#include "geometry/bezier_tessellation.h"
#include "geometry/curve_tessellation.h"
#include "geometry/nurbs_tessellation.h"
#include "gpu/bezier_tessellator.h"
#include "gpu/nurbs_tessellator.h"
#include "geometry/implicit_polygonise.h"
#include "gpu/implicit_polygoniser.h"

#include <chrono>
#include <memory>
#include <stdexcept>

namespace lantern {

bool has_surfaces_to_tessellate(const Scene& scene) {
    if (!scene.bezier_patches.empty() || !scene.nurbs_surfaces.empty() ||
        !scene.bezier_curves.empty())
        return true;
    for (const ImplicitSurface& surface : scene.implicit_surfaces)
        if (!surface.traced) return true;
    return false;
}

TessellationReport tessellate_scene(Scene& scene, Backend backend, vk::Context* ctx) {
    if (backend == Backend::gpu && !ctx && has_surfaces_to_tessellate(scene))
        throw std::logic_error("tessellating on the GPU needs a Vulkan context");
    const auto start = std::chrono::steady_clock::now();
    TessellationReport report;
    // Each kernel is compiled once for the scene, when it is first needed.
    std::unique_ptr<gpu::BezierTessellator> bezier;
    std::unique_ptr<gpu::NurbsTessellator> nurbs;
    std::unique_ptr<gpu::ImplicitPolygoniser> implicit;
    for (const BezierPatchSet& set : scene.bezier_patches) {
        const TessellationPlan plan = plan_tessellation(set, scene.camera, scene.film, scene.source);
        if (backend == Backend::gpu && !bezier) bezier = std::make_unique<gpu::BezierTessellator>(*ctx);
        TriangleMesh mesh = backend == Backend::gpu ? bezier->run(set, plan)
                                                    : tessellate_on_cpu(set, plan);
        report.patches += set.patch_count();
        report.triangles += mesh.triangle_count();
        scene.meshes.push_back(std::move(mesh));
    }
    for (const NurbsSurface& surface : scene.nurbs_surfaces) {
        const NurbsPlan plan = plan_nurbs(surface, scene.camera, scene.film, scene.source);
        if (backend == Backend::gpu && !nurbs) nurbs = std::make_unique<gpu::NurbsTessellator>(*ctx);
        TriangleMesh mesh = backend == Backend::gpu ? nurbs->run(surface, plan)
                                                    : tessellate_nurbs_on_cpu(surface, plan);
        report.surfaces += 1;
        report.triangles += mesh.triangle_count();
        scene.meshes.push_back(std::move(mesh));
    }
    for (const BezierCurveSet& set : scene.bezier_curves) {
        // On the host for either backend (geometry/curve_tessellation.h).
        TriangleMesh mesh = tessellate_curves(set, scene.camera, scene.film, scene.source);
        report.curves += set.curves.size();
        report.triangles += mesh.triangle_count();
        scene.meshes.push_back(std::move(mesh));
    }
    scene.bezier_curves.clear();
    std::vector<ImplicitSurface> traced; // stay as they are, for the traversals
    for (const ImplicitSurface& surface : scene.implicit_surfaces) {
        if (surface.traced) {
            traced.push_back(surface);
            continue;
        }
        const ImplicitPlan plan = plan_implicit(surface);
        if (backend == Backend::gpu && !implicit) implicit = std::make_unique<gpu::ImplicitPolygoniser>(*ctx);
        TriangleMesh mesh = backend == Backend::gpu ? implicit->run(surface, plan, scene.source)
                                                    : polygonise_on_cpu(surface, plan, scene.source);
        report.implicit += 1;
        report.triangles += mesh.triangle_count();
        if (mesh.triangle_count() > 0) scene.meshes.push_back(std::move(mesh));
    }
    scene.bezier_patches.clear();
    scene.nurbs_surfaces.clear();
    scene.implicit_surfaces = std::move(traced);
    report.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return report;
}

} // namespace lantern
