#include "scene/scene.h"
#include "shared/data/scene_data.h"
#include "shared/geometry/implicit_field.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lantern {

Camera camera_look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float vfov_degrees) {
    Camera camera;
    camera.position = eye;
    camera.direction = glm::normalize(target - eye);
    camera.up = up;
    // The viewing plane has half-height 1, so its distance fixes the field of view.
    camera.plane_distance = 1.0f / std::tan(glm::radians(vfov_degrees) * 0.5f);
    // Looking at something usually means wanting it sharp once a lens is added.
    camera.focus_distance = glm::length(target - eye);
    return camera;
}

void select_frame(Scene& scene, uint64_t frame) {
    const CameraAnimation& anim = scene.camera_animation;
    if (anim.empty())
        throw InputError(scene.source, "", 0, 0,
                         "frame " + std::to_string(frame) +
                             " asked for, but the scene's camera is not animated (give it a "
                             "camera_path, or animate a glTF model's camera)");
    if (frame < anim.first_frame || frame > anim.last_frame())
        throw InputError(scene.source, "", 0, 0,
                         "frame " + std::to_string(frame) + " is outside the camera animation, "
                         "which has frames " + std::to_string(anim.first_frame) + " to " +
                             std::to_string(anim.last_frame()));
    scene.camera = anim.at(uint32_t(frame));
}

float camera_vfov_degrees(const Camera& camera) {
    return glm::degrees(2.0f * std::atan(1.0f / camera.plane_distance));
}

namespace {

bool has_instances(const Scene& scene, const TriangleMesh& mesh) {
    for (const MeshInstance& instance : scene.instances)
        if (instance.mesh < scene.meshes.size() && &scene.meshes[instance.mesh] == &mesh)
            return true;
    return false;
}

} // namespace

size_t Scene::triangle_count() const {
    size_t n = 0;
    for (const TriangleMesh& mesh : meshes)
        if (!mesh.instanced) n += mesh.triangle_count();
    for (const MeshInstance& instance : instances)
        if (instance.mesh < meshes.size()) n += meshes[instance.mesh].triangle_count();
    return n;
}

void implicit_bounds(const ImplicitSurface& s, glm::vec3& lo, glm::vec3& hi) {
    lo = glm::vec3(std::numeric_limits<float>::max());
    hi = glm::vec3(-std::numeric_limits<float>::max());
    for (const ImplicitBall& b : s.balls) {
        float reach = b.radius;
        if (s.field == shader::IMPLICIT_BLOBBY) // a e^(-r²/b²) = T / 1000
            reach = b.radius * std::sqrt(std::max(std::log(1000.0f * b.strength / s.threshold), 0.0f));
        lo = glm::min(lo, b.center - glm::vec3(reach));
        hi = glm::max(hi, b.center + glm::vec3(reach));
    }
}

std::vector<size_t> curve_joins_breaking(const std::vector<glm::vec3>& points,
                                         CurveContinuity continuity) {
    std::vector<size_t> breaks;
    if (continuity == CurveContinuity::c0) return breaks;
    for (size_t k = 1; 3 * k + 1 < points.size(); ++k) {
        const glm::dvec3 in = glm::dvec3(points[3 * k]) - glm::dvec3(points[3 * k - 1]);
        const glm::dvec3 out = glm::dvec3(points[3 * k + 1]) - glm::dvec3(points[3 * k]);
        const double li = glm::length(in), lo = glm::length(out);
        bool ok = li > 0.0 && lo > 0.0;
        if (ok) {
            const double cosine = glm::dot(in, out) / (li * lo);
            ok = cosine >= std::cos(1e-3);
        }
        if (ok && continuity == CurveContinuity::c1)
            ok = glm::length(in - out) <= 1e-3 * std::max(li, lo);
        if (!ok) breaks.push_back(k);
    }
    return breaks;
}

bool Scene::has_emitters() const {
    if (!point_lights.empty()) return true;
    if (background != glm::vec3(0.0f)) return true;
    if (environment.texture != no_texture && environment.intensity > 0.0f) return true;
    auto emits = [&](uint32_t material) {
        return material < materials.size() && materials[material].emission != glm::vec3(0.0f);
    };
    for (const Sphere& sphere : spheres) {
        if (emits(sphere.material)) return true;
    }
    for (const CsgShape& csg : csg_shapes)
        for (const CsgNode& node : csg.program)
            if (node.kind < shader::CSG_UNION && emits(node.material)) return true; // its solids
    for (const BezierPatchSet& patches : bezier_patches)
        if (patches.patch_count() > 0 && emits(patches.material)) return true;
    for (const NurbsSurface& surface : nurbs_surfaces)
        if (emits(surface.material)) return true;
    for (const ImplicitSurface& surface : implicit_surfaces)
        if (emits(surface.material)) return true;
    for (const BezierCurveSet& set : bezier_curves)
        if (emits(set.material)) return true;
    for (const TriangleMesh& mesh : meshes) {
        // (An instanced mesh that no instance places draws nothing.)
        if (mesh.instanced && !has_instances(*this, mesh)) continue;
        if (mesh.triangle_materials.empty()) {
            if (mesh.triangle_count() > 0 && emits(mesh.material)) return true;
        } else {
            for (uint32_t m : mesh.triangle_materials) {
                if (emits(m)) return true;
            }
        }
    }
    return false;
}

} // namespace lantern

namespace lantern {

void uv_transform_from_trs(glm::vec2 offset, float rotation, glm::vec2 scale, Texture& texture) {
    const float c = std::cos(rotation), s = std::sin(rotation);
    // Columns of R · S: R = [[c, s], [-s, c]] (rows), S = diag(sx, sy).
    texture.uv_matrix = glm::mat2(glm::vec2(c * scale.x, -s * scale.x), glm::vec2(s * scale.y, c * scale.y));
    texture.uv_offset = offset;
}

} // namespace lantern
