// Bezier patch tessellation (shared/geometry/bezier_patch.h, geometry/bezier_tessellation.h)
// in C++: the patch against the notes' Bernstein double sum evaluated independently in
// double precision, the notes' flatness test against the curve it bounds, a closed patch
// model cut adaptively (neighbours with different segment counts) that must come out
// watertight and consistently oriented (every edge in two triangles, once each way, χ = 2),
// and the Utah teapot's 32 patches (the counts the plan promises, no zero-area triangle).
#include "patch_models.h"
#include "support.h"

#include "geometry/bezier_tessellation.h"
#include "geometry/mesh_analysis.h"
#include "scene/bpt_file.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <random>

using namespace lantern;

namespace {

double binomial3(int i) { return i == 0 || i == 3 ? 1.0 : 3.0; }

// The notes' P(s, t) = Σ_i Σ_j b_i(s) b_j(t) P_ij with b_{i,3}(t) = C(3, i) t^i (1-t)^(3-i).
glm::dvec3 bernstein_sum(const glm::vec3 cp[16], double u, double v) {
    glm::dvec3 p(0.0);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const double bu = binomial3(i) * std::pow(u, i) * std::pow(1.0 - u, 3 - i);
            const double bv = binomial3(j) * std::pow(v, j) * std::pow(1.0 - v, 3 - j);
            p += bu * bv * glm::dvec3(cp[4 * j + i]);
        }
    return p;
}

double max_distance_to_polyline(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3,
                                uint32_t segments) {
    double worst = 0.0;
    for (uint32_t k = 0; k < segments; ++k) {
        const float t0 = float(k) / float(segments), t1 = float(k + 1) / float(segments);
        const glm::dvec3 a = shader::bezier_point(p0, p1, p2, p3, t0);
        const glm::dvec3 b = shader::bezier_point(p0, p1, p2, p3, t1);
        for (int s = 1; s < 32; ++s) {
            const double t = t0 + (t1 - t0) * s / 32.0;
            const glm::dvec3 c = shader::bezier_point(p0, p1, p2, p3, float(t));
            const double along = glm::clamp(glm::dot(c - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
            worst = std::max(worst, glm::length(c - (a + along * (b - a))));
        }
    }
    return worst;
}

} // namespace

TEST_CASE("bezier patches: the shared evaluation is the notes' Bernstein double sum", "[patch]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coord(-2.0f, 2.0f), unit(0.0f, 1.0f);
    for (int trial = 0; trial < 50; ++trial) {
        glm::vec3 cp[16];
        for (glm::vec3& c : cp)
            c = {coord(rng), coord(rng), coord(rng)};
        for (int k = 0; k < 20; ++k) {
            const float u = unit(rng), v = unit(rng);
            glm::vec3 du, dv;
            const glm::vec3 p = shader::patch_point(cp, u, v, du, dv);
            const glm::dvec3 expected = bernstein_sum(cp, u, v);
            CHECK(glm::length(glm::dvec3(p) - expected) < 2e-6);
            // The derivatives against central differences of the double sum.
            const double h = 1e-5;
            const glm::dvec3 du_expected =
                (bernstein_sum(cp, u + h, v) - bernstein_sum(cp, u - h, v)) / (2.0 * h);
            const glm::dvec3 dv_expected =
                (bernstein_sum(cp, u, v + h) - bernstein_sum(cp, u, v - h)) / (2.0 * h);
            CHECK(glm::length(glm::dvec3(du) - du_expected) < 2e-4);
            CHECK(glm::length(glm::dvec3(dv) - dv_expected) < 2e-4);
        }
        // The corners are the corner control points exactly (what shared edges rely on).
        glm::vec3 du, dv;
        CHECK(shader::patch_point(cp, 0.0f, 0.0f, du, dv) == cp[0]);
        CHECK(shader::patch_point(cp, 1.0f, 1.0f, du, dv) == cp[15]);
        CHECK(shader::bezier_point(cp[0], cp[1], cp[2], cp[3], 1.0f) == cp[3]);
    }
}

TEST_CASE("bezier patches: the notes' flatness test bounds the polyline's distance from the curve",
          "[patch]") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> coord(-1.0f, 1.0f);
    for (int trial = 0; trial < 200; ++trial) {
        glm::vec3 p[4];
        for (glm::vec3& c : p)
            c = {coord(rng), coord(rng), coord(rng)};
        for (float tolerance : {0.1f, 0.01f, 0.001f}) {
            const uint32_t n = bezier_curve_segments(p[0], p[1], p[2], p[3], tolerance, 1024);
            INFO("tolerance " << tolerance << ", " << n << " segments");
            CHECK((n & (n - 1)) == 0); // a power of two: the depth of the notes' halving
            CHECK(max_distance_to_polyline(p[0], p[1], p[2], p[3], n) <= tolerance * 1.0001);
            // And not much finer than needed: half as many segments leave a piece not flat.
            if (n > 1) {
                bool all_flat = true;
                for (uint32_t k = 0; k < n / 2; ++k) {
                    // The piece [k, k+1] / (n / 2) by its control points (blossoming via the
                    // curve and its tangents at the piece's ends).
                    const float t0 = 2.0f * k / n, t1 = 2.0f * (k + 1) / n, h = (t1 - t0) / 3.0f;
                    const glm::vec3 a = shader::bezier_point(p[0], p[1], p[2], p[3], t0);
                    const glm::vec3 d = shader::bezier_point(p[0], p[1], p[2], p[3], t1);
                    const glm::vec3 b = a + h * shader::bezier_tangent(p[0], p[1], p[2], p[3], t0);
                    const glm::vec3 c = d - h * shader::bezier_tangent(p[0], p[1], p[2], p[3], t1);
                    all_flat = all_flat && bezier_flat(a, b, c, d, tolerance * 0.999f);
                }
                CHECK_FALSE(all_flat);
            }
        }
    }
    // A straight cubic is flat at once: one segment.
    CHECK(bezier_curve_segments({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, 1e-6f, 64) == 1);
}

TEST_CASE("bezier patches: a closed model cut adaptively is watertight and oriented", "[patch]") {
    for (glm::vec3 scale : {glm::vec3(1.0f), glm::vec3(3.0f, 1.0f, 0.5f)}) {
        for (float tolerance : {0.05f, 0.01f, 0.002f}) {
            BezierPatchSet set = test::rounded_box(scale);
            set.tessellation.mode = TessellationMode::world;
            set.tessellation.tolerance = tolerance;
            set.tessellation.max_segments = 64;
            const TessellationPlan plan = plan_tessellation(set, Camera{}, Film{}, "test");
            // The stretched box's faces disagree on their inside counts, so the strips join
            // grids to edges cut differently: what the test is about.
            bool mixed = false;
            for (const shader::GpuTessPatch& p : plan.patches)
                mixed = mixed || p.edge_segments0 != p.segments_u || p.edge_segments1 != p.segments_v;
            if (scale.x != scale.z) CHECK(mixed);
            const TriangleMesh mesh = tessellate_on_cpu(set, plan);
            INFO("scale " << scale.x << ", tolerance " << tolerance << ": " << mesh.triangle_count()
                          << " triangles");
            REQUIRE(mesh.triangle_count() == plan.triangle_count);
            REQUIRE(mesh.positions.size() == plan.vertex_count);
            const MeshAnalysis a = analyse_mesh(mesh.positions, mesh.indices);
            CHECK(a.boundary_edges == 0);
            CHECK(a.nonmanifold_edges == 0);
            CHECK(a.degenerate_faces == 0);
            CHECK(a.manifold);
            CHECK(a.oriented);
            CHECK(a.euler == 2);
            CHECK(a.genus == 0);
            // Outward: the enclosed volume is positive by the winding, and the analytic
            // normals agree with the triangles' own.
            double signed_volume = 0.0;
            size_t against = 0;
            for (size_t t = 0; t < mesh.triangle_count(); ++t) {
                const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1],
                               i2 = mesh.indices[3 * t + 2];
                const glm::dvec3 p0 = mesh.positions[i0], p1 = mesh.positions[i1],
                                 p2 = mesh.positions[i2];
                signed_volume += glm::dot(p0, glm::cross(p1, p2)) / 6.0;
                const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
                const glm::dvec3 shading = glm::dvec3(mesh.normals[i0] + mesh.normals[i1] + mesh.normals[i2]);
                if (glm::dot(n, shading) <= 0.0) ++against;
            }
            CHECK(signed_volume > 0.0);
            CHECK(against == 0);
        }
    }
}

TEST_CASE("bezier patches: the Utah teapot's 32 patches tessellate as planned", "[patch]") {
    BezierPatchSet set;
    set.name = "teapot";
    set.control_points = read_bpt_file(test::source_path("scenes/geometry/teapot.bpt"));
    REQUIRE(set.patch_count() == 32);
    for (uint32_t segments : {2u, 7u, 16u}) {
        set.tessellation.mode = TessellationMode::segments;
        set.tessellation.segments = segments;
        const TessellationPlan plan = plan_tessellation(set, Camera{}, Film{}, "test");
        const TriangleMesh mesh = tessellate_on_cpu(set, plan);
        // Every patch n × n: 2 (n-2)² + 4 (2n - 2) triangles; a collapsed edge (the
        // lid's 4 patches and the bottom's 4 meet at a point: 8 of them) has one segment and no
        // zero-area triangle: n fewer.
        const uint64_t n = segments;
        CHECK(plan.triangle_count == 32 * (2 * (n - 2) * (n - 2) + 4 * (2 * n - 2)) - 8 * n);
        REQUIRE(mesh.triangle_count() == plan.triangle_count);
        const MeshAnalysis a = analyse_mesh(mesh.positions, mesh.indices);
        CHECK(a.degenerate_faces == 0);
        CHECK(a.nonmanifold_edges == 0);
        // The teapot is open (the lid sits in the rim's opening, the handle and spout end on
        // the body without sharing its edges): its boundaries are those loops, whatever the
        // segment count.
        CHECK(a.boundary_loops > 0);
    }
}
