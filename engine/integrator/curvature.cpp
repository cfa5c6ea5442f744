#include "integrator/curvature.h"

#include "core/error.h"
#include "geometry/mesh_analysis.h"
#include "integrator/twin.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lantern {

namespace {

const glm::vec3 kNegative(0.08f, 0.25f, 0.9f);
const glm::vec3 kZero(1.0f);
const glm::vec3 kPositive(0.9f, 0.12f, 0.06f);
const glm::vec3 kNone(0.35f);

} // namespace

glm::vec3 curvature_colour(double k, double scale) {
    if (!std::isfinite(k)) return kNone;
    const float t = float(std::clamp(k / scale, -1.0, 1.0));
    return t < 0.0f ? kZero + (-t) * (kNegative - kZero) : kZero + t * (kPositive - kZero);
}

void make_curvature_view(Scene& scene) {
    std::vector<std::vector<double>> curvature(scene.meshes.size());
    std::vector<double> magnitudes;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const TriangleMesh& mesh = scene.meshes[m];
        if (scene.curvature_view_mean)
            analyse_mesh(mesh.positions, mesh.indices, nullptr, &curvature[m]);
        else
            analyse_mesh(mesh.positions, mesh.indices, &curvature[m]);
        for (double k : curvature[m])
            if (std::isfinite(k)) magnitudes.push_back(std::abs(k));
    }
    double scale = 0.0;
    if (!magnitudes.empty()) {
        const size_t at = std::min(magnitudes.size() - 1, size_t(0.95 * double(magnitudes.size())));
        std::nth_element(magnitudes.begin(), magnitudes.begin() + std::ptrdiff_t(at), magnitudes.end());
        scale = magnitudes[at];
    }
    // A flat scene (every K 0) still gets a scale, so its white shows as zero.
    if (!(scale > 0.0) || !std::isfinite(scale)) scale = 1.0;

    // One white material for the meshes (their vertex colours tint it), one grey for the rest.
    Material white;
    white.name = "curvature view";
    white.albedo = glm::vec3(1.0f);
    Material grey = white;
    grey.name = "curvature view (not a mesh)";
    grey.albedo = kNone;
    scene.materials = {white, grey};
    scene.textures.clear();
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        TriangleMesh& mesh = scene.meshes[m];
        mesh.material = 0;
        mesh.triangle_materials.clear();
        mesh.uvs.clear();
        mesh.uvs1.clear();
        mesh.colors.resize(mesh.positions.size());
        for (size_t i = 0; i < mesh.positions.size(); ++i)
            mesh.colors[i] = glm::vec4(curvature_colour(curvature[m][i], scale), 1.0f);
    }
    for (Sphere& s : scene.spheres) s.material = 1;
    for (SdfObject& o : scene.sdf_objects)
        for (SdfNode& n : o.nodes) n.material = 1;
    for (CsgShape& c : scene.csg_shapes) {
        c.material = 1;
        for (CsgNode& n : c.program) n.material = 1;
    }
    for (ImplicitSurface& s : scene.implicit_surfaces) s.material = 1; // those traced
    // Only the ambient term lights it, at full strength, over a dark background.
    scene.point_lights.clear();
    scene.environment = Environment{};
    scene.background = glm::vec3(0.02f);
    scene.ambient = 1.0f;
    scene.max_depth = 1;
    scene.curvature_view_scale = float(scale);
}

namespace integrator_twins {

std::unique_ptr<Integrator> make_curvature(const PreparedScene& scene) {
    if (!(scene.scene().curvature_view_scale > 0.0f))
        throw std::logic_error("the curvature view over a scene that adapt_scene_to_integrator "
                               "has not made one");
    return make_whitted(scene);
}

} // namespace integrator_twins

} // namespace lantern
