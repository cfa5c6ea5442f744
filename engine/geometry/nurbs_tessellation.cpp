#include "geometry/nurbs_tessellation.h"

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

// The shared NURBS code's C++ context: its knots and control points from arrays.
struct NurbsContext {
    const float* knots;
    const glm::vec4* controls;
    float nurbs_knot(uint i) const { return knots[i]; }
    vec4 nurbs_control(uint i) const { return controls[i]; }
#include "shared/geometry/nurbs.h"
};

} // namespace
} // namespace shader

namespace {

using shader::NurbsContext;

std::vector<float> all_knots(const NurbsSurface& s) {
    std::vector<float> k = s.knots_u;
    k.insert(k.end(), s.knots_v.begin(), s.knots_v.end());
    return k;
}

shader::NurbsShape shape_of(const NurbsSurface& s) {
    shader::NurbsShape shape{};
    shape.count_u = s.count_u;
    shape.count_v = s.count_v;
    shape.degree_u = s.degree_u;
    shape.degree_v = s.degree_v;
    shape.knots_u = 0;
    shape.knots_v = uint32_t(s.knots_u.size());
    shape.control = 0;
    return shape;
}

// The distinct knots of the domain [t_p, t_n] in order: the span boundaries.
std::vector<float> breaks(const std::vector<float>& knots, uint32_t count, uint32_t degree) {
    std::vector<float> b;
    for (uint32_t i = degree; i <= count; ++i)
        if (b.empty() || knots[i] > b.back()) b.push_back(knots[i]);
    return b;
}

glm::vec3 euclidean(glm::vec4 c) { return glm::vec3(c) / c.w; }


bool clamped(const std::vector<float>& knots, uint32_t count, uint32_t degree) {
    for (uint32_t i = 0; i < degree; ++i)
        if (knots[i] != knots[degree] || knots[count + 1 + i] != knots[count]) return false;
    return true;
}

} // namespace

uint32_t nurbs_basis_at(const std::vector<float>& knots, uint32_t count, uint32_t degree,
                        float t, float basis[NURBS_MAX_ORDER], float derivative[NURBS_MAX_ORDER]) {
    NurbsContext ctx{knots.data(), nullptr};
    const uint32_t span = ctx.nurbs_span(count, degree, 0, t);
    ctx.nurbs_basis(span, t, degree, 0, basis, derivative);
    return span;
}

glm::vec3 nurbs_surface_point(const NurbsSurface& surface, float u, float v) {
    const std::vector<float> knots = all_knots(surface);
    NurbsContext ctx{knots.data(), surface.control_points.data()};
    glm::vec3 du, dv;
    return ctx.nurbs_point(shape_of(surface), u, v, du, dv);
}

NurbsPlan plan_nurbs(const NurbsSurface& s, const Camera& camera, const Film& film,
                     const std::string& source) {
    NurbsPlan plan;
    plan.knots = all_knots(s);
    plan.params.shape = shape_of(s);
    NurbsContext ctx{plan.knots.data(), s.control_points.data()};
    const shader::NurbsShape shape = plan.params.shape;

    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec4& c : s.control_points) {
        lo = glm::min(lo, euclidean(c));
        hi = glm::max(hi, euclidean(c));
    }
    const Tessellation& t = s.tessellation;
    float tolerance = t.tolerance;
    if (t.mode == TessellationMode::pixels) {
        const float distance = glm::length(glm::clamp(camera.position, lo, hi) - camera.position);
        tolerance *= distance * 2.0f / (camera.plane_distance * float(std::max(film.height, 1u)));
    }
    const bool fixed = t.mode == TessellationMode::segments;
    const uint32_t cap = fixed ? t.segments : t.max_segments;

    const std::vector<float> bu = breaks(s.knots_u, s.count_u, s.degree_u);
    const std::vector<float> bv = breaks(s.knots_v, s.count_v, s.degree_v);
    // The isoparametric lines the flatness test looks along: every break and span middle.
    auto lines = [](const std::vector<float>& b) {
        std::vector<float> l;
        for (size_t i = 0; i < b.size(); ++i) {
            l.push_back(b[i]);
            if (i + 1 < b.size()) l.push_back(0.5f * (b[i] + b[i + 1]));
        }
        return l;
    };
    const std::vector<float> lines_u = lines(bu), lines_v = lines(bv);
    glm::vec3 du, dv;
    auto point = [&](bool along_u, float a, float line) {
        return along_u ? ctx.nurbs_point(shape, a, line, du, dv) : ctx.nurbs_point(shape, line, a, du, dv);
    };
    auto flat = [&](bool along_u, float a, float b) {
        for (float line : along_u ? lines_v : lines_u) {
            const glm::vec3 pa = point(along_u, a, line), pb = point(along_u, b, line);
            for (float f : {0.25f, 0.5f, 0.75f})
                if (distance_to_chord(pa, pb, point(along_u, a + f * (b - a), line)) > tolerance)
                    return false;
        }
        return true;
    };
    // The grid parameters along one direction: each span in 2^d (or the fixed count) pieces.
    auto cut = [&](bool along_u, const std::vector<float>& b) {
        std::vector<float> grid{b.front()};
        for (size_t i = 0; i + 1 < b.size(); ++i) {
            uint32_t n = fixed ? cap : 1;
            while (!fixed && n < cap) {
                bool all = true;
                for (uint32_t k = 0; k < n && all; ++k)
                    all = flat(along_u, b[i] + (b[i + 1] - b[i]) * float(k) / float(n),
                               b[i] + (b[i + 1] - b[i]) * float(k + 1) / float(n));
                if (all) break;
                n = std::min(2 * n, cap);
            }
            for (uint32_t k = 1; k < n; ++k)
                grid.push_back(b[i] + (b[i + 1] - b[i]) * float(k) / float(n));
            grid.push_back(b[i + 1]);
        }
        return grid;
    };
    std::vector<float> gu = cut(true, bu), gv = cut(false, bv);
    plan.params.grid_u = uint32_t(gu.size());
    plan.params.grid_v = uint32_t(gv.size());
    plan.grid = gu;
    plan.grid.insert(plan.grid.end(), gv.begin(), gv.end());
    plan.vertex_count = uint64_t(gu.size()) * gv.size();
    plan.quad_count = uint64_t(gu.size() - 1) * (gv.size() - 1);
    if (plan.vertex_count > std::numeric_limits<uint32_t>::max() / 2 ||
        plan.quad_count > std::numeric_limits<uint32_t>::max() / 8)
        throw InputError(source + ": the tessellation of '" + s.name +
                         "' would need more than 32-bit indices; lower its segments");
    check_memory_budget(plan.vertex_count * 64 + plan.quad_count * 2 * 12 * 2,
                        "the tessellation of '" + s.name + "' (" +
                            std::to_string(2 * plan.quad_count) + " triangles)",
                        source);

    // Seams and poles, for the welding: within a millionth of the surface's size.
    const float eps = 1e-6f * glm::length(hi - lo);
    auto same = [&](glm::vec4 a, glm::vec4 b) { return glm::length(euclidean(a) - euclidean(b)) <= eps; };
    auto at = [&](uint32_t i, uint32_t j) { return s.control_points[size_t(j) * s.count_u + i]; };
    const bool clamped_u = clamped(s.knots_u, s.count_u, s.degree_u);
    const bool clamped_v = clamped(s.knots_v, s.count_v, s.degree_v);
    bool closed_u = clamped_u, closed_v = clamped_v;
    for (uint32_t j = 0; j < s.count_v; ++j)
        closed_u = closed_u && same(at(0, j), at(s.count_u - 1, j));
    for (uint32_t i = 0; i < s.count_u; ++i)
        closed_v = closed_v && same(at(i, 0), at(i, s.count_v - 1));
    auto pole = [&](bool column, uint32_t index) {
        const uint32_t n = column ? s.count_v : s.count_u;
        for (uint32_t k = 1; k < n; ++k)
            if (!(column ? same(at(index, k), at(index, 0)) : same(at(k, index), at(0, index))))
                return false;
        return true;
    };
    uint32_t flags = 0;
    if (closed_u) flags |= NURBS_CLOSED_U;
    if (closed_v) flags |= NURBS_CLOSED_V;
    if (clamped_u && pole(true, 0)) flags |= NURBS_POLE_U0;
    if (clamped_u && pole(true, s.count_u - 1)) flags |= NURBS_POLE_U1;
    if (clamped_v && pole(false, 0)) flags |= NURBS_POLE_V0;
    if (clamped_v && pole(false, s.count_v - 1)) flags |= NURBS_POLE_V1;
    plan.params.flags = flags;
    return plan;
}

TriangleMesh nurbs_mesh(const NurbsSurface& surface,
                        const std::vector<shader::GpuTessVertex>& vertices,
                        const std::vector<uint32_t>& indices) {
    std::vector<uint32_t> kept;
    kept.reserve(indices.size());
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
        if (a == b || b == c || a == c) continue; // welded at a seam or pole
        kept.insert(kept.end(), {a, b, c});
    }
    return tessellated_mesh(surface.name, surface.material, vertices, std::move(kept));
}

TriangleMesh tessellate_nurbs_on_cpu(const NurbsSurface& surface, const NurbsPlan& plan) {
    NurbsContext ctx{plan.knots.data(), surface.control_points.data()};
    const shader::NurbsTessParams& p = plan.params;
    std::vector<shader::GpuTessVertex> vertices(plan.vertex_count);
    std::vector<uint32_t> indices(plan.quad_count * 6);
    tbb::parallel_for(uint32_t(0), p.grid_v, [&](uint32_t j) {
        for (uint32_t i = 0; i < p.grid_u; ++i)
            vertices[size_t(j) * p.grid_u + i] =
                ctx.nurbs_vertex(p.shape, plan.grid[i], plan.grid[p.grid_u + j]);
    });
    for (uint32_t q = 0; q < plan.quad_count; ++q)
        for (uint32_t k = 0; k < 2; ++k) {
            const glm::uvec3 t = shader::nurbs_quad_triangle(p, q, k == 1);
            for (int c = 0; c < 3; ++c)
                indices[6 * size_t(q) + 3 * k + c] = t[c];
        }
    return nurbs_mesh(surface, vertices, indices);
}

} // namespace lantern
