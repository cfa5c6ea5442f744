#include "geometry/mesh_analysis.h"
#include "render/convex_hull.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>


#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>

namespace lantern {

namespace {

struct UnionFind {
    explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), uint32_t(0)); }
    uint32_t find(uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void join(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
    std::vector<uint32_t> parent;
};

struct PositionKey {
    uint32_t bits[3];
    bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};
struct PositionHash {
    size_t operator()(const PositionKey& k) const {
        uint64_t h = 1469598103934665603ull;
        for (uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
        return size_t(h);
    }
};

PositionKey key_of(glm::vec3 p) {
    PositionKey k;
    for (int i = 0; i < 3; ++i) {
        const float v = p[i] + 0.0f; // -0 and +0 weld
        std::memcpy(&k.bits[i], &v, 4);
    }
    return k;
}

struct EdgeUse {
    uint32_t faces = 0;
    int32_t direction = 0; // +1 for each use from the smaller vertex to the larger, -1 back
};

// The convex hull's area and volume (render/convex_hull.h), or why it has none.
void convex_hull(const std::vector<glm::dvec3>& points, MeshAnalysis& r) {
    const ConvexHull h = lantern::convex_hull(points);
    r.has_hull = h.ok;
    r.hull_area = h.area;
    r.hull_volume = h.volume;
    r.hull_error = h.error;
}

double corner_angle(const glm::dvec3& v, const glm::dvec3& p, const glm::dvec3& q) {
    const glm::dvec3 a = p - v, b = q - v;
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

} // namespace

MeshAnalysis analyse_mesh(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                          std::vector<double>* vertex_curvature,
                          std::vector<double>* vertex_mean_curvature) {
    MeshAnalysis r;
    r.input_vertices = positions.size();
    // Weld by exact position; then keep the faces whose three corners differ.
    std::unordered_map<PositionKey, uint32_t, PositionHash> welded;
    std::vector<uint32_t> weld_of(positions.size());
    std::vector<glm::dvec3> points;
    for (size_t i = 0; i < positions.size(); ++i) {
        auto [it, added] = welded.emplace(key_of(positions[i]), uint32_t(points.size()));
        if (added) points.emplace_back(positions[i]);
        weld_of[i] = it->second;
    }
    std::vector<uint32_t> faces;
    faces.reserve(indices.size());
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        uint32_t c[3];
        bool valid = true;
        for (int k = 0; k < 3; ++k) {
            valid = valid && indices[t + size_t(k)] < positions.size();
            c[k] = valid ? weld_of[indices[t + size_t(k)]] : 0;
        }
        if (!valid || c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) {
            ++r.degenerate_faces;
            continue;
        }
        faces.insert(faces.end(), c, c + 3);
    }
    const size_t face_count = faces.size() / 3;
    r.faces = face_count;
    // Vertices the faces use, numbered densely.
    std::vector<uint32_t> dense(points.size(), UINT32_MAX);
    std::vector<glm::dvec3> p;
    for (uint32_t& c : faces) {
        if (dense[c] == UINT32_MAX) {
            dense[c] = uint32_t(p.size());
            p.push_back(points[c]);
        }
        c = dense[c];
    }
    const size_t n = p.size();
    r.vertices = n;

    // Edges, with how many faces use them and in which directions.
    std::unordered_map<uint64_t, EdgeUse> edges;
    edges.reserve(faces.size());
    auto edge_key = [](uint32_t a, uint32_t b) {
        return (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
    };
    UnionFind components(n);
    for (size_t f = 0; f < face_count; ++f)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = faces[3 * f + size_t(k)], b = faces[3 * f + size_t((k + 1) % 3)];
            EdgeUse& e = edges[edge_key(a, b)];
            ++e.faces;
            e.direction += a < b ? 1 : -1;
            components.join(a, b);
        }
    r.edges = edges.size();
    std::vector<char> on_boundary(n, 0);
    UnionFind loops(n);
    bool oriented = true;
    for (const auto& [key, e] : edges) {
        const uint32_t a = uint32_t(key >> 32), b = uint32_t(key & 0xffffffffu);
        if (e.faces == 1) {
            ++r.boundary_edges;
            on_boundary[a] = on_boundary[b] = 1;
            loops.join(a, b);
        } else if (e.faces == 2) {
            oriented = oriented && e.direction == 0;
        } else {
            ++r.nonmanifold_edges;
        }
    }
    for (uint32_t v = 0; v < n; ++v) {
        if (components.find(v) == v) ++r.components;
        if (on_boundary[v] && loops.find(v) == v) ++r.boundary_loops;
    }

    // Around each vertex: its corners (CSR), their angles and the faces' areas.
    std::vector<uint32_t> first(n + 1, 0);
    for (uint32_t c : faces) ++first[c + 1];
    for (size_t v = 0; v < n; ++v) first[v + 1] += first[v];
    std::vector<uint32_t> corner_face(faces.size());
    {
        std::vector<uint32_t> fill(first.begin(), first.end() - 1);
        for (size_t i = 0; i < faces.size(); ++i) corner_face[fill[faces[i]]++] = uint32_t(i);
    }
    std::vector<double> angle_sum(n, 0.0), area_around(n, 0.0);
    // The cotangent Laplacian of the positions, and the area-weighted normals.
    std::vector<glm::dvec3> laplacian(n, glm::dvec3(0.0)), normal(n, glm::dvec3(0.0));
    std::vector<double> mixed_area(n, 0.0); // Meyer et al.'s Voronoi area, for H
    for (size_t f = 0; f < face_count; ++f) {
        const glm::dvec3 &a = p[faces[3 * f]], &b = p[faces[3 * f + 1]], &c = p[faces[3 * f + 2]];
        const glm::dvec3 twice = glm::cross(b - a, c - a);
        const double area = 0.5 * glm::length(twice);
        r.area += area;
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = faces[3 * f + size_t(k)];
            const uint32_t i = faces[3 * f + size_t((k + 1) % 3)], j = faces[3 * f + size_t((k + 2) % 3)];
            angle_sum[v] += corner_angle(p[v], p[i], p[j]);
            area_around[v] += area;
            normal[v] += twice;
            // The edge i–j faces corner v: its weight is cot(angle at v).
            const glm::dvec3 e1 = p[i] - p[v], e2 = p[j] - p[v];
            const double s = glm::length(glm::cross(e1, e2));
            if (s > 0.0) {
                const double cot = glm::dot(e1, e2) / s;
                laplacian[i] += cot * (p[i] - p[j]);
                laplacian[j] += cot * (p[j] - p[i]);
            }
        }
        // The mixed area: each corner's Voronoi region in a triangle without an obtuse
        // angle; in one with, half the triangle to the obtuse corner and a quarter to each
        // other.
        if (area > 0.0) {
            int obtuse = -1;
            double cots[3];
            for (int k = 0; k < 3; ++k) {
                const glm::dvec3& o = p[faces[3 * f + size_t(k)]];
                const glm::dvec3 e1 = p[faces[3 * f + size_t((k + 1) % 3)]] - o;
                const glm::dvec3 e2 = p[faces[3 * f + size_t((k + 2) % 3)]] - o;
                if (glm::dot(e1, e2) < 0.0) obtuse = k;
                cots[k] = glm::dot(e1, e2) / glm::length(glm::cross(e1, e2));
            }
            for (int k = 0; k < 3; ++k) {
                const uint32_t v = faces[3 * f + size_t(k)];
                if (obtuse >= 0) {
                    mixed_area[v] += obtuse == k ? 0.5 * area : 0.25 * area;
                    continue;
                }
                // (1/8)(|v u|² cot(at w) + |v w|² cot(at u)), u, w the other corners.
                const int ku = (k + 1) % 3, kw = (k + 2) % 3;
                const glm::dvec3 vu = p[faces[3 * f + size_t(ku)]] - p[v];
                const glm::dvec3 vw = p[faces[3 * f + size_t(kw)]] - p[v];
                mixed_area[v] += (glm::dot(vu, vu) * cots[kw] + glm::dot(vw, vw) * cots[ku]) / 8.0;
            }
        }
    }
    // A vertex is manifold when its faces form one fan: faces joined across the edges at v.
    std::unordered_map<uint32_t, uint32_t> seen; // neighbour -> the first local corner with it
    for (uint32_t v = 0; v < n; ++v) {
        const uint32_t count = first[v + 1] - first[v];
        UnionFind fan(count);
        seen.clear();
        for (uint32_t i = 0; i < count; ++i) {
            const uint32_t corner = corner_face[first[v] + i];
            const size_t f = corner / 3, k = corner % 3;
            for (size_t j : {(k + 1) % 3, (k + 2) % 3}) {
                auto [it, added] = seen.emplace(faces[3 * f + j], i);
                if (!added) fan.join(i, it->second);
            }
        }
        uint32_t fans = 0;
        for (uint32_t i = 0; i < count; ++i) fans += fan.find(i) == i;
        if (fans > 1) ++r.nonmanifold_vertices;
    }
    r.manifold = r.nonmanifold_edges == 0 && r.nonmanifold_vertices == 0;
    r.oriented = r.manifold && oriented;
    r.euler = int64_t(r.vertices) - int64_t(r.edges) + int64_t(r.faces);
    r.two_pi_chi = 2.0 * M_PI * double(r.euler);
    if (r.oriented) {
        const int64_t twice = 2 * int64_t(r.components) - int64_t(r.boundary_loops) - r.euler;
        if (twice >= 0 && twice % 2 == 0) r.genus = twice / 2;
    }
    bool first_curvature = true;
    double curvature_sum = 0.0, mean_sum = 0.0;
    std::vector<double> curvature(vertex_curvature ? n : 0, std::nan(""));
    std::vector<double> mean_curvature(vertex_mean_curvature ? n : 0, std::nan(""));
    for (uint32_t v = 0; v < n; ++v) {
        const double deficit = (on_boundary[v] ? M_PI : 2.0 * M_PI) - angle_sum[v];
        r.total_angle_deficit += deficit;
        if (on_boundary[v] || !(area_around[v] > 0.0)) continue;
        const double k = deficit / (area_around[v] / 3.0);
        const double nl = glm::length(normal[v]);
        const double h = nl > 0.0 && mixed_area[v] > 0.0
                             ? glm::dot(laplacian[v], normal[v] / nl) / (4.0 * mixed_area[v])
                             : 0.0;
        if (vertex_curvature) curvature[v] = k;
        if (vertex_mean_curvature) mean_curvature[v] = h;
        ++r.interior_vertices;
        curvature_sum += k;
        mean_sum += h;
        r.curvature_min = first_curvature ? k : std::min(r.curvature_min, k);
        r.curvature_max = first_curvature ? k : std::max(r.curvature_max, k);
        r.mean_curvature_min = first_curvature ? h : std::min(r.mean_curvature_min, h);
        r.mean_curvature_max = first_curvature ? h : std::max(r.mean_curvature_max, h);
        first_curvature = false;
    }
    if (r.interior_vertices > 0) {
        r.curvature_mean = curvature_sum / double(r.interior_vertices);
        r.mean_curvature_mean = mean_sum / double(r.interior_vertices);
    }
    if (vertex_mean_curvature) {
        vertex_mean_curvature->assign(positions.size(), std::nan(""));
        for (size_t i = 0; i < positions.size(); ++i)
            if (dense[weld_of[i]] != UINT32_MAX)
                (*vertex_mean_curvature)[i] = mean_curvature[dense[weld_of[i]]];
    }
    if (vertex_curvature) {
        vertex_curvature->assign(positions.size(), std::nan(""));
        for (size_t i = 0; i < positions.size(); ++i)
            if (dense[weld_of[i]] != UINT32_MAX) (*vertex_curvature)[i] = curvature[dense[weld_of[i]]];
    }
    if (r.oriented && r.boundary_edges == 0) {
        double six_volume = 0.0;
        for (size_t f = 0; f < face_count; ++f)
            six_volume += glm::dot(p[faces[3 * f]], glm::cross(p[faces[3 * f + 1]], p[faces[3 * f + 2]]));
        r.volume = std::abs(six_volume) / 6.0;
    }
    if (!vertex_curvature && !vertex_mean_curvature) convex_hull(p, r);
    return r;
}

MeshAnalysis analyse_scene_meshes(const Scene& scene) {
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
    auto add = [&](const TriangleMesh& mesh, const glm::mat4* transform) {
        const uint32_t base = uint32_t(positions.size());
        for (const glm::vec3& q : mesh.positions)
            positions.push_back(transform ? glm::vec3(*transform * glm::vec4(q, 1.0f)) : q);
        for (uint32_t i : mesh.indices) indices.push_back(i < mesh.positions.size() ? base + i : UINT32_MAX);
    };
    for (const TriangleMesh& mesh : scene.meshes)
        if (!mesh.instanced) add(mesh, nullptr);
    for (const MeshInstance& instance : scene.instances)
        if (instance.mesh < scene.meshes.size()) add(scene.meshes[instance.mesh], &instance.transform);
    return analyse_mesh(positions, indices);
}

} // namespace lantern
