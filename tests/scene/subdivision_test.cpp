// Subdivision surfaces through OpenSubdiv (scene/subdivision.h), and Doo–Sabin
// (scene/doo_sabin.h) last: Catmull–Clark limit points
// against the closed forms — a regular quad mesh's limit is the uniform bicubic B-spline
// surface, whose points at the vertices are (16 v + 4 Σ edge neighbours + Σ diagonal
// neighbours) / 36, and an extraordinary vertex of valence n has the limit
// (n² v + 4 Σ e + Σ f) / (n (n + 5)) — for valences 3 (a cube's corners) and 5 (a pentagon's
// centre after one step); infinitely sharp creases keep an edge straight; Loop's first level
// equals the hand-written scheme of scene/subdivide.h; limit normals face out; and bad
// meshes and creases are refused with their place.
#include "scene_test_util.h"

#include "scene/subdivide.h"
#include "scene/subdivision.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <map>
#include <set>

using namespace lantern;

namespace {

TriangleMesh polygons(std::vector<glm::vec3> positions, std::vector<std::vector<uint32_t>> faces) {
    TriangleMesh m;
    m.name = "test";
    m.positions = std::move(positions);
    for (const auto& f : faces) {
        m.face_sizes.push_back(uint32_t(f.size()));
        m.face_corners.insert(m.face_corners.end(), f.begin(), f.end());
        for (size_t k = 1; k + 1 < f.size(); ++k) m.indices.insert(m.indices.end(), {f[0], f[k], f[k + 1]});
    }
    return m;
}

TriangleMesh cube() {
    std::vector<glm::vec3> p;
    for (int i = 0; i < 8; ++i) p.push_back(glm::vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1) - 0.5f);
    return polygons(p, {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}});
}

// A torus of n × m quads, every vertex of valence 4, with a bump so no symmetry helps.
TriangleMesh quad_torus(uint32_t n, uint32_t m) {
    std::vector<glm::vec3> p;
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j) {
            const float u = 6.2831853f * float(i) / float(n), v = 6.2831853f * float(j) / float(m);
            const float r = 0.5f + 0.1f * std::sin(3.0f * u + float(j));
            p.push_back({(2.0f + r * std::cos(v)) * std::cos(u), r * std::sin(v), (2.0f + r * std::cos(v)) * std::sin(u)});
        }
    std::vector<std::vector<uint32_t>> faces;
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j) {
            const uint32_t i1 = (i + 1) % n, j1 = (j + 1) % m;
            faces.push_back({i * m + j, i * m + j1, i1 * m + j1, i1 * m + j});
        }
    return polygons(p, faces);
}

// The closed-form limit position of vertex v of a quad mesh: (n² v + 4 Σ e + Σ f) / (n (n + 5)),
// e its edge neighbours, f the corners of its faces opposite it.
glm::dvec3 quad_limit(const SubdivisionResult& q, uint32_t v, uint32_t* valence) {
    std::set<uint32_t> edge_neighbours;
    glm::dvec3 diagonal(0.0);
    uint32_t faces = 0;
    size_t at = 0;
    for (uint32_t size : q.face_sizes) {
        REQUIRE(size == 4);
        for (uint32_t k = 0; k < 4; ++k)
            if (q.face_corners[at + k] == v) {
                ++faces;
                edge_neighbours.insert(q.face_corners[at + (k + 1) % 4]);
                edge_neighbours.insert(q.face_corners[at + (k + 3) % 4]);
                diagonal += glm::dvec3(q.positions[q.face_corners[at + (k + 2) % 4]]);
            }
        at += 4;
    }
    const double n = faces;
    *valence = faces;
    glm::dvec3 e(0.0);
    for (uint32_t w : edge_neighbours) e += glm::dvec3(q.positions[w]);
    return (n * n * glm::dvec3(q.positions[v]) + 4.0 * e + diagonal) / (n * (n + 5.0));
}

SubdivisionSettings settings(uint32_t levels, bool limit, SubdivisionScheme scheme = SubdivisionScheme::catmull_clark) {
    SubdivisionSettings s;
    s.levels = levels;
    s.limit = limit;
    s.scheme = scheme;
    return s;
}

// Each limit normal against the faces around its vertex: none points against them.
size_t normals_against_faces(const SubdivisionResult& r) {
    std::vector<glm::vec3> sum(r.positions.size(), glm::vec3(0.0f));
    size_t at = 0;
    for (uint32_t n : r.face_sizes) {
        const glm::vec3 a = r.positions[r.face_corners[at]], b = r.positions[r.face_corners[at + 1]],
                        c = r.positions[r.face_corners[at + 2]];
        for (uint32_t k = 0; k < n; ++k) sum[r.face_corners[at + k]] += glm::cross(b - a, c - a);
        at += n;
    }
    size_t against = 0;
    for (size_t v = 0; v < r.positions.size(); ++v) against += glm::dot(sum[v], r.normals[v]) <= 0.0f;
    return against;
}

} // namespace

TEST_CASE("subdivision: a regular quad mesh's limit is the bicubic B-spline's", "[subdivision]") {
    const TriangleMesh torus = quad_torus(12, 8);
    // The B-spline limit of each control vertex, from the control mesh itself.
    const SubdivisionResult control = subdivide_polygons(torus, settings(1, false), "t");
    for (uint32_t levels : {1u, 3u}) {
        const SubdivisionResult r = subdivide_polygons(torus, settings(levels, true), "t");
        double worst = 0.0;
        for (uint32_t i = 0; i < 12; ++i)
            for (uint32_t j = 0; j < 8; ++j) {
                // The closed form over the control vertex's 3 × 3 neighbourhood.
                glm::dvec3 expected(0.0);
                const double w[3] = {1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0};
                for (int a = -1; a <= 1; ++a)
                    for (int b = -1; b <= 1; ++b)
                        expected += w[a + 1] * w[b + 1] *
                                    glm::dvec3(torus.positions[((i + 12 + a) % 12) * 8 + (j + 8 + b) % 8]);
                // Each welded input vertex's first descendant is the first-level child of itself.
                const uint32_t v = r.welded[i * 8 + j];
                worst = std::max(worst, glm::length(glm::dvec3(r.positions[v]) - expected));
            }
        INFO(levels << " levels");
        CHECK(worst < 2e-6);
        CHECK(normals_against_faces(r) == 0);
    }
    CHECK(control.base_vertices == 96);
}

TEST_CASE("subdivision: extraordinary vertices of valence 3 and 5 reach their closed-form limits",
          "[subdivision]") {
    // A pentagonal prism: after one Catmull–Clark step every face is a quad, the pentagons'
    // centres have valence 5 and the prism's corners valence 3.
    std::vector<glm::vec3> p;
    for (int k = 0; k < 5; ++k) {
        const float a = 6.2831853f * float(k) / 5.0f;
        p.push_back({std::cos(a), -0.6f, std::sin(a)});
    }
    for (int k = 0; k < 5; ++k) p.push_back(p[size_t(k)] + glm::vec3(0.0f, 1.2f, 0.0f));
    std::vector<std::vector<uint32_t>> faces = {{4, 3, 2, 1, 0}, {5, 6, 7, 8, 9}};
    for (uint32_t k = 0; k < 5; ++k) faces.push_back({k, (k + 1) % 5, 5 + (k + 1) % 5, 5 + k});
    TriangleMesh prism = polygons(p, faces);
    for (const TriangleMesh& mesh : {prism, cube()}) {
        const SubdivisionResult once = subdivide_polygons(mesh, settings(1, false), "t");
        // The limit of the once-refined mesh's vertices, by OpenSubdiv from the input with one
        // level: the same vertices (OpenSubdiv's limit is of the last level's).
        const SubdivisionResult limit = subdivide_polygons(mesh, settings(1, true), "t");
        std::map<uint32_t, double> worst_by_valence;
        for (uint32_t v = 0; v < once.positions.size(); ++v) {
            uint32_t valence = 0;
            const glm::dvec3 expected = quad_limit(once, v, &valence);
            double& worst = worst_by_valence[valence];
            worst = std::max(worst, glm::length(glm::dvec3(limit.positions[v]) - expected));
        }
        for (const auto& [valence, worst] : worst_by_valence) {
            INFO("valence " << valence);
            CHECK(worst < 2e-6);
        }
        CHECK(worst_by_valence.count(3) == 1);
        if (&mesh == &prism) CHECK(worst_by_valence.count(5) == 1);
        CHECK(normals_against_faces(limit) == 0);
    }
}

TEST_CASE("subdivision: infinitely sharp creases keep an edge, and corners a vertex", "[subdivision]") {
    const TriangleMesh box = cube();
    SubdivisionSettings s = settings(3, true);
    // The four edges of the top face (y = 0.5).
    const glm::vec3 top[4] = {{-0.5f, 0.5f, -0.5f}, {0.5f, 0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, {-0.5f, 0.5f, 0.5f}};
    for (int k = 0; k < 4; ++k) {
        SubdivisionCrease c;
        c.a = top[k];
        c.b = top[(k + 1) % 4];
        c.sharpness = 10.0f;
        s.creases.push_back(c);
    }
    const SubdivisionResult creased = subdivide_polygons(box, s, "t");
    const SubdivisionResult smooth = subdivide_polygons(box, settings(3, true), "t");
    // Every vertex of the creased top is in the plane y = 0.5 (the crease loop is a flat
    // curve and the face inside it stays flat); the smooth limit sags far below it.
    double top_creased = -1, top_smooth = -1;
    for (const glm::vec3& q : creased.positions) top_creased = std::max(top_creased, double(q.y));
    for (const glm::vec3& q : smooth.positions) top_smooth = std::max(top_smooth, double(q.y));
    CHECK(top_creased == Approx(0.5).margin(1e-6));
    CHECK(top_smooth < 0.45); // 0.42 measured
    std::set<std::tuple<float, float, float>> on_top;
    for (const glm::vec3& q : creased.positions)
        if (std::abs(q.y - 0.5f) < 1e-6f) {
            on_top.insert({q.x, q.y, q.z});
            // The crease loop is the cubic B-spline of the square's corners: within it.
            CHECK(std::abs(q.x) <= 0.5f + 1e-6f);
            CHECK(std::abs(q.z) <= 0.5f + 1e-6f);
        }
    CHECK(on_top.size() == 81); // the top face's 9 × 9 vertices after 3 levels
    // Every face of the flat top is shaded as flat: its corners' normals point up, those
    // on the crease too (their copy on the top's side), while the crease's copies on the
    // sides' side point sideways.
    size_t at = 0, top_faces = 0, sideways = 0;
    for (uint32_t n : creased.face_sizes) {
        bool top = true;
        for (uint32_t k = 0; k < n; ++k) top = top && std::abs(creased.positions[creased.face_corners[at + k]].y - 0.5f) < 1e-6f;
        if (top) {
            ++top_faces;
            for (uint32_t k = 0; k < n; ++k) CHECK(creased.normals[creased.face_corners[at + k]].y > 0.999f);
        } else {
            for (uint32_t k = 0; k < n; ++k) {
                const uint32_t c = creased.face_corners[at + k];
                if (std::abs(creased.positions[c].y - 0.5f) < 1e-6f && creased.normals[c].y < 0.5f) ++sideways;
            }
        }
        at += n;
    }
    CHECK(top_faces == 64);
    CHECK(sideways > 0);
    CHECK(normals_against_faces(creased) == 0);
}

TEST_CASE("subdivision: Loop's first level is the hand-written scheme's", "[subdivision]") {
    // An octahedron: closed, every vertex of valence 4.
    TriangleMesh octa;
    octa.name = "octahedron";
    octa.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    octa.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    const SubdivisionResult osd = subdivide_polygons(octa, settings(1, false, SubdivisionScheme::loop), "t");
    const TriangleMesh ours = loop_subdivide(octa, 1);
    // The same set of positions (the two number their vertices differently).
    std::set<std::tuple<float, float, float>> a, b;
    auto rounded = [](glm::vec3 p) {
        return std::make_tuple(std::round(p.x * 1e5f), std::round(p.y * 1e5f), std::round(p.z * 1e5f));
    };
    for (const glm::vec3& q : osd.positions) a.insert(rounded(q));
    for (const glm::vec3& q : ours.positions) b.insert(rounded(q));
    CHECK(osd.positions.size() == 18); // 6 + 12 edge points
    CHECK(a == b);
}

TEST_CASE("subdivision: bad meshes and creases are refused with their place", "[subdivision][errors]") {
    const std::string obj_path = test::temp_dir("subdivision-errors") + "/bad.obj";
    // Two quads sharing an edge the same way round, and a third on the same edge.
    test::write_file(obj_path, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 0.5 0.5 -1\n"
                               "f 1 2 3 4\nf 1 2 6 5\n");
    const std::string dir = std::filesystem::path(obj_path).parent_path().string();
    auto scene = [](const std::string& file, const std::string& subdivision) {
        return R"({"materials": {"m": {"type": "diffuse"}}, "shapes": [{"type": "mesh", "material": "m", "file": ")" +
               file + R"(", "subdivision": )" + subdivision + "}]}";
    };
    auto error = [&](const std::string& text) {
        return test::expect_input_error([&] { load_scene_json(text, "bad.json", dir); });
    };
    InputError e = error(scene("bad.obj", "{}"));
    CHECK_THAT(e.what_is_wrong, Catch::Contains("is not consistently oriented"));
    CHECK(e.json_path == "shapes[0].subdivision");
    const std::string cube_obj = test::source_path("scenes/geometry/cube.obj");
    e = error(scene(cube_obj, R"({"creases": [{"edge": [[-0.5, -0.5, -0.5], [0.5, 0.5, 0.5]]}]})"));
    CHECK_THAT(e.what_is_wrong, Catch::Contains("no edge of mesh"));
    CHECK(e.json_path == "shapes[0].subdivision.creases[0]");
    e = error(scene(cube_obj, R"({"corners": [{"vertex": [2, 2, 2]}]})"));
    CHECK_THAT(e.what_is_wrong, Catch::Contains("no vertex of mesh"));
    CHECK(e.json_path == "shapes[0].subdivision.corners[0]");
    e = error(scene(cube_obj, R"({"scheme": "loop"})"));
    CHECK_THAT(e.what_is_wrong, Catch::Contains("Loop subdivision takes triangles only"));
    e = error(scene(cube_obj, R"({"scheme": "butterfly"})"));
    CHECK_THAT(e.what_is_wrong, Catch::Contains("unknown subdivision scheme 'butterfly'"));
    // Doo-Sabin: closed meshes, no creases, levels only, the cage's own vertices.
    e = error(scene(cube_obj, R"({"scheme": "doo-sabin", "creases": [{"edge": [[-0.5, -0.5, -0.5], [0.5, -0.5, -0.5]]}]})"));
    CHECK_THAT(e.what_is_wrong, Catch::Contains("Doo-Sabin subdivision takes no creases"));
    CHECK(e.json_path == "shapes[0].subdivision");
    e = error(scene(cube_obj, R"({"scheme": "doo-sabin", "tolerance": 0.01})"));
    CHECK_THAT(e.what_is_wrong, Catch::Contains("takes \"levels\", not \"tolerance\""));
    e = error(scene(cube_obj, R"({"scheme": "doo-sabin", "limit": true})"));
    CHECK(e.json_path == "shapes[0].subdivision.limit");
    test::write_file(obj_path, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    e = error(scene("bad.obj", R"({"scheme": "doo-sabin"})"));
    CHECK_THAT(e.what_is_wrong, Catch::Contains("is open: the edge"));
    e = error(scene(cube_obj, R"({"levels": 9})"));
    CHECK(e.json_path == "shapes[0].subdivision.levels");
    e = error(scene(cube_obj, R"({"creases": [{"edge": [[-0.5, -0.5, -0.5], [0.5, -0.5, -0.5]], "sharpness": 11}]})"));
    CHECK(e.json_path == "shapes[0].subdivision.creases[0].sharpness");
    test::write_file(obj_path, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 0 -1 1\n"
                               "f 1 2 3\nf 2 1 5\nf 1 2 6\n");
    e = error(scene("bad.obj", "{}"));
    CHECK_THAT(e.what_is_wrong, Catch::Contains("is not manifold"));
}

TEST_CASE("subdivision: a tolerance chooses the first level whose cage is that near its limit",
          "[subdivision]") {
    // The cage of a subdivided cube approaches its limit surface by about a quarter per level
    // (Catmull–Clark converges quadratically in the edge length).
    std::vector<float> distance;
    for (uint32_t levels = 1; levels <= 5; ++levels)
        distance.push_back(subdivide_polygons(cube(), settings(levels, true), "t").cage_to_limit);
    for (size_t i = 1; i < distance.size(); ++i) {
        INFO("level " << i + 1 << ": " << distance[i] << " after " << distance[i - 1]);
        CHECK(distance[i] < 0.35f * distance[i - 1]);
        CHECK(distance[i] > 0.15f * distance[i - 1]);
    }
    for (size_t want = 1; want <= 5; ++want) {
        // Halfway (in log) between this level's distance and the one before.
        SubdivisionSettings s = settings(3, true);
        s.tolerance = want == 1 ? 2.0f * distance[0] : std::sqrt(distance[want - 1] * distance[want - 2]);
        const SubdivisionResult r = subdivide_polygons(cube(), s, "t");
        INFO("tolerance " << s.tolerance);
        CHECK(r.levels == want);
        CHECK(r.cage_to_limit <= s.tolerance);
        CHECK(r.positions.size() == subdivide_polygons(cube(), settings(uint32_t(want), true), "t").positions.size());
    }
    // From a scene file, with its JSON place; and not with "levels" too.
    const Scene scene = load_scene_json(
        R"({"materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
            "shapes": [{"type": "mesh", "file": ")" + test::source_path("scenes/geometry/cube.obj") +
            R"(", "material": "m", "subdivision": {"tolerance": 0.001}}]})",
        "sub.json", ".");
    REQUIRE(scene.meshes.size() == 1);
    CHECK(scene.meshes[0].face_sizes.size() > 6u * 4u * 4u * 4u); // beyond level 3
    test::check_scene_error_at(
        R"({"materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
            "shapes": [{"type": "mesh", "file": ")" + test::source_path("scenes/geometry/cube.obj") +
            R"(", "material": "m", "subdivision": {"levels": 2, "tolerance": 0.01}}]})",
        "shapes[0].subdivision.tolerance", "0.01}", "not both");
}

TEST_CASE("subdivision: texture coordinates refine with the surface", "[subdivision]") {
    // A flat 4 × 4 grid of quads whose uvs are an affine map of its positions: refining is
    // affine-invariant, so wherever the face-varying uvs follow the vertices' rules (smooth
    // inside, the boundary a curve, its corners kept) they stay that map of the limit
    // positions. (Tried: FVAR_LINEAR_ALL, uvs linear on the cage, misses it by 0.007.)
    std::vector<glm::vec3> p;
    std::vector<glm::vec2> uv;
    auto map = [](glm::vec3 q) { return glm::vec2(0.1f + 0.2f * q.x, 0.3f - 0.15f * q.y + 0.05f * q.x); };
    for (int y = 0; y <= 4; ++y)
        for (int x = 0; x <= 4; ++x) {
            // (uneven spacing, so the map is not the grid's own parametrisation)
            p.push_back({float(x) + 0.1f * float(y * y), float(y) + 0.05f * float(x * x), 0.0f});
            uv.push_back(map(p.back()));
        }
    std::vector<std::vector<uint32_t>> faces;
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x)
            faces.push_back({y * 5 + x, y * 5 + x + 1, (y + 1) * 5 + x + 1, (y + 1) * 5 + x});
    // Vertex colours and the second uv set ride in the same channel: other affine maps.
    auto colour = [](glm::vec3 q) { return glm::vec4(0.2f + 0.1f * q.x, 0.5f, 0.9f - 0.1f * q.y, 1.0f); };
    auto map1 = [](glm::vec3 q) { return glm::vec2(0.5f * q.y, 1.0f - 0.25f * q.x); };
    TriangleMesh grid = polygons(p, faces);
    grid.uvs = uv;
    for (glm::vec3 q : p) {
        grid.colors.push_back(colour(q));
        grid.uvs1.push_back(map1(q));
    }
    const TriangleMesh out = subdivide_surface(grid, settings(3, true), "t");
    REQUIRE(out.uvs.size() == out.positions.size());
    REQUIRE(out.uvs1.size() == out.positions.size());
    REQUIRE(out.colors.size() == out.positions.size());
    CHECK(out.positions.size() == 33u * 33u); // no seam: a vertex each
    float worst = 0.0f, worst1 = 0.0f, worst_colour = 0.0f;
    for (size_t v = 0; v < out.positions.size(); ++v) {
        worst = std::max(worst, glm::length(out.uvs[v] - map(out.positions[v])));
        worst1 = std::max(worst1, glm::length(out.uvs1[v] - map1(out.positions[v])));
        worst_colour = std::max(worst_colour, glm::length(out.colors[v] - colour(out.positions[v])));
    }
    CHECK(worst < 2e-6f);
    CHECK(worst1 < 2e-6f);
    CHECK(worst_colour < 2e-6f);

    // A cube whose six faces each have a chart of their own, u in [k, k + 1] for face k:
    // every vertex on a seam becomes one per side, and every triangle stays in one chart.
    const TriangleMesh c8 = cube();
    std::vector<glm::vec3> q;
    std::vector<glm::vec2> st;
    std::vector<std::vector<uint32_t>> sides;
    const glm::vec2 corner[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (uint32_t f = 0; f < 6; ++f) {
        std::vector<uint32_t> side;
        for (uint32_t k = 0; k < 4; ++k) {
            side.push_back(uint32_t(q.size()));
            q.push_back(c8.positions[c8.face_corners[4 * f + k]]);
            st.push_back(corner[k] + glm::vec2(float(f), 0.0f));
        }
        sides.push_back(side);
    }
    TriangleMesh charted = polygons(q, sides);
    charted.uvs = st;
    const TriangleMesh r = subdivide_surface(charted, settings(2, true), "t");
    REQUIRE(r.uvs.size() == r.positions.size());
    // 6 · 4² quads: 6 · 9 face-inner, 12 · 3 edge-inner and 8 corner vertices welded (98);
    // with the seams split, each edge's inner vertices twice and each corner three times.
    CHECK(r.positions.size() == 6u * 9u + 12u * 3u * 2u + 8u * 3u);
    std::set<int> charts;
    size_t outside = 0;
    for (size_t t = 0; t < r.triangle_count(); ++t) {
        const glm::vec2 a = r.uvs[r.indices[3 * t]], b = r.uvs[r.indices[3 * t + 1]], c = r.uvs[r.indices[3 * t + 2]];
        const float centre = (a.x + b.x + c.x) / 3.0f;
        const int k = int(std::floor(centre));
        charts.insert(k);
        for (glm::vec2 w : {a, b, c})
            if (w.x < float(k) - 1e-6f || w.x > float(k + 1) + 1e-6f || w.y < -1e-6f || w.y > 1.0f + 1e-6f)
                ++outside;
    }
    CHECK(outside == 0);
    CHECK(charts.size() == 6);
}

TEST_CASE("subdivision: a textured OBJ keeps its texture coordinates through a scene file", "[subdivision]") {
    // A unit square of four quads with vt coordinates, subdivided twice from a scene file:
    // the mesh keeps a uv per vertex, still the OBJ's map (u = x + 0.5, and v = y + 0.5
    // counted from the image's bottom, which Lantern's uvs count from its top; the square is
    // flat and its uvs affine, so at the limit too).
    const std::string dir = test::temp_dir("subdivision-uv");
    std::string obj;
    for (int y = 0; y <= 2; ++y)
        for (int x = 0; x <= 2; ++x)
            obj += "v " + std::to_string(0.5 * x - 0.5) + " " + std::to_string(0.5 * y - 0.5) + " 0\n";
    for (int y = 0; y <= 2; ++y)
        for (int x = 0; x <= 2; ++x) obj += "vt " + std::to_string(0.5 * x) + " " + std::to_string(0.5 * y) + "\n";
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
            const int a = y * 3 + x + 1, b = a + 1, c = a + 4, d = a + 3;
            obj += "f " + std::to_string(a) + "/" + std::to_string(a) + " " + std::to_string(b) + "/" +
                   std::to_string(b) + " " + std::to_string(c) + "/" + std::to_string(c) + " " +
                   std::to_string(d) + "/" + std::to_string(d) + "\n";
        }
    test::write_file(dir + "/square.obj", obj);
    const Scene scene = load_scene_json(
        R"({"materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
            "shapes": [{"type": "mesh", "file": ")" + dir + R"(/square.obj", "material": "m",
                        "subdivision": {"levels": 2}}]})",
        "sub.json", ".");
    REQUIRE(scene.meshes.size() == 1);
    const TriangleMesh& m = scene.meshes[0];
    CHECK(m.positions.size() == 9u * 9u);
    REQUIRE(m.uvs.size() == m.positions.size());
    float worst = 0.0f;
    for (size_t v = 0; v < m.positions.size(); ++v)
        worst = std::max(worst, glm::length(m.uvs[v] - glm::vec2(m.positions[v].x + 0.5f, 0.5f - m.positions[v].y)));
    CHECK(worst < 2e-6f);
}

// Doo–Sabin (scene/doo_sabin.h, the notes' "Making the jump to 3D"): the notes' quad weights
// 9/16, 3/16, 3/16, 1/16; F + E + V faces per level, closed and consistently wound (each
// directed edge once, its reverse once); and on a regular quad mesh, whose limit is the
// biquadratic B-spline, each face's centroid and each vertex's V-face centroid at the
// B-spline's closed forms: the face's corner mean, and (36 v + 6 Σ e + Σ d) / 64 at a vertex
// of edge neighbours e and diagonal ones d. Tried: E-faces wound the other way fail the
// winding check; each corner's point made with the next corner's weights fails the weights'
// and the limits' checks.
TEST_CASE("subdivision: Doo-Sabin's weights, faces and biquadratic limit points", "[subdivision]") {
    const SubdivisionResult one = subdivide_polygons(cube(), settings(1, false, SubdivisionScheme::doo_sabin), "t");
    CHECK(one.positions.size() == 24);
    CHECK(one.face_sizes.size() == 6 + 12 + 8);
    const TriangleMesh c = cube();
    const glm::vec3 expect = (9.0f * c.positions[0] + 3.0f * c.positions[2] + 3.0f * c.positions[1] +
                              c.positions[3]) / 16.0f;
    CHECK(glm::length(one.positions[0] - expect) < 1e-6f);
    auto check_closed = [](const SubdivisionResult& r, int64_t euler) {
        std::map<std::pair<uint32_t, uint32_t>, int> directed;
        size_t at = 0;
        for (uint32_t n : r.face_sizes) {
            for (uint32_t k = 0; k < n; ++k) ++directed[{r.face_corners[at + k], r.face_corners[at + (k + 1) % n]}];
            at += n;
        }
        size_t bad = 0;
        for (const auto& [e, count] : directed) bad += count != 1 || !directed.count({e.second, e.first});
        CHECK(bad == 0);
        // The Euler characteristic V - E + F kept: 2 for the cube's sphere, 0 for a torus.
        CHECK(int64_t(r.positions.size()) - int64_t(directed.size() / 2) + int64_t(r.face_sizes.size()) == euler);
    };
    check_closed(one, 2);
    const SubdivisionResult two = subdivide_polygons(cube(), settings(2, false, SubdivisionScheme::doo_sabin), "t");
    CHECK(two.positions.size() == 96);
    CHECK(two.face_sizes.size() == 26 + 48 + 24);
    check_closed(two, 2);
    // The regular torus: every vertex of valence 4.
    const TriangleMesh torus = quad_torus(8, 6);
    const SubdivisionResult r = subdivide_polygons(torus, settings(1, false, SubdivisionScheme::doo_sabin), "t");
    check_closed(r, 0);
    const size_t faces = torus.face_sizes.size(), edges = 2 * faces;
    REQUIRE(r.face_sizes.size() == faces + edges + torus.positions.size());
    auto centroid = [&](size_t face) {
        size_t at = 0;
        for (size_t f = 0; f < face; ++f) at += r.face_sizes[f];
        glm::dvec3 m(0.0);
        for (uint32_t k = 0; k < r.face_sizes[face]; ++k) m += glm::dvec3(r.positions[r.face_corners[at + k]]);
        return m / double(r.face_sizes[face]);
    };
    double worst_face = 0.0, worst_vertex = 0.0;
    for (size_t f = 0; f < faces; ++f) {
        glm::dvec3 mean(0.0);
        for (uint32_t k = 0; k < 4; ++k) mean += glm::dvec3(torus.positions[torus.face_corners[4 * f + k]]);
        worst_face = std::max(worst_face, glm::length(centroid(f) - mean / 4.0));
    }
    // The V-faces follow the F- and E-faces, in the order of the vertices' first corners.
    std::vector<uint32_t> order;
    std::set<uint32_t> seen;
    for (uint32_t v : torus.face_corners)
        if (seen.insert(v).second) order.push_back(v);
    for (size_t k = 0; k < order.size(); ++k) {
        const uint32_t v = order[k];
        std::set<uint32_t> edge_neighbours;
        glm::dvec3 diagonal(0.0);
        for (size_t f = 0; f < faces; ++f)
            for (uint32_t j = 0; j < 4; ++j)
                if (torus.face_corners[4 * f + j] == v) {
                    edge_neighbours.insert(torus.face_corners[4 * f + (j + 1) % 4]);
                    edge_neighbours.insert(torus.face_corners[4 * f + (j + 3) % 4]);
                    diagonal += glm::dvec3(torus.positions[torus.face_corners[4 * f + (j + 2) % 4]]);
                }
        REQUIRE(edge_neighbours.size() == 4);
        glm::dvec3 e(0.0);
        for (uint32_t n : edge_neighbours) e += glm::dvec3(torus.positions[n]);
        const glm::dvec3 limit = (36.0 * glm::dvec3(torus.positions[v]) + 6.0 * e + diagonal) / 64.0;
        worst_vertex = std::max(worst_vertex, glm::length(centroid(faces + edges + k) - limit));
    }
    INFO("face centroids " << worst_face << ", vertex limits " << worst_vertex);
    CHECK(worst_face < 1e-6);
    CHECK(worst_vertex < 1e-6);
}

TEST_CASE("subdivision: a Doo-Sabin cube through a scene file", "[subdivision]") {
    const Scene scene = load_scene_json(
        R"({"materials": {"m": {"type": "diffuse"}}, "shapes": [{"type": "mesh", "material": "m", "file": ")" +
            test::source_path("scenes/geometry/cube.obj") + R"(", "subdivision": {"scheme": "doo-sabin", "levels": 3}}]})",
        "ds.json", "");
    REQUIRE(scene.meshes.size() == 1);
    // A vertex per face corner of level 2: 96 (F-faces) + 4 · 48 (E-faces) + 4 · 24 (V-faces).
    CHECK(scene.meshes[0].positions.size() == 384);
    CHECK(scene.meshes[0].normals.empty()); // the renderer's angle-weighted normals
}
