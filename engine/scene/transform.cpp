#include "scene/transform.h"

#include "core/error.h"
#include "core/memory_budget.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace lantern {

glm::mat4 euler_rotation_degrees(glm::vec3 degrees) {
    glm::vec3 r = glm::radians(degrees);
    float cx = std::cos(r.x), sx = std::sin(r.x);
    float cy = std::cos(r.y), sy = std::sin(r.y);
    float cz = std::cos(r.z), sz = std::sin(r.z);
    // GLM matrices are column-major: m[column][row].
    glm::mat4 rx(1.0f), ry(1.0f), rz(1.0f);
    rx[1][1] = cx, rx[1][2] = sx, rx[2][1] = -sx, rx[2][2] = cx;
    ry[0][0] = cy, ry[0][2] = -sy, ry[2][0] = sy, ry[2][2] = cy;
    rz[0][0] = cz, rz[0][1] = sz, rz[1][0] = -sz, rz[1][1] = cz;
    return rz * ry * rx;
}

glm::mat4 compose_trs(glm::vec3 translate, const glm::mat4& rotate, glm::vec3 scale) {
    glm::mat4 s(1.0f);
    s[0][0] = scale.x, s[1][1] = scale.y, s[2][2] = scale.z;
    glm::mat4 t(1.0f);
    t[3] = glm::vec4(translate, 1.0f);
    return t * rotate * s;
}

bool is_similarity(const glm::mat4& m, float* scale) {
    glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
    float l0 = glm::length(c0), l1 = glm::length(c1), l2 = glm::length(c2);
    float l = std::max({l0, l1, l2});
    if (!(l > 0.0f)) return false;
    // Tolerances are relative: user-typed matrices have a handful of significant digits.
    const float tol = 1e-4f;
    auto close = [&](float a, float b) { return std::abs(a - b) <= tol * l; };
    if (!close(l0, l1) || !close(l1, l2) || !close(l0, l2)) return false;
    float l_sq = l * l;
    if (std::abs(glm::dot(c0, c1)) > tol * l_sq || std::abs(glm::dot(c0, c2)) > tol * l_sq ||
        std::abs(glm::dot(c1, c2)) > tol * l_sq)
        return false;
    if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f) return false;
    if (scale) *scale = (l0 + l1 + l2) / 3.0f;
    return true;
}

bool transform_mesh(TriangleMesh& mesh, const glm::mat4& m) {
    bool finite = true;
    for (glm::vec3& p : mesh.positions) {
        p = glm::vec3(m * glm::vec4(p, 1.0f));
        finite = finite && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    }
    // Normals go by the inverse transpose, which keeps them perpendicular to the surface
    // under non-uniform scales. A singular transform flattens the mesh and leaves no
    // meaningful normals, so they are dropped; a single normal that degenerates becomes
    // zero. Either way shading falls back to the geometric normal there.
    if (!mesh.normals.empty()) {
        glm::mat3 linear(m);
        if (glm::determinant(linear) == 0.0f) {
            mesh.normals.clear();
        } else {
            glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
            for (glm::vec3& n : mesh.normals) {
                glm::vec3 t = normal_matrix * n;
                float length = glm::length(t);
                n = std::isfinite(length) && length > 0.0f ? t / length : glm::vec3(0.0f);
            }
        }
    }
    if (glm::determinant(glm::mat3(m)) < 0.0f) {
        for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
            std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
    }
    return finite;
}

bool add_instance(Scene& scene, uint32_t mesh, const glm::mat4& m) {
    const TriangleMesh& source = scene.meshes.at(mesh);
    const bool affine = m[0][3] == 0.0f && m[1][3] == 0.0f && m[2][3] == 0.0f && m[3][3] == 1.0f;
    if (!affine || !(glm::determinant(glm::mat3(m)) > 0.0f)) {
        TriangleMesh copy = source;
        copy.instanced = false;
        if (!transform_mesh(copy, m)) return false;
        scene.meshes.push_back(std::move(copy));
        return true;
    }
    // An affine map of the box's corners bounds the images of the points inside it.
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : source.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    for (int c = 0; c < 8 && !source.positions.empty(); ++c) {
        glm::vec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
        glm::vec3 p(m * glm::vec4(corner, 1.0f));
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    }
    scene.instances.push_back(MeshInstance{mesh, m});
    return true;
}

void expand_instances(Scene& scene) {
    if (scene.instances.empty()) return;
    uint64_t bytes = 0;
    for (const MeshInstance& instance : scene.instances) {
        const TriangleMesh& mesh = scene.meshes.at(instance.mesh);
        bytes += mesh.positions.size() * (sizeof(glm::vec3) * 2 + sizeof(glm::vec2) * 2 +
                                          sizeof(glm::vec4)) +
                 mesh.indices.size() * sizeof(uint32_t);
    }
    check_memory_budget(bytes, "expanding the instances into world-space meshes", scene.source);
    std::vector<TriangleMesh> meshes;
    for (const MeshInstance& instance : scene.instances) {
        TriangleMesh copy = scene.meshes[instance.mesh];
        copy.instanced = false;
        transform_mesh(copy, instance.transform);
        meshes.push_back(std::move(copy));
    }
    std::vector<TriangleMesh> kept;
    for (TriangleMesh& mesh : scene.meshes)
        if (!mesh.instanced) kept.push_back(std::move(mesh));
    kept.insert(kept.end(), std::make_move_iterator(meshes.begin()),
                std::make_move_iterator(meshes.end()));
    scene.meshes = std::move(kept);
    scene.instances.clear();
}

} // namespace lantern
