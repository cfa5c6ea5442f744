// Loop subdivision (engine/scene/subdivide.h): counts, the scheme's weights on a regular
// grid and on boundaries, closed meshes staying closed, and the convex-hull property.
#include "support.h"

#include "scene/loader.h"
#include "scene/subdivide.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

using namespace lantern;

namespace {

TriangleMesh tetrahedron() {
    TriangleMesh m;
    m.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    m.indices = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    return m;
}

// A (2n+1)^2 grid of vertices in the plane z = 0, two triangles per cell, every interior
// vertex of valence 6 (the regular case of the scheme).
TriangleMesh grid(int n) {
    TriangleMesh m;
    int side = 2 * n + 1;
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x)
            m.positions.push_back(glm::vec3(float(x - n), float(y - n), 0.0f));
    for (int y = 0; y + 1 < side; ++y)
        for (int x = 0; x + 1 < side; ++x) {
            uint32_t a = uint32_t(y * side + x), b = a + 1, c = a + uint32_t(side), d = c + 1;
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    return m;
}

size_t vertex_index(const TriangleMesh& m, glm::vec3 p) {
    for (size_t i = 0; i < m.positions.size(); ++i)
        if (glm::length(m.positions[i] - p) < 1e-6f) return i;
    return size_t(-1);
}

// Edges shared by exactly two triangles / by one, keyed by welded positions.
std::map<std::pair<size_t, size_t>, int> edge_uses(const TriangleMesh& m) {
    std::map<std::pair<size_t, size_t>, int> uses;
    for (size_t t = 0; t < m.triangle_count(); ++t)
        for (int k = 0; k < 3; ++k) {
            size_t a = m.indices[3 * t + k], b = m.indices[3 * t + (k + 1) % 3];
            uses[{std::min(a, b), std::max(a, b)}]++;
        }
    return uses;
}

} // namespace

TEST_CASE("Loop subdivision of a tetrahedron: counts, closed, Euler characteristic 2") {
    TriangleMesh m = loop_subdivide(tetrahedron(), 1);
    CHECK(m.triangle_count() == 16);
    CHECK(m.positions.size() == 4 + 6); // V + E
    auto uses = edge_uses(m);
    for (const auto& [edge, n] : uses)
        REQUIRE(n == 2);
    CHECK(long(m.positions.size()) - long(uses.size()) + long(m.triangle_count()) == 2);
    TriangleMesh m3 = loop_subdivide(tetrahedron(), 3);
    CHECK(m3.triangle_count() == 4 * 64);
    for (const auto& [edge, n] : edge_uses(m3))
        REQUIRE(n == 2);
}

TEST_CASE(
    "Loop subdivision on a regular grid: even 5/8 v + 1/16 of the ring, odd 3/8 3/8 1/8 1/8") {
    TriangleMesh g = grid(3);
    size_t centre = vertex_index(g, glm::vec3(0.0f));
    g.positions[centre].z = 1.0f; // lift the centre vertex
    TriangleMesh m = loop_subdivide(g, 1);
    // The centre (valence 6, ring flat): z = 5/8 * 1 + 6 * 1/16 * 0.
    size_t c = vertex_index(m, glm::vec3(0.0f, 0.0f, 0.625f));
    CHECK(c != size_t(-1));
    // Odd vertex on the edge from the centre to (1, 0): 3/8 * (1 + 0) + 1/8 * (0 + 0).
    bool found_odd = false;
    for (const glm::vec3& p : m.positions)
        if (std::abs(p.x - 0.5f) < 1e-6f && std::abs(p.y) < 1e-6f) {
            CHECK(p.z == Approx(0.375f));
            found_odd = true;
        }
    CHECK(found_odd);
    // Far from the bump the plane stays flat.
    for (const glm::vec3& p : m.positions)
        if (std::abs(p.x) > 1.5f || std::abs(p.y) > 1.5f) REQUIRE(p.z == 0.0f);
    // Loop's weight for valence 6 is 1/16: beta = (5/8 - (3/8 + 1/4 cos(pi/3))^2) / 6.
    double beta = (0.625 - std::pow(0.375 + 0.25 * std::cos(3.14159265358979 / 3.0), 2)) / 6.0;
    CHECK(beta == Approx(1.0 / 16.0));
}

TEST_CASE("Loop subdivision boundary rules: midpoints and 3/4 v + 1/8 (neighbours)") {
    TriangleMesh g = grid(2);
    size_t edge_vertex = vertex_index(g, glm::vec3(0.0f, -2.0f, 0.0f)); // on the lower boundary
    g.positions[edge_vertex].z = 1.0f;
    TriangleMesh m = loop_subdivide(g, 1);
    // The boundary vertex moves along the boundary curve only: 3/4 * 1 + 1/8 * (0 + 0).
    CHECK(vertex_index(m, glm::vec3(0.0f, -2.0f, 0.75f)) != size_t(-1));
    // Boundary odd vertices are midpoints: between (0,-2,1) and (1,-2,0).
    CHECK(vertex_index(m, glm::vec3(0.5f, -2.0f, 0.5f)) != size_t(-1));
    // A corner of the square (two boundary edges) follows the boundary rule too:
    // 3/4 (-2, -2) + 1/8 ((-1, -2) + (-2, -1)).
    CHECK(vertex_index(m, glm::vec3(-1.875f, -1.875f, 0.0f)) != size_t(-1));
    // The mesh keeps one boundary loop: edges used once form the outer square.
    size_t boundary = 0;
    for (const auto& [e, n] : edge_uses(m))
        boundary += n == 1;
    CHECK(boundary == 4 * 8);
}

TEST_CASE("Loop subdivision stays inside the convex hull and shrinks towards the limit") {
    TriangleMesh t = tetrahedron();
    TriangleMesh m = loop_subdivide(t, 2);
    // The tetrahedron's faces are planes n.x <= 1 with the four normals below.
    const glm::vec3 normals[4] = {{1, 1, -1}, {1, -1, 1}, {-1, 1, 1}, {-1, -1, -1}};
    for (const glm::vec3& p : m.positions)
        for (const glm::vec3& n : normals)
            REQUIRE(glm::dot(n, p) <= 1.0f + 1e-5f);
    float max_r = 0.0f;
    for (const glm::vec3& p : m.positions)
        max_r = std::max(max_r, glm::length(p));
    CHECK(max_r < std::sqrt(3.0f) - 0.1f); // the corners are cut
}

TEST_CASE("Loop subdivision welds seams, keeps materials and interpolates texture coordinates") {
    // Two triangles sharing an edge but not its vertices (a split seam), with uvs.
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2, 3, 4, 5};
    m.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 0}, {1, 1}, {0, 1}};
    m.triangle_materials = {3, 7};
    TriangleMesh s = loop_subdivide(m, 1);
    REQUIRE(s.triangle_count() == 8);
    CHECK(s.triangle_materials == std::vector<uint32_t>{3, 3, 3, 3, 7, 7, 7, 7});
    REQUIRE(s.uvs.size() == s.positions.size());
    // The shared edge's odd vertex is interior after welding: 3/8 (a + b) + 1/8 (c + d).
    glm::vec3 odd = 0.375f * (glm::vec3(1, 0, 0) + glm::vec3(0, 1, 0)) +
                    0.125f * (glm::vec3(0, 0, 0) + glm::vec3(1, 1, 0));
    CHECK(vertex_index(s, odd) != size_t(-1));
    // Texture coordinates: child 3 of the first triangle has its corners at the edge midpoints.
    CHECK(s.uvs[9].x == Approx(0.5f));
    CHECK(s.uvs[9].y == Approx(0.0f));
    CHECK(s.uvs[10].x == Approx(0.5f));
    CHECK(s.uvs[10].y == Approx(0.5f));

    // Vertex colours and a second uv set go the same way (glTF COLOR_0, TEXCOORD_1), with or
    // without the first set.
    m.uvs.clear();
    m.uvs1 = {{0, 0}, {2, 0}, {0, 2}, {2, 0}, {2, 2}, {0, 2}};
    m.colors = {{1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, 1}, {0, 1, 0, 0}, {1, 1, 1, 1}, {0, 0, 1, 1}};
    s = loop_subdivide(m, 1);
    CHECK(s.uvs.empty());
    REQUIRE(s.uvs1.size() == s.positions.size());
    REQUIRE(s.colors.size() == s.positions.size());
    CHECK(s.uvs1[9] == glm::vec2(1.0f, 0.0f));
    CHECK(s.colors[9] == glm::vec4(0.5f, 0.5f, 0.0f, 0.5f)); // between corners 0 and 1
}

TEST_CASE("two levels of Loop subdivision of the Stanford bunny give about 1.1 M triangles") {
    std::string path = test::shared_data_path("meshes/bunny.glb");
    SKIP_WITHOUT(path);
    Scene scene = load_scene_file(path);
    size_t before = scene.triangle_count();
    loop_subdivide_scene(scene, 2);
    CHECK(scene.triangle_count() == 16 * before);
    CHECK(scene.triangle_count() > 1000000);
    CHECK(scene.triangle_count() < 1200000);
}
