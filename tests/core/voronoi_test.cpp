// The Voronoi texture's cellular noise (shared/math/voronoi.h) against a brute-force search
// over every feature point of the 13³ cells around the point: F1, F2 and the nearest cell
// the same, near cell faces and corners too, and the patterns' values.
#include "shared/math/voronoi.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

using namespace lantern::shader;

namespace {

VoronoiResult brute_force(vec3 p) {
    const ivec3 c = ivec3(floor(p));
    VoronoiResult r;
    r.f1 = r.f2 = 1e30f;
    r.cell = c;
    for (int dz = -6; dz <= 6; ++dz)
        for (int dy = -6; dy <= 6; ++dy)
            for (int dx = -6; dx <= 6; ++dx) {
                const ivec3 cell = c + ivec3(dx, dy, dz);
                const float d = length(voronoi_feature(cell) - p);
                if (d < r.f1) {
                    r.f2 = r.f1;
                    r.f1 = d;
                    r.cell = cell;
                } else if (d < r.f2) {
                    r.f2 = d;
                }
            }
    return r;
}

} // namespace

TEST_CASE("voronoi: F1, F2 and the cell are a brute-force search's", "[voronoi]") {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> coord(-50.0f, 50.0f), near_face(0.0f, 0.02f);
    size_t beyond_ring_one = 0;
    for (int k = 0; k < 4000; ++k) {
        vec3 p(coord(rng), coord(rng), coord(rng));
        if (k % 2) p = floor(p) + vec3(near_face(rng), 1.0f - near_face(rng), near_face(rng));
        const VoronoiResult fast = voronoi(p), slow = brute_force(p);
        INFO("p = (" << p.x << ", " << p.y << ", " << p.z << ")");
        CHECK(fast.f1 == slow.f1);
        CHECK(fast.f2 == slow.f2);
        CHECK(fast.cell == slow.cell);
        const vec3 f = p - floor(p);
        const float margin = std::min({f.x, f.y, f.z, 1.0f - f.x, 1.0f - f.y, 1.0f - f.z});
        if (slow.f2 > 1.0f + margin) ++beyond_ring_one;
    }
    CHECK(beyond_ring_one > 10); // points where the search had to go on past ring 1
    // And points whose second-nearest feature point really is two cells out (found by a
    // search over 3 · 10⁶ random points, 111 of which were such): a search of the 27 cells
    // around them alone would get F2 wrong.
    for (vec3 p : {vec3(-709.99115f, 35.0131836f, -357.578003f), vec3(-964.647217f, 741.009521f, -291.727966f),
                   vec3(667.989746f, 729.38855f, -443.9375f), vec3(-72.0143433f, 928.965454f, 909.171265f),
                   vec3(210.947266f, -345.07428f, -855.990723f), vec3(547.331909f, 731.09375f, 176.17041f)}) {
        const VoronoiResult fast = voronoi(p), slow = brute_force(p);
        CHECK(fast.f1 == slow.f1);
        CHECK(fast.f2 == slow.f2);
        float ring_one_f2 = 1e30f, ring_one_f1 = 1e30f;
        const ivec3 c = ivec3(floor(p));
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const float d = length(voronoi_feature(c + ivec3(dx, dy, dz)) - p);
                    if (d < ring_one_f1) {
                        ring_one_f2 = ring_one_f1;
                        ring_one_f1 = d;
                    } else if (d < ring_one_f2) {
                        ring_one_f2 = d;
                    }
                }
        CHECK(ring_one_f2 > slow.f2);
    }
    // Every feature point lies in its own cell.
    for (int k = 0; k < 1000; ++k) {
        const ivec3 c(int(coord(rng)), int(coord(rng)), int(coord(rng)));
        const vec3 q = voronoi_feature(c);
        CHECK(ivec3(floor(q)) == c);
    }
}

TEST_CASE("voronoi: the patterns mix their colours by F1, F2 - F1 and the cell", "[voronoi]") {
    const vec3 a(0.1f, 0.2f, 0.3f), b(0.9f, 0.8f, 0.7f);
    for (vec3 p : {vec3(0.3f, 0.7f, 0.2f), vec3(-3.5f, 2.25f, 7.75f)}) {
        const VoronoiResult r = voronoi(p);
        const vec3 f1 = voronoi_texture(p, VORONOI_F1, a, b);
        const vec3 borders = voronoi_texture(p, VORONOI_BORDERS, a, b);
        const vec3 cells = voronoi_texture(p, VORONOI_CELLS, a, b);
        CHECK(f1.x == Approx(a.x + (b.x - a.x) * std::min(r.f1, 1.0f)));
        CHECK(borders.y == Approx(a.y + (b.y - a.y) * std::min(r.f2 - r.f1, 1.0f)));
        const vec3 t = voronoi_cell_color(r.cell);
        CHECK(cells.z == Approx(a.z + (b.z - a.z) * t.z));
    }
    // At a feature point F1 is 0: the first colour.
    const vec3 q = voronoi_feature(ivec3(4, -2, 9));
    CHECK(voronoi(q).f1 == 0.0f);
}
