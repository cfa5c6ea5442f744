// NURBS surfaces (shared/geometry/nurbs.h, geometry/nurbs_tessellation.h) in C++: the
// basis against the notes' worked example (knots 0..5, k = 3) and the partition of unity
// with its derivative, the exact rational circle (a cylinder's points at radius 1, a torus's
// at its tube radius from the ring), and tessellations that weld their seams and poles into
// closed surfaces of the right genus: a torus (χ = 0, genus 1), a sphere of revolution
// (χ = 2), and the demo's open vase (one boundary loop).
#include "support.h"

#include "geometry/mesh_analysis.h"
#include "geometry/nurbs_tessellation.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <random>

using namespace lantern;

namespace {

const float kS = float(std::sqrt(0.5));
const glm::vec3 kCircle[9] = {{1, 0, 1}, {1, 1, kS}, {0, 1, 1}, {-1, 1, kS}, {-1, 0, 1},
                              {-1, -1, kS}, {0, -1, 1}, {1, -1, kS}, {1, 0, 1}};
const std::vector<float> kCircleKnots = {0, 0, 0, 0.25f, 0.25f, 0.5f, 0.5f, 0.75f, 0.75f, 1, 1, 1};

// A surface of revolution about y: profile points (r, y, weight) along v, the exact circle
// along u.
NurbsSurface revolve(const std::vector<glm::vec3>& profile, uint32_t degree_v,
                     std::vector<float> knots_v) {
    NurbsSurface s;
    s.name = "revolved";
    s.degree_u = 2;
    s.degree_v = degree_v;
    s.count_u = 9;
    s.count_v = uint32_t(profile.size());
    s.knots_u = kCircleKnots;
    s.knots_v = std::move(knots_v);
    for (const glm::vec3& p : profile)
        for (const glm::vec3& c : kCircle) {
            const float w = p.z * c.z;
            s.control_points.push_back(glm::vec4(w * glm::vec3(p.x * c.x, p.y, p.x * c.y), w));
        }
    return s;
}

NurbsSurface torus(float big, float small) {
    std::vector<glm::vec3> tube;
    for (const glm::vec3& c : kCircle)
        tube.push_back({big + small * c.x, small * c.y, c.z});
    return revolve(tube, 2, kCircleKnots);
}

} // namespace

TEST_CASE("nurbs: the basis is the notes' worked example", "[nurbs]") {
    // Knots {0, 1, 2, 3, 4, 5}, k = 3 (degree 2), three control points: the domain is
    // [t_2, t_3] = [2, 3], where the notes give N_1,3 = (3 - t)²/2, N_2,3 = -t² + 5t - 11/2
    // and N_3,3 = (t - 2)²/2 (1-based, as the notes number them).
    const std::vector<float> knots = {0, 1, 2, 3, 4, 5};
    for (float t : {2.0f, 2.1f, 2.5f, 2.77f, 2.999f}) {
        float n[NURBS_MAX_ORDER], d[NURBS_MAX_ORDER];
        const uint32_t span = nurbs_basis_at(knots, 3, 2, t, n, d);
        CHECK(span == 2);
        CHECK(n[0] == Approx((3 - t) * (3 - t) / 2).margin(1e-6));
        CHECK(n[1] == Approx(-t * t + 5 * t - 5.5f).margin(1e-6));
        CHECK(n[2] == Approx((t - 2) * (t - 2) / 2).margin(1e-6));
        CHECK(d[0] == Approx(-(3 - t)).margin(1e-5));
        CHECK(d[1] == Approx(-2 * t + 5).margin(1e-5));
        CHECK(d[2] == Approx(t - 2).margin(1e-5));
    }
}

TEST_CASE("nurbs: the basis sums to one and its derivative to zero", "[nurbs]") {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (uint32_t degree = 1; degree <= kMaxNurbsDegree; ++degree) {
        const uint32_t count = degree + 1 + rng() % 5;
        std::vector<float> knots;
        for (uint32_t i = 0; i < count + degree + 1; ++i) knots.push_back(unit(rng));
        std::sort(knots.begin(), knots.end());
        knots[degree + 1] = knots[degree + 2]; // a repeated interior knot
        for (int k = 0; k < 50; ++k) {
            const float t = knots[degree] + unit(rng) * (knots[count] - knots[degree]);
            float n[NURBS_MAX_ORDER], d[NURBS_MAX_ORDER];
            nurbs_basis_at(knots, count, degree, t, n, d);
            double sum = 0, dsum = 0, scale = 0;
            for (uint32_t r = 0; r <= degree; ++r) {
                CHECK(n[r] >= -1e-6f);
                sum += n[r];
                dsum += d[r];
                scale += std::abs(d[r]);
            }
            INFO("degree " << degree << ", t " << t);
            CHECK(sum == Approx(1.0).margin(1e-5));
            CHECK(std::abs(dsum) <= 1e-4 * std::max(scale, 1.0));
        }
    }
}

TEST_CASE("nurbs: the rational circle is exact", "[nurbs]") {
    // A cylinder: the circle along u, a straight line along v.
    NurbsSurface cylinder = revolve({{1, 0, 1}, {1, 2, 1}}, 1, {0, 0, 1, 1});
    const NurbsSurface ring = torus(2.0f, 0.5f);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    double worst_cylinder = 0, worst_torus = 0;
    for (int k = 0; k < 2000; ++k) {
        const float u = unit(rng), v = unit(rng);
        const glm::vec3 p = nurbs_surface_point(cylinder, u, v);
        worst_cylinder = std::max(worst_cylinder, std::abs(double(glm::length(glm::vec2(p.x, p.z))) - 1.0));
        CHECK(p.y == Approx(2.0f * v).margin(1e-6));
        const glm::vec3 q = nurbs_surface_point(ring, u, v);
        const double from_axis = glm::length(glm::dvec2(q.x, q.z)) - 2.0;
        worst_torus = std::max(worst_torus, std::abs(std::hypot(from_axis, double(q.y)) - 0.5));
    }
    // Float rounding only (a polynomial circle would be off by 3e-4 at best).
    CHECK(worst_cylinder < 5e-7);
    CHECK(worst_torus < 1e-6);
}

TEST_CASE("nurbs: tessellations weld seams and poles into closed surfaces", "[nurbs]") {
    // A sphere of revolution: a semicircle profile from pole to pole (the exact circle's
    // first five points, turned to run from -y to +y).
    const std::vector<glm::vec3> semicircle = {{0, -1, 1}, {1, -1, kS}, {1, 0, 1}, {1, 1, kS}, {0, 1, 1}};
    NurbsSurface sphere = revolve(semicircle, 2, {0, 0, 0, 0.5f, 0.5f, 1, 1, 1});
    NurbsSurface ring = torus(1.0f, 0.3f);
    for (NurbsSurface* s : {&sphere, &ring})
        for (float tolerance : {0.05f, 0.005f}) {
            s->tessellation.mode = TessellationMode::world;
            s->tessellation.tolerance = tolerance;
            const NurbsPlan plan = plan_nurbs(*s, Camera{}, Film{}, "test");
            const TriangleMesh mesh = tessellate_nurbs_on_cpu(*s, plan);
            const bool is_sphere = s == &sphere;
            INFO((is_sphere ? "sphere" : "torus") << " at " << tolerance << ": "
                                                  << mesh.triangle_count() << " triangles");
            CHECK((plan.params.flags & NURBS_CLOSED_U) != 0);
            CHECK((plan.params.flags & (NURBS_POLE_V0 | NURBS_POLE_V1)) ==
                  (is_sphere ? (NURBS_POLE_V0 | NURBS_POLE_V1) : 0u));
            const MeshAnalysis a = analyse_mesh(mesh.positions, mesh.indices);
            CHECK(a.boundary_edges == 0);
            CHECK(a.nonmanifold_edges == 0);
            CHECK(a.degenerate_faces == 0);
            CHECK(a.oriented);
            CHECK(a.euler == (is_sphere ? 2 : 0));
            CHECK(a.genus == (is_sphere ? 0 : 1));
            // The tessellation's vertices lie on the surface (exactly: it is evaluated), and
            // its faces within the tolerance of it: the sphere's triangle centres are at
            // most `tolerance` inside the unit sphere.
            if (is_sphere) {
                double deepest = 0;
                for (size_t t = 0; t < mesh.triangle_count(); ++t) {
                    const glm::vec3 c = (mesh.positions[mesh.indices[3 * t]] +
                                         mesh.positions[mesh.indices[3 * t + 1]] +
                                         mesh.positions[mesh.indices[3 * t + 2]]) / 3.0f;
                    deepest = std::max(deepest, 1.0 - double(glm::length(c)));
                }
                CHECK(deepest <= tolerance);
                CHECK(deepest > tolerance / 16); // and not far finer than asked
            }
        }
}

TEST_CASE("nurbs: the demo's vase is a disc, its torus a torus", "[nurbs]") {
    const Scene scene = load_scene_file(test::source_path("scenes/geometry/nurbs-vase.json"));
    REQUIRE(scene.nurbs_surfaces.size() == 2);
    for (const NurbsSurface& s : scene.nurbs_surfaces) {
        const TriangleMesh mesh =
            tessellate_nurbs_on_cpu(s, plan_nurbs(s, scene.camera, scene.film, scene.source));
        const MeshAnalysis a = analyse_mesh(mesh.positions, mesh.indices);
        INFO(s.name);
        CHECK(a.manifold);
        CHECK(a.oriented);
        CHECK(a.degenerate_faces == 0);
        if (s.name == "vase") {
            CHECK(a.boundary_loops == 1); // the rim; the bottom's pole is welded
            CHECK(a.euler == 1);
        } else {
            CHECK(a.boundary_edges == 0);
            CHECK(a.genus == 1);
        }
    }
}
