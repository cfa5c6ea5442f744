#include "geometry/implicit_polygonise.h"

#include "geometry/bezier_tessellation.h"

#include "core/error.h"
#include "core/memory_budget.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lantern {

namespace shader {
namespace {

// The shared implicit code's C++ context: the balls from arrays.
struct ImplicitContext {
    const glm::vec4* balls;
    const float* radii;
    vec4 implicit_ball(uint i) const { return balls[i]; }
    float implicit_radius(uint i) const { return radii[i]; }
#include "shared/geometry/implicit.h"
};

} // namespace
} // namespace shader

using shader::ImplicitContext;

ImplicitPlan plan_implicit(const ImplicitSurface& s) {
    ImplicitPlan plan;
    for (const ImplicitBall& b : s.balls) {
        plan.balls.push_back(glm::vec4(b.center, b.strength));
        plan.radii.push_back(b.radius);
    }
    glm::vec3 lo, hi;
    implicit_bounds(s, lo, hi);
    const glm::vec3 extent = hi - lo;
    const float side = std::max({extent.x, extent.y, extent.z}) * 1.01f;
    const glm::vec3 centre = 0.5f * (lo + hi);
    plan.shape.origin = glm::vec4(centre - glm::vec3(0.5f * side), 0.0f);
    plan.shape.cell_size = side / float(s.resolution);
    plan.shape.threshold = s.threshold;
    plan.shape.field = s.field;
    plan.shape.ball_count = uint32_t(s.balls.size());
    while ((1u << plan.depth) < s.resolution) ++plan.depth;
    return plan;
}

float implicit_field_at(const ImplicitPlan& plan, glm::vec3 p) {
    ImplicitContext ctx{plan.balls.data(), plan.radii.data()};
    return ctx.implicit_field(plan.shape, p);
}

std::vector<glm::uvec4> sort_cells(std::vector<glm::uvec4> cells) {
    std::sort(cells.begin(), cells.end(), [](const glm::uvec4& a, const glm::uvec4& b) {
        if (a.z != b.z) return a.z < b.z;
        if (a.y != b.y) return a.y < b.y;
        return a.x < b.x;
    });
    return cells;
}

TriangleMesh implicit_mesh(const ImplicitSurface& surface, std::vector<shader::GpuTessVertex> vertices) {
    std::vector<uint32_t> indices(vertices.size());
    for (size_t i = 0; i < vertices.size(); ++i) indices[i] = uint32_t(i);
    TriangleMesh mesh = tessellated_mesh(surface.name, surface.material, vertices, std::move(indices));
    mesh.uvs.clear(); // an implicit surface has no (u, v)
    return mesh;
}

TriangleMesh polygonise_on_cpu(const ImplicitSurface& surface, const ImplicitPlan& plan,
                               const std::string& source) {
    ImplicitContext ctx{plan.balls.data(), plan.radii.data()};
    const shader::ImplicitShape& s = plan.shape;
    std::vector<glm::uvec4> cells{glm::uvec4(0u)};
    if (!ctx.implicit_box_may_cross(s, glm::vec3(s.origin),
                                    glm::vec3(s.origin) + glm::vec3(s.cell_size * float(1u << plan.depth))))
        cells.clear();
    for (uint32_t level = 1; level <= plan.depth && !cells.empty(); ++level) {
        const uint32_t span = 1u << (plan.depth - level);
        const float size = s.cell_size * float(span);
        std::vector<uint8_t> keep(cells.size() * 8, 0);
        tbb::parallel_for(size_t(0), cells.size(), [&](size_t c) {
            for (uint32_t k = 0; k < 8; ++k) {
                const glm::uvec3 child = 2u * glm::uvec3(cells[c]) + glm::uvec3(k & 1u, (k >> 1) & 1u, (k >> 2) & 1u);
                const glm::vec3 lo = glm::vec3(s.origin) + glm::vec3(child) * size;
                keep[8 * c + k] = ctx.implicit_box_may_cross(s, lo, lo + glm::vec3(size));
            }
        });
        size_t kept = 0;
        for (uint8_t k : keep) kept += k;
        check_memory_budget(kept * sizeof(glm::uvec4) * 2,
                            "the octree of '" + surface.name + "' (" + std::to_string(kept) + " cells)", source);
        std::vector<glm::uvec4> next;
        next.reserve(kept);
        for (size_t c = 0; c < cells.size(); ++c)
            for (uint32_t k = 0; k < 8; ++k)
                if (keep[8 * c + k])
                    next.push_back(glm::uvec4(2u * glm::uvec3(cells[c]) + glm::uvec3(k & 1u, (k >> 1) & 1u, (k >> 2) & 1u), 0u));
        cells = std::move(next);
    }
    cells = sort_cells(std::move(cells));
    std::vector<uint32_t> first(cells.size() + 1, 0);
    tbb::parallel_for(size_t(0), cells.size(), [&](size_t c) {
        float values[8];
        const glm::ivec3 cell(cells[c]);
        for (uint32_t k = 0; k < 8; ++k)
            values[k] = ctx.implicit_field(s, ctx.implicit_grid_point(s, ctx.implicit_corner(cell, k)));
        first[c + 1] = ctx.implicit_cell_triangle_count(values, s.threshold);
    });
    for (size_t c = 0; c < cells.size(); ++c) first[c + 1] += first[c];
    const uint64_t triangles = first.back();
    check_memory_budget(triangles * 3 * (sizeof(shader::GpuTessVertex) + 28),
                        "the polygonisation of '" + surface.name + "' (" + std::to_string(triangles) +
                            " triangles)", source);
    std::vector<shader::GpuTessVertex> vertices(triangles * 3);
    tbb::parallel_for(size_t(0), cells.size(), [&](size_t c) {
        float values[8];
        const glm::ivec3 cell(cells[c]);
        for (uint32_t k = 0; k < 8; ++k)
            values[k] = ctx.implicit_field(s, ctx.implicit_grid_point(s, ctx.implicit_corner(cell, k)));
        for (uint32_t t = 0; t < first[c + 1] - first[c]; ++t) {
            glm::vec3 p0, p1, p2;
            ctx.implicit_cell_triangle(s, cell, values, t, p0, p1, p2);
            const size_t at = 3 * (size_t(first[c]) + t);
            vertices[at] = ctx.implicit_vertex(s, p0);
            vertices[at + 1] = ctx.implicit_vertex(s, p1);
            vertices[at + 2] = ctx.implicit_vertex(s, p2);
        }
    });
    return implicit_mesh(surface, std::move(vertices));
}

} // namespace lantern
