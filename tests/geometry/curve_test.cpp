// Bezier curves as tubes (engine/geometry/curve_tessellation.h): a straight tube's exact
// volume and closed surface, rotation-minimising frames that do not twist, the notes'
// flatness bound on the cut, the C1 and G1 checks of the joins, and bad input with its JSON
// path.
#include "geometry/bezier_tessellation.h"
#include "geometry/curve_tessellation.h"
#include "geometry/mesh_analysis.h"
#include "scene/loader.h"
#include "scene/scene_test_util.h"
#include "shared/math/bezier.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>

using namespace lantern;

namespace {

Scene curve_scene(const std::string& shape) {
    return load_scene_json(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "background": [1, 1, 1], "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
      "shapes": [)" + shape + "]}",
                           "curves.json", ".");
}

// Signed volume enclosed by the triangles (positive for outward windings).
double signed_volume(const TriangleMesh& m) {
    double v = 0.0;
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        const glm::dvec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                         c = m.positions[m.indices[3 * t + 2]];
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

// A helix of `cubics` C1-joined cubics (Hermite form), radius 1, rising 0.5 per turn.
std::vector<glm::vec3> helix(int cubics, int per_turn) {
    std::vector<glm::vec3> p, t;
    const float step = 6.2831853f / float(per_turn);
    for (int i = 0; i <= cubics; ++i) {
        const float a = step * float(i);
        p.push_back(glm::vec3(std::cos(a), 0.5f * a / 6.2831853f, std::sin(a)));
        t.push_back(step * glm::vec3(-std::sin(a), 0.5f / 6.2831853f, std::cos(a)));
    }
    std::vector<glm::vec3> cps{p[0]};
    for (int i = 0; i < cubics; ++i) {
        cps.push_back(p[i] + t[i] / 3.0f);
        cps.push_back(p[i + 1] - t[i + 1] / 3.0f);
        cps.push_back(p[i + 1]);
    }
    return cps;
}

} // namespace

TEST_CASE("curves: a straight tube is closed and encloses its prism's volume", "[curves]") {
    Scene scene = curve_scene(R"({"type": "bezier_curve", "material": "m", "radius": 0.25,
        "sides": 8, "tessellation": {"segments": 4},
        "control_points": [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]})");
    REQUIRE(scene.bezier_curves.size() == 1);
    const BezierCurveSet& set = scene.bezier_curves[0];
    const TriangleMesh mesh = tessellate_curves(set, scene.camera, scene.film, scene.source);
    // 5 rings of 8: 4 x 8 quads and two fans of 8.
    CHECK(mesh.triangle_count() == 4 * 8 * 2 + 2 * 8);
    // Every ring vertex is the radius from the axis.
    for (size_t i = 0; i < 5 * 8; ++i)
        CHECK(std::hypot(mesh.positions[i].y, mesh.positions[i].z) == Approx(0.25).epsilon(1e-6));
    const MeshAnalysis a = analyse_mesh(mesh.positions, mesh.indices);
    CHECK(a.boundary_edges == 0);
    CHECK(a.nonmanifold_edges == 0);
    CHECK(a.components == 1);
    CHECK(a.euler == 2);
    // The octagonal prism: (8 / 2) r² sin(2π / 8) x length, outward.
    const double prism = 4.0 * 0.0625 * std::sin(6.283185307 / 8.0) * 3.0;
    CHECK(signed_volume(mesh) == Approx(prism).epsilon(1e-5));
}

TEST_CASE("curves: the frames of a helix do not twist about the curve", "[curves]") {
    // Rotation-minimising: the normal's change from one frame to the next has no part along
    // the binormal (the frame turns only as the tangent turns). Measured: 2.9e-5 per unit length.
    const std::vector<glm::vec3> cps = helix(24, 6);
    const std::vector<uint32_t> segments(24, 16);
    const std::vector<CurveFrame> frames = curve_frames(cps, segments);
    REQUIRE(frames.size() == 24 * 16 + 1);
    double worst = 0.0, off_square = 0.0;
    for (size_t i = 0; i + 1 < frames.size(); ++i) {
        const CurveFrame& f = frames[i];
        const CurveFrame& g = frames[i + 1];
        // The binormal midway (central: the second-order part of the difference cancels).
        const glm::vec3 binormal =
            glm::normalize(glm::cross(f.tangent, f.normal) + glm::cross(g.tangent, g.normal));
        const float step = glm::length(g.point - f.point);
        worst = std::max(worst, double(std::abs(glm::dot(g.normal - f.normal, binormal)) / step));
        off_square = std::max(off_square, double(std::abs(glm::dot(f.normal, f.tangent))));
    }
    INFO("twist per unit length " << worst << ", normal off square " << off_square);
    CHECK(worst < 1e-4);
    CHECK(off_square < 1e-6);
    // And a planar curve's normal keeps its angle to the plane.
    const std::vector<glm::vec3> s = {{0, 0, 0}, {1, 0, 1}, {2, 0, -1}, {3, 0, 0}, {4, 0, 1}, {5, 0, 0}, {6, 0, 0}};
    const std::vector<CurveFrame> planar = curve_frames(s, {32, 32});
    for (const CurveFrame& f : planar)
        CHECK(std::abs(f.normal.y) == Approx(std::abs(planar[0].normal.y)).margin(1e-4));
}

TEST_CASE("curves: each cubic is cut flat to the tolerance, and no finer than it needs", "[curves]") {
    const std::vector<glm::vec3> cps = helix(4, 3);
    for (float tolerance : {0.05f, 0.01f, 0.002f}) {
        BezierCurveSet set;
        set.curves = {cps};
        set.radius = 0.01f;
        set.tessellation.mode = TessellationMode::world;
        set.tessellation.tolerance = tolerance;
        set.tessellation.max_segments = 1024;
        const auto plan = plan_curve_segments(set, Camera{}, Film{});
        REQUIRE(plan.size() == 1);
        for (size_t c = 0; c < 4; ++c) {
            const glm::vec3* p = cps.data() + 3 * c;
            const uint32_t n = plan[0][c];
            // Each piece of the cut is within the tolerance of its chord (the notes' test on
            // the piece's own control points is stricter still)...
            double far = 0.0;
            for (uint32_t i = 0; i < n; ++i)
                for (int k = 1; k < 20; ++k) {
                    const float s0 = float(i) / n, s1 = float(i + 1) / n, s = s0 + (s1 - s0) * k / 20.0f;
                    far = std::max(far, double(distance_to_chord(shader::bezier_point(p[0], p[1], p[2], p[3], s0),
                                                                 shader::bezier_point(p[0], p[1], p[2], p[3], s1),
                                                                 shader::bezier_point(p[0], p[1], p[2], p[3], s))));
                }
            INFO("tolerance " << tolerance << ", cubic " << c << ": " << n << " segments, farthest " << far);
            CHECK(far <= tolerance);
            // ...and half as many would not all pass the flatness test.
            if (n >= 2) CHECK(bezier_curve_segments(p[0], p[1], p[2], p[3], tolerance, n / 2) < n);
        }
    }
}

TEST_CASE("curves: the joins are checked for the continuity the scene asks", "[curves]") {
    std::vector<glm::vec3> cps = helix(3, 6); // C1 everywhere
    CHECK(curve_joins_breaking(cps, CurveContinuity::c1).empty());
    CHECK(curve_joins_breaking(cps, CurveContinuity::g1).empty());
    // Join 1's outgoing handle twice as long: still G1, no longer C1.
    std::vector<glm::vec3> g1 = cps;
    g1[4] = g1[3] + 2.0f * (g1[4] - g1[3]);
    CHECK(curve_joins_breaking(g1, CurveContinuity::c1) == std::vector<size_t>{1});
    CHECK(curve_joins_breaking(g1, CurveContinuity::g1).empty());
    // Join 2's outgoing handle turned: a corner, neither.
    std::vector<glm::vec3> corner = cps;
    corner[7] = corner[6] + glm::vec3(0.0f, 0.3f, 0.0f);
    CHECK(curve_joins_breaking(corner, CurveContinuity::c1) == std::vector<size_t>{2});
    CHECK(curve_joins_breaking(corner, CurveContinuity::g1) == std::vector<size_t>{2});
    CHECK(curve_joins_breaking(corner, CurveContinuity::c0).empty());
    // A handle on its joint has no direction: not G1.
    std::vector<glm::vec3> flat = cps;
    flat[2] = flat[3];
    CHECK(curve_joins_breaking(flat, CurveContinuity::g1) == std::vector<size_t>{1});
}

TEST_CASE("curves: bad curve shapes are refused with their JSON path", "[curves]") {
    auto error_of = [](const std::string& shape) {
        return test::expect_input_error([&] { curve_scene(shape); });
    };
    const std::string head = R"({"type": "bezier_curve", "material": "m", )";
    CHECK_THAT(error_of(head + R"("radius": 0.1, "control_points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0],[4,0,0]]})").what(),
               Catch::Contains("shapes[0].control_points") && Catch::Contains("expected 3n + 1 control points"));
    CHECK_THAT(error_of(head + R"("radius": 0, "control_points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]})").what(),
               Catch::Contains("shapes[0].radius"));
    CHECK_THAT(error_of(head + R"("radius": 0.1, "sides": 2, "control_points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]})").what(),
               Catch::Contains("shapes[0].sides"));
    CHECK_THAT(error_of(head + R"("radius": 0.1, "continuity": "C2", "control_points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]})").what(),
               Catch::Contains("shapes[0].continuity") && Catch::Contains("expected C0, G1 or C1"));
    CHECK_THAT(error_of(head + R"("radius": 0.1, "control_points": [[1,1,1],[1,1,1],[1,1,1],[1,1,1]]})").what(),
               Catch::Contains("degenerate curve"));
    CHECK_THAT(error_of(head + R"("radius": 0.1})").what(),
               Catch::Contains("expected exactly one of \"control_points\""));
    CHECK_THAT(error_of(head + R"("radius": 0.1, "curves": [[[0,0,0],[1,0,0],[2,0,0],[3,0,0]], [[0,0,0]]]})").what(),
               Catch::Contains("shapes[0].curves[1]"));
    CHECK_THAT(error_of(head + R"("radius": 0.1, "transform": {"scale": [1, 2, 1]}, "control_points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]})").what(),
               Catch::Contains("uniform scale"));
}

TEST_CASE("curves: the demo's tubes are closed and C1", "[curves]") {
    Scene scene = load_scene_file(test::source_path("scenes/geometry/curves.json"));
    REQUIRE(scene.bezier_curves.size() == 2);
    for (const BezierCurveSet& set : scene.bezier_curves) {
        CHECK(set.continuity == CurveContinuity::c1);
        for (const auto& points : set.curves) CHECK(curve_joins_breaking(points, CurveContinuity::c1).empty());
        const TriangleMesh mesh = tessellate_curves(set, scene.camera, scene.film, scene.source);
        const MeshAnalysis a = analyse_mesh(mesh.positions, mesh.indices);
        INFO(set.name << ": " << mesh.triangle_count() << " triangles");
        CHECK(a.boundary_edges == 0);
        CHECK(a.nonmanifold_edges == 0);
        CHECK(a.components == set.curves.size());
        CHECK(a.euler == int64_t(2 * set.curves.size()));
        CHECK(signed_volume(mesh) > 0.0);
    }
}
