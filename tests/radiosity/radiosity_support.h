// Scenes and measurements for the radiosity tests (CPU and GPU suites): rooms and pairs of
// patches built in code, and surface-to-surface form factors summed from element rows.
#pragma once

#include "radiosity/radiosity.h"
#include "scene/flat_scene.h"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <numeric>
#include <vector>

namespace lantern::test {

inline uint32_t add_material(Scene& s, glm::vec3 albedo, glm::vec3 emission = glm::vec3(0.0f)) {
    Material m;
    m.name = "m" + std::to_string(s.materials.size());
    m.albedo = albedo;
    m.emission = emission;
    s.materials.push_back(m);
    return uint32_t(s.materials.size() - 1);
}

// Triangles (a, b, c) and (a, c, d): the front side faces along (b - a) x (c - a).
inline void add_quad(Scene& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d,
                     uint32_t material) {
    TriangleMesh mesh;
    mesh.name = "quad" + std::to_string(s.meshes.size());
    mesh.positions = {a, b, c, d};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    mesh.material = material;
    s.meshes.push_back(mesh);
}

// A disk as a fan of `segments` triangles of the same area as the disk, facing `normal`.
inline void add_disk(Scene& s, glm::vec3 centre, glm::vec3 normal, float radius,
                     uint32_t segments, uint32_t material) {
    glm::vec3 n = glm::normalize(normal);
    glm::vec3 t = glm::normalize(std::abs(n.x) < 0.9f ? glm::cross(n, glm::vec3(1, 0, 0))
                                                      : glm::cross(n, glm::vec3(0, 1, 0)));
    glm::vec3 b = glm::cross(n, t);
    const double step = 2.0 * glm::pi<double>() / segments;
    // The polygon's circumradius that gives it the disk's area.
    float r = radius * float(std::sqrt(glm::pi<double>() / (0.5 * segments * std::sin(step))));
    TriangleMesh mesh;
    mesh.name = "disk" + std::to_string(s.meshes.size());
    mesh.positions.push_back(centre);
    for (uint32_t k = 0; k < segments; ++k)
        mesh.positions.push_back(centre + r * (float(std::cos(k * step)) * t + float(std::sin(k * step)) * b));
    for (uint32_t k = 0; k < segments; ++k) {
        mesh.indices.push_back(0);
        mesh.indices.push_back(1 + k);
        mesh.indices.push_back(1 + (k + 1) % segments);
    }
    mesh.material = material;
    s.meshes.push_back(mesh);
}

// A camera and film that the tests never look through unless they render.
inline Scene empty_scene() {
    Scene s;
    s.source = "test scene";
    s.integrator = "radiosity";
    s.film.width = s.film.height = 16;
    s.radiosity.adaptive = false;
    return s;
}

// A quad a, b, c, d (in order around it) turned so that its front faces `towards`.
inline void add_quad_facing(Scene& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d,
                            glm::vec3 towards, uint32_t material) {
    if (glm::dot(glm::cross(b - a, c - a), towards) >= 0.0f)
        add_quad(s, a, b, c, d, material);
    else
        add_quad(s, a, d, c, b, material);
}

// The six faces of the axis-aligned box [lo, hi], facing in (a room) or out (a block).
inline void add_box(Scene& s, glm::vec3 lo, glm::vec3 hi, bool facing_in, uint32_t material) {
    for (int axis = 0; axis < 3; ++axis)
        for (int end = 0; end < 2; ++end) {
            int u = (axis + 1) % 3, v = (axis + 2) % 3;
            glm::vec3 q[4];
            for (int k = 0; k < 4; ++k) {
                glm::vec3 p;
                p[axis] = end ? hi[axis] : lo[axis];
                p[u] = (k == 1 || k == 2) ? hi[u] : lo[u];
                p[v] = (k >= 2) ? hi[v] : lo[v];
                q[k] = p;
            }
            glm::vec3 out(0.0f);
            out[axis] = end ? 1.0f : -1.0f;
            add_quad_facing(s, q[0], q[1], q[2], q[3], facing_in ? -out : out, material);
        }
}

// The scene mesh each element lies on.
inline std::vector<uint32_t> element_meshes(const Scene& scene, const radiosity::PatchMesh& mesh) {
    std::vector<uint32_t> mesh_of_prim;
    for (uint32_t m = 0; m < scene.meshes.size(); ++m)
        mesh_of_prim.insert(mesh_of_prim.end(), scene.meshes[m].triangle_count(), m);
    std::vector<uint32_t> out;
    for (const radiosity::Element& e : mesh.elements)
        out.push_back(mesh_of_prim[mesh.roots[mesh.nodes[e.node].root].prim]);
    return out;
}

// Every row of the mesh's form-factor matrix, dense (n x n).
inline std::vector<float> all_rows(radiosity::FormFactorBackend& backend, uint32_t n) {
    std::vector<uint32_t> ids(n);
    std::iota(ids.begin(), ids.end(), 0u);
    std::vector<float> out;
    backend.rows(ids, out);
    return out;
}

// F(scene mesh `from` -> scene mesh `to`): the area-weighted mean over from's elements of
// their summed form factors to to's elements.
inline double mesh_form_factor(const Scene& scene, const radiosity::PatchMesh& mesh,
                               const std::vector<float>& f, uint32_t from, uint32_t to) {
    std::vector<uint32_t> on = element_meshes(scene, mesh);
    const size_t n = mesh.elements.size();
    double weighted = 0.0, area = 0.0;
    for (size_t i = 0; i < n; ++i) {
        if (on[i] != from) continue;
        double row = 0.0;
        for (size_t j = 0; j < n; ++j)
            if (on[j] == to) row += f[i * n + j];
        weighted += mesh.elements[i].area * row;
        area += mesh.elements[i].area;
    }
    return area > 0.0 ? weighted / area : 0.0;
}

} // namespace lantern::test
