#include "shared/math/intersect.h"
#include "shared/math/sampling.h"

#include <catch2/catch.hpp>

#include <random>

using namespace lantern::shader;

TEST_CASE("triangle hit: distance and barycentrics (Embree's convention)") {
    vec3 v0(0, 0, 5), v1(1, 0, 5), v2(0, 1, 5);
    float t, u, v;
    REQUIRE(intersect_triangle(vec3(0.25f, 0.5f, 0), vec3(0, 0, 1), v0, v1, v2, 100.0f, t, u, v));
    CHECK(t == Approx(5.0f));
    CHECK(u == Approx(0.25f)); // weight of v1
    CHECK(v == Approx(0.5f));  // weight of v2
    CHECK_FALSE(intersect_triangle(vec3(0.75f, 0.75f, 0), vec3(0, 0, 1), v0, v1, v2, 100.0f, t, u, v));
    CHECK_FALSE(intersect_triangle(vec3(0.2f, 0.2f, 0), vec3(0, 0, -1), v0, v1, v2, 100.0f, t, u, v));
    CHECK_FALSE(intersect_triangle(vec3(0.2f, 0.2f, 0), vec3(0, 0, 1), v0, v1, v2, 4.0f, t, u, v));
    // both windings hit
    CHECK(intersect_triangle(vec3(0.2f, 0.2f, 0), vec3(0, 0, 1), v0, v2, v1, 100.0f, t, u, v));
}

TEST_CASE("no ray leaks through the shared edges of a triangle fan (watertight)") {
    // Eight triangles around a centre vertex in a tilted plane, at an awkward offset; rays
    // from the front aim at points on the shared inner edges and at the centre vertex.
    // (A planar fan has no silhouette edges, so every miss would be a leak.)
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> uni(0.0f, 1.0f);
    vec3 centre(0.3f, -1.7f, 12.25f);
    vec3 ax = normalize(vec3(1.0f, 0.2f, 0.3f));
    vec3 normal = normalize(cross(ax, vec3(0.1f, 1.0f, -0.4f)));
    vec3 ay = cross(normal, ax);
    vec3 ring[8];
    for (int i = 0; i < 8; ++i) {
        float a = float(i) * TWO_PI / 8.0f + 0.1f;
        ring[i] = centre + 3.0f * cos(a) * ax + 2.0f * sin(a) * ay;
    }
    int misses = 0;
    const int rays = 20000;
    for (int r = 0; r < rays; ++r) {
        int e = r % 8;
        float s = (r % 97 == 0) ? 0.0f : uni(rng);
        vec3 target = centre + s * (ring[e] - centre);
        vec3 local = sample_cosine_hemisphere(vec2(uni(rng), uni(rng)));
        vec3 origin = target + 20.0f * to_world(local, normal);
        vec3 dir = normalize(target - origin);
        if (abs(dot(dir, normal)) < 1e-3f) continue; // grazing: the plane itself
        bool hit = false;
        for (int i = 0; i < 8 && !hit; ++i) {
            float t, u, v;
            hit = intersect_triangle(origin, dir, centre, ring[i], ring[(i + 1) % 8], 1e30f, t, u, v);
        }
        if (!hit) misses++;
    }
    CHECK(misses == 0);
}

TEST_CASE("sphere intersection from outside, inside, tangent and behind (the notes' traceSphere)") {
    float t;
    REQUIRE(intersect_sphere(vec3(0, 0, -10), vec3(0, 0, 1), vec3(0), 2.0f, 1e30f, t));
    CHECK(t == Approx(8.0f));
    REQUIRE(intersect_sphere(vec3(0.5f, 0, 0), vec3(0, 0, 1), vec3(0), 2.0f, 1e30f, t));
    CHECK(t == Approx(std::sqrt(4.0f - 0.25f)));
    CHECK_FALSE(intersect_sphere(vec3(0, 2.001f, -10), vec3(0, 0, 1), vec3(0), 2.0f, 1e30f, t));
    CHECK_FALSE(intersect_sphere(vec3(0, 0, 10), vec3(0, 0, 1), vec3(0), 2.0f, 1e30f, t));
    CHECK_FALSE(intersect_sphere(vec3(0, 0, -10), vec3(0, 0, 1), vec3(0), 2.0f, 7.9f, t));
    // far away, small sphere: the stable discriminant still finds it precisely
    REQUIRE(intersect_sphere(vec3(0, 0, -1e4f), vec3(0, 0, 1), vec3(0), 0.01f, 1e30f, t));
    CHECK(t == Approx(1e4f - 0.01f).epsilon(1e-6));
}

TEST_CASE("box slab test handles flat boxes and axis-parallel rays") {
    float t;
    vec3 inv = safe_inverse(vec3(0, -1, 0));
    CHECK(intersect_box(vec3(0, 0, 0), vec3(1, 0, 1), vec3(0.5f, 1, 0.5f), inv, 1e30f, t));
    CHECK(t == Approx(1.0f));
    CHECK_FALSE(intersect_box(vec3(0, 0, 0), vec3(1, 0, 1), vec3(1.5f, 1, 0.5f), inv, 1e30f, t));
    CHECK_FALSE(intersect_box(vec3(0, 0, 0), vec3(1, 0, 1), vec3(0.5f, 1, 0.5f), inv, 0.5f, t));
}
