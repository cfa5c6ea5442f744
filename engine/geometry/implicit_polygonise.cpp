#include "geometry/implicit_polygonise.h"

#include "geometry/bezier_tessellation.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "sdf/evaluate.h"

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

// The same code over an SDF tree's field (the sdf evaluator): hot inside, F = -d and T = 0,
// so the surface is d = 0 and the outward normal is d's gradient (central differences, a
// tenth of a cell apart). A cell may hold surface unless |d| at its centre exceeds its
// half-diagonal times the tree's Lipschitz bound.
struct SdfFieldContext {
    const SdfObject* object;
    float step; // of the central differences
#define IMPLICIT_CONTEXT_FIELD 1
    float implicit_field(ImplicitShape, vec3 p) const { return -sdf::field(*object, p); }
    vec3 implicit_gradient(ImplicitShape s, vec3 p) const {
        const float h = step;
        return vec3(implicit_field(s, p + vec3(h, 0, 0)) - implicit_field(s, p - vec3(h, 0, 0)),
                    implicit_field(s, p + vec3(0, h, 0)) - implicit_field(s, p - vec3(0, h, 0)),
                    implicit_field(s, p + vec3(0, 0, h)) - implicit_field(s, p - vec3(0, 0, h))) /
               (2.0f * h);
    }
    bool implicit_box_may_cross(ImplicitShape, vec3 lo, vec3 hi) const {
        const float d = sdf::field(*object, 0.5f * (lo + hi));
        return std::abs(d) <= object->lipschitz * 0.5f * glm::length(hi - lo);
    }
#include "shared/geometry/implicit.h"
#undef IMPLICIT_CONTEXT_FIELD
};

} // namespace
} // namespace shader

using shader::ImplicitContext;
using shader::SdfFieldContext;

namespace {

// The cube of 2^depth cells of cell_size around the box [lo, hi].
shader::ImplicitShape cube_around(glm::vec3 lo, glm::vec3 hi, uint32_t resolution,
                                  uint32_t& depth) {
    shader::ImplicitShape shape{};
    const glm::vec3 extent = hi - lo;
    const float side = std::max({extent.x, extent.y, extent.z}) * 1.01f;
    const glm::vec3 centre = 0.5f * (lo + hi);
    shape.origin = glm::vec4(centre - glm::vec3(0.5f * side), 0.0f);
    shape.cell_size = side / float(resolution);
    depth = 0;
    while ((1u << depth) < resolution) ++depth;
    return shape;
}

// The notes' octree and the leaves' triangles over a context's field (the shared code's):
// three vertices per triangle, the leaves in sort_cells' order.
template <class Context>
std::vector<shader::GpuTessVertex> polygonise_field(Context& ctx, const shader::ImplicitShape& s,
                                                    uint32_t depth, const std::string& name,
                                                    const std::string& source) {
    std::vector<glm::uvec4> cells{glm::uvec4(0u)};
    if (!ctx.implicit_box_may_cross(s, glm::vec3(s.origin),
                                    glm::vec3(s.origin) + glm::vec3(s.cell_size * float(1u << depth))))
        cells.clear();
    for (uint32_t level = 1; level <= depth && !cells.empty(); ++level) {
        const uint32_t span = 1u << (depth - level);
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
                            "the octree of '" + name + "' (" + std::to_string(kept) + " cells)", source);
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
                        "the polygonisation of '" + name + "' (" + std::to_string(triangles) +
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
    return vertices;
}

} // namespace

ImplicitPlan plan_implicit(const ImplicitSurface& s) {
    ImplicitPlan plan;
    for (const ImplicitBall& b : s.balls) {
        plan.balls.push_back(glm::vec4(b.center, b.strength));
        plan.radii.push_back(b.radius);
    }
    glm::vec3 lo, hi;
    implicit_bounds(s, lo, hi);
    plan.shape = cube_around(lo, hi, s.resolution, plan.depth);
    plan.shape.threshold = s.threshold;
    plan.shape.field = s.field;
    plan.shape.ball_count = uint32_t(s.balls.size());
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
    return implicit_mesh(surface, polygonise_field(ctx, plan.shape, plan.depth, surface.name, source));
}

TriangleMesh polygonise_sdf_on_cpu(const SdfObject& object, uint32_t resolution,
                                   const std::string& source) {
    uint32_t depth = 0;
    shader::ImplicitShape shape = cube_around(object.bounds_min, object.bounds_max, resolution, depth);
    shape.threshold = 0.0f;
    SdfFieldContext ctx{&object, 0.1f * shape.cell_size};
    std::vector<shader::GpuTessVertex> vertices = polygonise_field(ctx, shape, depth, object.name, source);
    std::vector<uint32_t> indices(vertices.size());
    for (size_t i = 0; i < vertices.size(); ++i) indices[i] = uint32_t(i);
    TriangleMesh mesh = tessellated_mesh(object.name, 0, vertices, std::move(indices));
    mesh.uvs.clear();
    // Each triangle takes the material of the tree's node nearest its centre.
    mesh.triangle_materials.resize(vertices.size() / 3);
    tbb::parallel_for(size_t(0), mesh.triangle_materials.size(), [&](size_t t) {
        const glm::vec3 c = (glm::vec3(vertices[3 * t].position_u) + glm::vec3(vertices[3 * t + 1].position_u) +
                             glm::vec3(vertices[3 * t + 2].position_u)) / 3.0f;
        uint32_t material = 0;
        sdf::field(object, c, &material);
        mesh.triangle_materials[t] = material;
    });
    return mesh;
}

} // namespace lantern
