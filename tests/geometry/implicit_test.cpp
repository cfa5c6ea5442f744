// Implicit surfaces (shared/geometry/implicit.h, geometry/implicit_polygonise.h) in C++:
// the notes' three fields and their gradients against the formulas, one metaball's
// polygonised surface against the sphere the field's formula puts it on (radius and volume),
// watertight and oriented, two balls merging into one surface or parting into two, and a
// ring of soft objects making a torus (genus 1).
#include "support.h"

#include "geometry/implicit_polygonise.h"
#include "geometry/mesh_analysis.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <set>

using namespace lantern;

namespace {

ImplicitSurface surface(uint32_t field, float threshold, std::vector<ImplicitBall> balls, uint32_t resolution) {
    ImplicitSurface s;
    s.name = "test";
    s.field = field;
    s.threshold = threshold;
    s.balls = std::move(balls);
    s.resolution = resolution;
    return s;
}

// The notes' formulas, written out again.
double notes_field(uint32_t field, double a, double b, double r) {
    if (field == shader::IMPLICIT_BLOBBY) return a * std::exp(-r * r / (b * b));
    if (r >= b) return 0.0;
    if (field == shader::IMPLICIT_METABALLS)
        return r < b / 3 ? a * (1 - 3 * r * r / (b * b)) : 1.5 * a * (1 - r / b) * (1 - r / b);
    return a * (1 - 4 * std::pow(r, 6) / (9 * std::pow(b, 6)) + 17 * std::pow(r, 4) / (9 * std::pow(b, 4)) -
                22 * r * r / (9 * b * b));
}

// A polygonised sphere: its points within `max_error` of the sphere, watertight, oriented,
// of Euler characteristic 2, its volume within `volume_eps` of the ball's, its (gradient)
// normals pointing out.
void check_sphere_mesh(const TriangleMesh& mesh, glm::vec3 centre, double radius,
                       double max_error, double volume_eps) {
    double worst = 0.0;
    for (const glm::vec3& p : mesh.positions)
        worst = std::max(worst, std::abs(glm::length(glm::dvec3(p - centre)) - radius));
    INFO("worst " << worst << " against " << max_error);
    CHECK(worst < max_error);
    const MeshAnalysis a = analyse_mesh(mesh.positions, mesh.indices);
    CHECK(a.boundary_edges == 0);
    CHECK(a.nonmanifold_edges == 0);
    CHECK(a.oriented);
    CHECK(a.euler == 2);
    const double ball = 4.0 / 3.0 * 3.14159265358979 * radius * radius * radius;
    CHECK(a.volume == Approx(ball).epsilon(volume_eps));
    size_t inward = 0;
    for (size_t i = 0; i < mesh.positions.size(); ++i)
        inward += glm::dot(mesh.normals[i], mesh.positions[i] - centre) <= 0.0f;
    CHECK(inward == 0);
}

} // namespace

TEST_CASE("implicit: the notes' three fields and their gradients", "[implicit]") {
    for (uint32_t field : {shader::IMPLICIT_BLOBBY, shader::IMPLICIT_METABALLS, shader::IMPLICIT_SOFT_OBJECTS}) {
        const ImplicitSurface s = surface(field, 0.5f, {{glm::vec3(0.2f, -0.1f, 0.3f), 1.3f, 0.8f}}, 16);
        const ImplicitPlan plan = plan_implicit(s);
        for (float r : {0.0f, 0.1f, 0.25f, 0.3f, 0.5f, 0.79f, 0.85f}) {
            const glm::vec3 p = s.balls[0].center + r * glm::normalize(glm::vec3(1.0f, 2.0f, -0.5f));
            INFO("field " << field << ", r " << r);
            CHECK(implicit_field_at(plan, p) == Approx(notes_field(field, 1.3, 0.8, r)).margin(1e-5));
        }
    }
}

TEST_CASE("implicit: one metaball polygonises to its sphere, watertight", "[implicit]") {
    // a = 1, T = 0.5: (3/2)(1 - r/b)² = 1/2 gives r = b (1 - 1/√3).
    const float b = 1.0f;
    const double radius = b * (1.0 - 1.0 / std::sqrt(3.0));
    for (uint32_t resolution : {32u, 64u}) {
        const ImplicitSurface s = surface(shader::IMPLICIT_METABALLS, 0.5f, {{glm::vec3(0.1f, 0.2f, -0.3f), 1.0f, b}},
                                          resolution);
        const ImplicitPlan plan = plan_implicit(s);
        const TriangleMesh mesh = polygonise_on_cpu(s, plan, "test");
        INFO(resolution << " cells across: " << mesh.triangle_count() << " triangles");
        // The interpolated edge points lie within 0.8 h² of the sphere, h the cell: the
        // linear interpolation's error is second order (0.77 h² at both resolutions).
        const double h = plan.shape.cell_size;
        check_sphere_mesh(mesh, s.balls[0].center, radius, 0.8 * h * h,
                          resolution == 32 ? 0.02 : 0.006);
    }
}

TEST_CASE("implicit: balls merge or part, and a ring of soft objects is a torus", "[implicit]") {
    auto components = [](const ImplicitSurface& s) {
        const TriangleMesh mesh = polygonise_on_cpu(s, plan_implicit(s), "test");
        return analyse_mesh(mesh.positions, mesh.indices);
    };
    const MeshAnalysis near = components(surface(shader::IMPLICIT_METABALLS, 0.5f,
                                                 {{glm::vec3(-0.3f, 0, 0), 1, 1}, {glm::vec3(0.3f, 0, 0), 1, 1}}, 64));
    CHECK(near.components == 1);
    CHECK(near.genus == 0);
    const MeshAnalysis far = components(surface(shader::IMPLICIT_METABALLS, 0.5f,
                                                {{glm::vec3(-1.5f, 0, 0), 1, 1}, {glm::vec3(1.5f, 0, 0), 1, 1}}, 64));
    CHECK(far.components == 2);
    CHECK(far.euler == 4);
    std::vector<ImplicitBall> ring;
    for (int k = 0; k < 8; ++k) {
        const float t = 6.2831853f * float(k) / 8.0f;
        ring.push_back({glm::vec3(std::cos(t), 0, std::sin(t)), 1, 0.6f});
    }
    const MeshAnalysis torus = components(surface(shader::IMPLICIT_SOFT_OBJECTS, 0.4f, ring, 64));
    CHECK(torus.components == 1);
    CHECK(torus.boundary_edges == 0);
    CHECK(torus.genus == 1);
}

TEST_CASE("implicit: the demo's shapes are closed surfaces", "[implicit]") {
    const Scene scene = load_scene_file(test::source_path("scenes/geometry/metaballs.json"));
    REQUIRE(scene.implicit_surfaces.size() == 3);
    for (const ImplicitSurface& s : scene.implicit_surfaces) {
        const TriangleMesh mesh = polygonise_on_cpu(s, plan_implicit(s), scene.source);
        const MeshAnalysis a = analyse_mesh(mesh.positions, mesh.indices);
        INFO(s.name << ": " << mesh.triangle_count() << " triangles");
        CHECK(a.boundary_edges == 0);
        CHECK(a.oriented);
        CHECK(a.genus == (s.name == "ring" ? 1 : 0));
    }
}

// SDF trees (and so CSG shapes, which the bench compares this way) polygonised by the same
// octree and cells over their field (polygonise_sdf_on_cpu): a sphere against its radius and
// volume, watertight, outward; the notes' sphere-cube CSG demo closed, of genus 5 (the three
// drilled holes), with both its materials.
TEST_CASE("implicit: an SDF tree polygonises by its field", "[implicit]") {
    const Scene sphere = load_scene_json(R"({
      "camera": {"position": [0, 0, -5], "look_at": [0, 0, 0]},
      "materials": {"m": {"type": "diffuse"}},
      "sdf": [{"name": "ball", "material": "m",
               "root": {"type": "sphere", "radius": 0.8, "transform": {"translate": [0.1, 0.2, -0.3]}}}]})",
                                         "sphere.json", "");
    REQUIRE(sphere.sdf_objects.size() == 1);
    const glm::vec3 centre(0.1f, 0.2f, -0.3f);
    const double radius = 0.8;
    for (uint32_t resolution : {32u, 64u}) {
        const TriangleMesh mesh = polygonise_sdf_on_cpu(sphere.sdf_objects[0], resolution, "test");
        const glm::vec3 extent = sphere.sdf_objects[0].bounds_max - sphere.sdf_objects[0].bounds_min;
        const double h = std::max({extent.x, extent.y, extent.z}) * 1.01 / resolution;
        INFO(resolution << " cells across: " << mesh.triangle_count() << " triangles");
        // (Measured: 0.45 h² and 0.46 h², second order as for the balls.)
        check_sphere_mesh(mesh, centre, radius, 0.5 * h * h, resolution == 32 ? 0.01 : 0.003);
    }
    const Scene demo = load_scene_file(test::source_path("scenes/sdf/csg.json"));
    REQUIRE(demo.sdf_objects.size() == 1);
    const TriangleMesh part = polygonise_sdf_on_cpu(demo.sdf_objects[0], 128, "csg.json");
    const MeshAnalysis a = analyse_mesh(part.positions, part.indices);
    INFO(part.triangle_count() << " triangles, euler " << a.euler);
    CHECK(a.boundary_edges == 0);
    CHECK(a.nonmanifold_edges == 0);
    CHECK(a.oriented);
    CHECK(a.components == 1);
    CHECK(a.genus == 5);
    std::set<uint32_t> materials(part.triangle_materials.begin(), part.triangle_materials.end());
    CHECK(materials.size() == 2);
}
