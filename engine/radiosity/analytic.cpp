#include "radiosity/analytic.h"

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace lantern::radiosity {

uint32_t add_material(Scene& s, glm::vec3 albedo, glm::vec3 emission) {
    Material m;
    m.name = "m" + std::to_string(s.materials.size());
    m.albedo = albedo;
    m.emission = emission;
    s.materials.push_back(m);
    return uint32_t(s.materials.size() - 1);
}

void add_quad_facing(Scene& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d,
                     glm::vec3 towards, uint32_t material) {
    TriangleMesh mesh;
    mesh.name = "quad" + std::to_string(s.meshes.size());
    mesh.positions = {a, b, c, d};
    bool front = glm::dot(glm::cross(b - a, c - a), towards) >= 0.0f;
    mesh.indices =
        front ? std::vector<uint32_t>{0, 1, 2, 0, 2, 3} : std::vector<uint32_t>{0, 3, 2, 0, 2, 1};
    mesh.material = material;
    s.meshes.push_back(mesh);
}

void add_disk(Scene& s, glm::vec3 centre, glm::vec3 normal, float radius, uint32_t segments,
              uint32_t material) {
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
        mesh.positions.push_back(
            centre + r * (float(std::cos(k * step)) * t + float(std::sin(k * step)) * b));
    for (uint32_t k = 0; k < segments; ++k) {
        mesh.indices.push_back(0);
        mesh.indices.push_back(1 + k);
        mesh.indices.push_back(1 + (k + 1) % segments);
    }
    mesh.material = material;
    s.meshes.push_back(mesh);
}

std::vector<AnalyticCase> analytic_cases() {
    auto base = [] {
        Scene s;
        s.source = "closed-form case";
        s.integrator = "radiosity";
        s.radiosity.adaptive = false;
        add_material(s, glm::vec3(0.5f));
        return s;
    };
    std::vector<AnalyticCase> cases;
    {
        AnalyticCase c{"parallel squares 1x1, 1 apart", base(), 0.199825, 0.36f};
        add_quad_facing(c.scene, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, 0);
        add_quad_facing(c.scene, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {0, 0, -1}, 0);
        cases.push_back(c);
    }
    {
        AnalyticCase c{"parallel rectangles 1x1.5, 0.5 apart", base(), 0.475576, 0.36f};
        add_quad_facing(c.scene, {0, 0, 0}, {1, 0, 0}, {1, 1.5f, 0}, {0, 1.5f, 0}, {0, 0, 1}, 0);
        add_quad_facing(c.scene, {0, 0, 0.5f}, {1, 0, 0.5f}, {1, 1.5f, 0.5f}, {0, 1.5f, 0.5f},
                        {0, 0, -1}, 0);
        cases.push_back(c);
    }
    {
        AnalyticCase c{"perpendicular squares sharing an edge", base(), 0.200044, 0.36f};
        add_quad_facing(c.scene, {0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, {0, 1, 0}, 0);
        add_quad_facing(c.scene, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, 0);
        cases.push_back(c);
    }
    {
        AnalyticCase c{"coaxial disks r=1, 1 apart", base(), 0.381966, 1.1f};
        add_disk(c.scene, {0, 0, 0}, {0, 0, 1}, 1.0f, 64, 0);
        add_disk(c.scene, {0, 0, 1}, {0, 0, -1}, 1.0f, 64, 0);
        cases.push_back(c);
    }
    return cases;
}

std::vector<uint32_t> element_meshes(const Scene& scene, const PatchMesh& mesh) {
    std::vector<uint32_t> mesh_of_prim;
    for (uint32_t m = 0; m < scene.meshes.size(); ++m)
        mesh_of_prim.insert(mesh_of_prim.end(), scene.meshes[m].triangle_count(), m);
    std::vector<uint32_t> out;
    out.reserve(mesh.elements.size());
    for (const Element& e : mesh.elements)
        out.push_back(mesh_of_prim[mesh.roots[mesh.nodes[e.node].root].prim]);
    return out;
}

double mesh_form_factor(const Scene& scene, const PatchMesh& mesh, const std::vector<float>& f,
                        uint32_t from, uint32_t to) {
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

} // namespace lantern::radiosity
