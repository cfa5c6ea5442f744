// The notes' discrete geometry of meshes (geometry/mesh_analysis.h) on surfaces whose
// answers are known: the notes' cube and tetrahedron (angle deficits π/2 and π, total 4π), a
// torus (χ = 0, genus 1), an open square (one boundary loop, χ = 1), a sphere (Gaussian
// curvature 1/r²), and broken meshes (non-manifold edges and vertices, a flipped face).
#include "support.h"

#include "geometry/mesh_analysis.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <map>

using namespace lantern;

namespace {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
    void quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d) { indices.insert(indices.end(), {a, b, c, a, c, d}); }
};

// The unit cube, outward faces, two triangles each.
Mesh cube(glm::vec3 offset = glm::vec3(0.0f)) {
    Mesh m;
    for (int i = 0; i < 8; ++i) m.positions.push_back(offset + glm::vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
    m.quad(0, 2, 3, 1); // z = 0
    m.quad(4, 5, 7, 6); // z = 1
    m.quad(0, 1, 5, 4); // y = 0
    m.quad(2, 6, 7, 3); // y = 1
    m.quad(0, 4, 6, 2); // x = 0
    m.quad(1, 3, 7, 5); // x = 1
    return m;
}

// A torus of n × m quads (radii 2 and 0.5), wrapped both ways.
Mesh torus(uint32_t n, uint32_t m) {
    Mesh t;
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j) {
            const double u = 2.0 * M_PI * i / n, v = 2.0 * M_PI * j / m;
            t.positions.emplace_back((2.0 + 0.5 * std::cos(v)) * std::cos(u), (2.0 + 0.5 * std::cos(v)) * std::sin(u),
                                     0.5 * std::sin(v));
        }
    auto id = [&](uint32_t i, uint32_t j) { return (i % n) * m + (j % m); };
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j) t.quad(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
    return t;
}

// An icosahedron subdivided `levels` times onto the sphere of radius r.
Mesh sphere(int levels, float r) {
    const float g = (1.0f + std::sqrt(5.0f)) / 2.0f;
    Mesh s;
    for (glm::vec3 p : {glm::vec3(-1, g, 0), glm::vec3(1, g, 0), glm::vec3(-1, -g, 0), glm::vec3(1, -g, 0),
                        glm::vec3(0, -1, g), glm::vec3(0, 1, g), glm::vec3(0, -1, -g), glm::vec3(0, 1, -g),
                        glm::vec3(g, 0, -1), glm::vec3(g, 0, 1), glm::vec3(-g, 0, -1), glm::vec3(-g, 0, 1)})
        s.positions.push_back(r * glm::normalize(p));
    s.indices = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
        auto middle = [&](uint32_t a, uint32_t b) {
            auto [it, added] = mid.emplace(std::minmax(a, b), uint32_t(s.positions.size()));
            if (added) s.positions.push_back(r * glm::normalize(s.positions[a] + s.positions[b]));
            return it->second;
        };
        std::vector<uint32_t> next;
        for (size_t t = 0; t < s.indices.size(); t += 3) {
            const uint32_t a = s.indices[t], b = s.indices[t + 1], c = s.indices[t + 2];
            const uint32_t ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        s.indices = next;
    }
    return s;
}

MeshAnalysis analyse(const Mesh& m) { return analyse_mesh(m.positions, m.indices); }

} // namespace

TEST_CASE("mesh analysis: the notes' cube and tetrahedron (V - E + F = 2, deficits sum to 4 pi)", "[geometry]") {
    const MeshAnalysis c = analyse(cube());
    CHECK(c.vertices == 8);
    CHECK(c.edges == 18); // the notes' 12, and a diagonal on each of the 6 faces
    CHECK(c.faces == 12);
    CHECK(c.euler == 2);
    CHECK(c.genus == 0);
    CHECK(c.manifold);
    CHECK(c.oriented);
    CHECK(c.components == 1);
    CHECK(c.boundary_loops == 0);
    CHECK(c.total_angle_deficit == Approx(4.0 * M_PI).epsilon(1e-12));
    CHECK(c.two_pi_chi == Approx(4.0 * M_PI).epsilon(1e-15));
    // Each corner has three right angles, so a deficit of π/2, whichever way the diagonals go.
    CHECK(c.area == Approx(6.0).epsilon(1e-12));
    CHECK(c.volume == Approx(1.0).epsilon(1e-12));
    REQUIRE(c.has_hull); // the cube is its own hull
    CHECK(c.hull_area == Approx(6.0).epsilon(1e-9));
    CHECK(c.hull_volume == Approx(1.0).epsilon(1e-9));
    Mesh t;
    t.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    t.indices = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    const MeshAnalysis a = analyse(t);
    CHECK(a.vertices == 4);
    CHECK(a.edges == 6);
    CHECK(a.faces == 4);
    CHECK(a.euler == 2);
    CHECK(a.oriented);
    CHECK(a.total_angle_deficit == Approx(4.0 * M_PI).epsilon(1e-12)); // π at each vertex
    CHECK(a.curvature_min == Approx(a.curvature_max).epsilon(1e-6));   // a regular solid
}

TEST_CASE("mesh analysis: a torus has chi 0 and genus 1, a sphere curvature 1/r^2", "[geometry]") {
    const MeshAnalysis t = analyse(torus(24, 12));
    CHECK(t.vertices == 24 * 12);
    CHECK(t.edges == 3 * 24 * 12);
    CHECK(t.faces == 2 * 24 * 12);
    CHECK(t.euler == 0);
    CHECK(t.genus == 1);
    CHECK(std::abs(t.total_angle_deficit) < 1e-9);
    // The torus's outer ring curves like a sphere (K > 0), its inner ring like a saddle.
    CHECK(t.curvature_max > 0.0);
    CHECK(t.curvature_min < 0.0);
    const MeshAnalysis s = analyse(sphere(4, 2.0f));
    CHECK(s.euler == 2);
    CHECK(s.genus == 0);
    CHECK(s.total_angle_deficit == Approx(4.0 * M_PI).epsilon(1e-9));
    CHECK(s.curvature_mean == Approx(0.25).epsilon(0.01)); // 1 / r²
    CHECK(s.area == Approx(4.0 * M_PI * 4.0).epsilon(0.01));
    // Convex: its hull is itself; the torus's hull holds more than the torus.
    CHECK(s.volume == Approx(4.0 / 3.0 * M_PI * 8.0).epsilon(0.01));
    CHECK(s.hull_volume == Approx(s.volume).epsilon(1e-6));
    CHECK(t.hull_volume > 1.5 * t.volume);
    // Pappus: 2π²Rr², which a fine torus's inscribed polygons approach from below.
    const MeshAnalysis fine = analyse(torus(192, 96));
    CHECK(fine.volume < 2.0 * M_PI * M_PI * 2.0 * 0.25);
    CHECK(fine.volume == Approx(2.0 * M_PI * M_PI * 2.0 * 0.25).epsilon(1e-3));
}

TEST_CASE("mesh analysis: boundaries, components, welding", "[geometry]") {
    Mesh square;
    square.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    square.quad(0, 1, 2, 3);
    const MeshAnalysis q = analyse(square);
    CHECK(q.boundary_loops == 1);
    CHECK(q.boundary_edges == 4);
    CHECK(q.euler == 1);
    CHECK(q.genus == 0);
    CHECK(q.interior_vertices == 0);
    // Descartes with the boundary's turning: π − π/2 at each corner, 2π = 2πχ.
    CHECK(q.total_angle_deficit == Approx(2.0 * M_PI).epsilon(1e-12));
    CHECK(q.volume == -1.0); // open
    CHECK_FALSE(q.has_hull);
    CHECK(q.hull_error == "the vertices are coplanar");
    Mesh triangle;
    triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    triangle.indices = {0, 1, 2};
    CHECK(analyse(triangle).hull_error == "fewer than four vertices");
    // Two cubes apart: two components, chi 4.
    Mesh two = cube();
    const Mesh other = cube(glm::vec3(3.0f, 0.0f, 0.0f));
    for (uint32_t i : other.indices) two.indices.push_back(i + 8);
    two.positions.insert(two.positions.end(), other.positions.begin(), other.positions.end());
    const MeshAnalysis d = analyse(two);
    CHECK(d.components == 2);
    CHECK(d.euler == 4);
    CHECK(d.genus == 0);
    // A cube stored as 36 corners of their own (as an STL file is) welds to the same 8.
    Mesh soup;
    const Mesh c = cube();
    for (uint32_t i : c.indices) {
        soup.indices.push_back(uint32_t(soup.positions.size()));
        soup.positions.push_back(c.positions[i]);
    }
    const MeshAnalysis w = analyse(soup);
    CHECK(w.input_vertices == 36);
    CHECK(w.vertices == 8);
    CHECK(w.edges == 18);
    CHECK(w.euler == 2);
    CHECK(w.oriented);
}

TEST_CASE("mesh analysis: non-manifold edges and vertices, and a flipped face", "[geometry]") {
    Mesh fin; // three triangles on one edge
    fin.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
    fin.indices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
    const MeshAnalysis f = analyse(fin);
    CHECK(f.nonmanifold_edges == 1);
    CHECK_FALSE(f.manifold);
    CHECK(f.genus == -1);
    Mesh bowtie; // two triangles that share only a vertex
    bowtie.positions = {{0, 0, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}};
    bowtie.indices = {0, 2, 1, 0, 3, 4};
    const MeshAnalysis b = analyse(bowtie);
    CHECK(b.nonmanifold_edges == 0);
    CHECK(b.nonmanifold_vertices == 1);
    CHECK_FALSE(b.manifold);
    Mesh flipped = cube();
    std::swap(flipped.indices[1], flipped.indices[2]);
    const MeshAnalysis o = analyse(flipped);
    CHECK(o.manifold);
    CHECK_FALSE(o.oriented);
    CHECK(o.genus == -1);
    CHECK(o.euler == 2);
    Mesh degenerate = cube();
    degenerate.indices.insert(degenerate.indices.end(), {0, 0, 1});
    CHECK(analyse(degenerate).degenerate_faces == 1);
    CHECK(analyse(degenerate).faces == 12);
}

TEST_CASE("mesh analysis: each vertex's curvature approaches the torus's closed form", "[geometry]") {
    // K = cos v / (r (R + r cos v)) at tube angle v (R = 2, r = 0.5); the angle deficit's
    // error falls as the square of the edge length.
    double worst[2] = {0.0, 0.0};
    const uint32_t sizes[2][2] = {{48, 24}, {96, 48}};
    for (int s = 0; s < 2; ++s) {
        const uint32_t n = sizes[s][0], m = sizes[s][1];
        const Mesh t = torus(n, m);
        std::vector<double> k;
        const MeshAnalysis a = analyse_mesh(t.positions, t.indices, &k);
        REQUIRE(k.size() == t.positions.size());
        CHECK_FALSE(a.has_hull); // not computed alongside the curvature
        for (uint32_t i = 0; i < n; ++i)
            for (uint32_t j = 0; j < m; ++j) {
                const double v = 2.0 * M_PI * j / m;
                const double exact = std::cos(v) / (0.5 * (2.0 + 0.5 * std::cos(v)));
                // relative to the largest |K|, 1 / (r (R - r)) = 4/3
                worst[s] = std::max(worst[s], std::abs(k[i * m + j] - exact) / (4.0 / 3.0));
            }
    }
    INFO("worst error over max |K|: " << worst[0] << " (48 x 24), " << worst[1] << " (96 x 48)");
    CHECK(worst[0] < 0.0045); // 0.0037 measured
    CHECK(worst[1] < 0.0012); // 0.00097 measured
    CHECK(worst[1] < 0.3 * worst[0]); // second order: halving the edges quarters it

    // A boundary vertex has none.
    const Mesh square = [] {
        Mesh q;
        q.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
        q.quad(0, 1, 2, 3);
        return q;
    }();
    std::vector<double> flat;
    analyse_mesh(square.positions, square.indices, &flat);
    REQUIRE(flat.size() == 4);
    for (double v : flat) CHECK(std::isnan(v));
}

TEST_CASE("mesh analysis: mean curvature by the cotangent formula, against the sphere and torus", "[geometry]") {
    // A sphere of radius 2: H = 1/2 at every vertex, positive (it bends away from its
    // outward normals).
    const Mesh s = sphere(4, 2.0f);
    std::vector<double> h;
    const MeshAnalysis a = analyse_mesh(s.positions, s.indices, nullptr, &h);
    REQUIRE(h.size() == s.positions.size());
    double worst = 0.0;
    for (double v : h) worst = std::max(worst, std::abs(v - 0.5) / 0.5);
    INFO("sphere: H from " << a.mean_curvature_min << " to " << a.mean_curvature_max << ", worst "
                           << worst << " relative");
    // Measured: 4.9e-5 over the mixed Voronoi area; 0.145 (at the icosahedron's valence-5
    // vertices) over a third of the area around each vertex, which was tried first.
    CHECK(worst < 1e-4);
    CHECK(a.mean_curvature_mean == Approx(0.5).epsilon(1e-4));
    // Turned inside out, the same magnitude with the sign flipped.
    Mesh inside = s;
    for (size_t t = 0; t < inside.indices.size(); t += 3) std::swap(inside.indices[t + 1], inside.indices[t + 2]);
    const MeshAnalysis b = analyse_mesh(inside.positions, inside.indices, nullptr, &h);
    CHECK(b.mean_curvature_mean == Approx(-a.mean_curvature_mean).epsilon(1e-9));

    // The torus (R = 2, r = 0.5): H = (1/r + cos v / (R + r cos v)) / 2 at tube angle v, from
    // 1.2 on the outer equator to 2/3 on the inner; second order in the edge length.
    double err[2] = {0.0, 0.0};
    const uint32_t sizes[2][2] = {{48, 24}, {96, 48}};
    for (int k = 0; k < 2; ++k) {
        const uint32_t n = sizes[k][0], m = sizes[k][1];
        const Mesh t = torus(n, m);
        analyse_mesh(t.positions, t.indices, nullptr, &h);
        // The grid's quads wind inward here: compare magnitudes' signs consistently.
        const double sign = h[0] < 0.0 ? -1.0 : 1.0;
        for (uint32_t i = 0; i < n; ++i)
            for (uint32_t j = 0; j < m; ++j) {
                const double v = 2.0 * M_PI * j / m;
                const double exact = 0.5 * (1.0 / 0.5 + std::cos(v) / (2.0 + 0.5 * std::cos(v)));
                err[k] = std::max(err[k], std::abs(sign * h[i * m + j] - exact) / 1.2);
            }
    }
    INFO("torus: worst error over max H: " << err[0] << " (48 x 24), " << err[1] << " (96 x 48)");
    CHECK(err[0] < 0.003); // 0.0022 measured, and 0.00056 at 96 x 48
    CHECK(err[1] < 0.3 * err[0]);

    // A flat grid's interior vertices: 0.
    Mesh grid;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) grid.positions.emplace_back(float(x), float(y) * 0.7f, 0.0f);
    for (uint32_t y = 0; y < 3; ++y)
        for (uint32_t x = 0; x < 3; ++x) grid.quad(4 * y + x, 4 * y + x + 1, 4 * (y + 1) + x + 1, 4 * (y + 1) + x);
    const MeshAnalysis g = analyse_mesh(grid.positions, grid.indices, nullptr, &h);
    CHECK(g.interior_vertices == 4);
    CHECK(std::abs(g.mean_curvature_max) < 1e-9);
    CHECK(std::abs(g.mean_curvature_min) < 1e-9);
}
