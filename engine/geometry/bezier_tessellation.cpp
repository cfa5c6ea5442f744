#include "geometry/bezier_tessellation.h"

#include "core/error.h"
#include "core/memory_budget.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lantern {

namespace {

uint32_t depth_needed(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, float tolerance,
                      uint32_t depth, uint32_t max_depth) {
    if (depth >= max_depth || bezier_flat(p0, p1, p2, p3, tolerance)) return depth;
    // The notes' halving: Q = the first half's control points, R = the second's.
    const glm::vec3 q1 = 0.5f * (p0 + p1);
    const glm::vec3 q2 = 0.25f * p0 + 0.5f * p1 + 0.25f * p2;
    const glm::vec3 mid = 0.125f * p0 + 0.375f * p1 + 0.375f * p2 + 0.125f * p3;
    const glm::vec3 r2 = 0.25f * p1 + 0.5f * p2 + 0.25f * p3;
    const glm::vec3 r1 = 0.5f * (p2 + p3);
    return std::max(depth_needed(p0, q1, q2, mid, tolerance, depth + 1, max_depth),
                    depth_needed(mid, r2, r1, p3, tolerance, depth + 1, max_depth));
}

// The canonical order of an edge (shared/geometry/bezier_patch.h), so that both patches
// of a shared edge run the same arithmetic on it.
void canonical(glm::vec3 (&e)[4]) {
    if (shader::tess_edge_reversed(e[0], e[1], e[2], e[3])) {
        std::swap(e[0], e[3]);
        std::swap(e[1], e[2]);
    }
}

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()};
    glm::vec3 hi{-std::numeric_limits<float>::max()};
    void add(glm::vec3 p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
};

// The world tolerance for points within `box`: pixels × a pixel's height at the box's
// nearest distance from the eye (the patch lies in its control points' convex hull).
float world_tolerance(const Tessellation& t, const Box& box, const Camera& camera,
                      const Film& film) {
    if (t.mode == TessellationMode::world) return t.tolerance;
    const glm::vec3 nearest = glm::clamp(camera.position, box.lo, box.hi);
    const float distance = glm::length(nearest - camera.position);
    const float pixel = distance * 2.0f / (camera.plane_distance * float(std::max(film.height, 1u)));
    return t.tolerance * pixel;
}

} // namespace

float world_tolerance(const Tessellation& t, glm::vec3 lo, glm::vec3 hi, const Camera& camera,
                      const Film& film) {
    Box box;
    box.add(lo);
    box.add(hi);
    return world_tolerance(t, box, camera, film);
}

// The foot of the perpendicular at t = AB·AC / |AB|² (the notes' formula).
float distance_to_chord(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    if (len2 <= 0.0f) return glm::length(c - a);
    const float t = glm::dot(ab, c - a) / len2;
    if (t < 0.0f) return glm::length(c - a);
    if (t > 1.0f) return glm::length(c - b);
    return glm::length(c - (a + t * ab));
}

bool bezier_flat(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, float tolerance) {
    return distance_to_chord(p0, p3, p1) <= tolerance && distance_to_chord(p0, p3, p2) <= tolerance;
}

uint32_t bezier_curve_segments(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3,
                               float tolerance, uint32_t max_segments) {
    max_segments = std::max(max_segments, 1u);
    uint32_t max_depth = 0;
    while ((1u << max_depth) < max_segments) ++max_depth;
    const uint32_t depth = depth_needed(p0, p1, p2, p3, tolerance, 0, max_depth);
    return std::min(1u << depth, max_segments);
}

void patch_control_points(const BezierPatchSet& set, size_t p, glm::vec3 cp[16]) {
    for (size_t i = 0; i < 16; ++i)
        cp[i] = set.control_points[16 * p + i];
}

TessellationPlan plan_tessellation(const BezierPatchSet& set, const Camera& camera,
                                   const Film& film, const std::string& source) {
    const Tessellation& t = set.tessellation;
    const bool fixed = t.mode == TessellationMode::segments;
    const uint32_t cap = fixed ? std::max(t.segments, 2u) : std::max(t.max_segments, 2u);
    TessellationPlan plan;
    plan.patches.resize(set.patch_count());
    for (size_t p = 0; p < set.patch_count(); ++p) {
        glm::vec3 cp[16];
        patch_control_points(set, p, cp);
        shader::GpuTessPatch& patch = plan.patches[p];
        patch = {};
        patch.control_offset = uint32_t(16 * p);
        Box box;
        for (const glm::vec3& c : cp)
            box.add(c);
        const float inside = fixed ? 0.0f : world_tolerance(t, box, camera, film);
        uint32_t mu = cap, mv = cap;
        if (!fixed) {
            mu = mv = 2;
            for (uint32_t r = 0; r < 4; ++r) {
                mu = std::max(mu, bezier_curve_segments(cp[4 * r], cp[4 * r + 1], cp[4 * r + 2],
                                                        cp[4 * r + 3], inside, cap));
                mv = std::max(mv, bezier_curve_segments(cp[r], cp[4 + r], cp[8 + r], cp[12 + r],
                                                        inside, cap));
            }
        }
        patch.segments_u = mu;
        patch.segments_v = mv;
        uint32_t edge_segments[4];
        for (uint32_t k = 0; k < 4; ++k) {
            glm::vec3 e[4];
            for (uint32_t m = 0; m < 4; ++m)
                e[m] = cp[shader::tess_edge_control_index(k, m)];
            const bool collapsed = e[0] == e[1] && e[1] == e[2] && e[2] == e[3];
            canonical(e);
            uint32_t segments = cap;
            if (collapsed) {
                segments = 1;
                patch.flags |= 1u << k;
            } else if (!fixed) {
                Box edge_box;
                for (const glm::vec3& c : e)
                    edge_box.add(c);
                segments = bezier_curve_segments(e[0], e[1], e[2], e[3],
                                                 world_tolerance(t, edge_box, camera, film), cap);
            }
            edge_segments[k] = segments;
        }
        patch.edge_segments0 = edge_segments[0];
        patch.edge_segments1 = edge_segments[1];
        patch.edge_segments2 = edge_segments[2];
        patch.edge_segments3 = edge_segments[3];
        plan.vertex_count += shader::tess_vertex_count(patch);
        plan.triangle_count += shader::tess_triangle_count(patch);
        plan.quad_count += shader::tess_quad_count(patch);
    }
    // Offsets, checked against 32-bit indices and the budget before any of it is made.
    const uint64_t bytes = plan.vertex_count * (sizeof(shader::GpuTessVertex) + 32) +
                           plan.triangle_count * 12 * 2;
    if (plan.vertex_count > std::numeric_limits<uint32_t>::max() / 2 ||
        plan.triangle_count > std::numeric_limits<uint32_t>::max() / 4)
        throw InputError(source + ": the tessellation of '" + set.name + "' would have " +
                         std::to_string(plan.triangle_count) +
                         " triangles, more than 32-bit indices allow; lower its segments");
    check_memory_budget(bytes, "the tessellation of '" + set.name + "' (" +
                                   std::to_string(plan.triangle_count) + " triangles)",
                        source);
    uint64_t vertices = 0, triangles = 0, quads = 0;
    for (shader::GpuTessPatch& patch : plan.patches) {
        patch.vertex_offset = uint32_t(vertices);
        patch.triangle_offset = uint32_t(triangles);
        patch.quad_offset = uint32_t(quads);
        vertices += shader::tess_vertex_count(patch);
        triangles += shader::tess_triangle_count(patch);
        quads += shader::tess_quad_count(patch);
    }
    return plan;
}

TriangleMesh tessellated_mesh(const std::string& name, uint32_t material,
                              const std::vector<shader::GpuTessVertex>& vertices,
                              std::vector<uint32_t> indices) {
    TriangleMesh mesh;
    mesh.name = name;
    mesh.material = material;
    mesh.positions.resize(vertices.size());
    mesh.normals.resize(vertices.size());
    mesh.uvs.resize(vertices.size());
    for (size_t i = 0; i < vertices.size(); ++i) {
        mesh.positions[i] = glm::vec3(vertices[i].position_u);
        mesh.normals[i] = glm::vec3(vertices[i].normal_v);
        mesh.uvs[i] = glm::vec2(vertices[i].position_u.w, vertices[i].normal_v.w);
    }
    mesh.indices = std::move(indices);
    return mesh;
}

TriangleMesh tessellate_on_cpu(const BezierPatchSet& set, const TessellationPlan& plan) {
    std::vector<shader::GpuTessVertex> vertices(plan.vertex_count);
    std::vector<uint32_t> indices(plan.triangle_count * 3);
    auto put = [&](uint32_t triangle, const shader::GpuTessPatch& patch, glm::uvec3 t) {
        for (int c = 0; c < 3; ++c)
            indices[3 * size_t(triangle) + c] = patch.vertex_offset + t[c];
    };
    tbb::parallel_for(size_t(0), plan.patches.size(), [&](size_t p) {
        const shader::GpuTessPatch& patch = plan.patches[p];
        glm::vec3 cp[16];
        patch_control_points(set, p, cp);
        const uint32_t n = shader::tess_vertex_count(patch);
        for (uint32_t v = 0; v < n; ++v)
            vertices[patch.vertex_offset + v] = shader::tess_vertex(patch, cp, v);
        const uint32_t quads = shader::tess_quad_count(patch);
        for (uint32_t q = 0; q < quads; ++q) {
            put(patch.triangle_offset + 2 * q, patch, shader::tess_quad_triangle(patch, q, false));
            put(patch.triangle_offset + 2 * q + 1, patch, shader::tess_quad_triangle(patch, q, true));
        }
        for (uint32_t k = 0; k < 4; ++k) {
            const uint32_t first = patch.triangle_offset + shader::tess_strip_first_triangle(patch, k);
            const uint32_t steps =
                shader::tess_edge_segments(patch, k) + shader::tess_edge_inner_segments(patch, k);
            for (uint32_t s = 0; s < steps; ++s) {
                bool degenerate = false;
                const glm::uvec3 t = shader::tess_strip_step(patch, k, s, degenerate);
                if (!degenerate) put(first + shader::tess_strip_slot(patch, k, s), patch, t);
            }
        }
    });
    return tessellated_mesh(set, vertices, std::move(indices));
}

} // namespace lantern
