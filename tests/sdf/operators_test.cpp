// The SDF tree's operators against values derived by hand from the notes' definitions
// (union = min, intersection = max, difference = max(a, −b), the notes' smin with blend
// radius k) at points where the children's distances are known exactly, the closed form
// and bounds of that smin, Lipschitz bounds measured by sampling, and the hand-computed
// fields of rounding, onion shells and the notes' repetition.
#include "sdf/evaluate.h"
#include "sdf_test_util.h"

#include "shared/math/sdf_operators.h"

#include <algorithm>
#include <cmath>
#include <random>

using namespace lantern;
using test::random_points;
using test::sdf_object;

namespace {

// Sphere A: radius 1 at the origin, material "m" (0); sphere B: radius 1 at (1, 0, 0),
// material "n" (1). Their distances at p = (x, 0, 0) are |x| − 1 and |x − 1| − 1.
const char* unit_a = R"({"type": "sphere", "radius": 1})";
const char* unit_b =
    R"({"type": "sphere", "radius": 1, "material": "n", "transform": {"translate": [1, 0, 0]}})";

// Two spheres of radius 0.8 at x = ±1, 0.4 apart.
const char* apart_a = R"({"type": "sphere", "radius": 0.8, "transform": {"translate": [-1, 0, 0]}})";
const char* apart_b =
    R"({"type": "sphere", "radius": 0.8, "material": "n", "transform": {"translate": [1, 0, 0]}})";

std::string combine(const std::string& type, const char* a, const char* b,
                    const std::string& extra = "") {
    return R"({"type": ")" + type + R"(", )" + extra + R"("children": [)" + a + ", " + b + "]}";
}

std::string smooth(const std::string& type, const char* a, const char* b, float k) {
    return combine(type, a, b, R"("radius": )" + std::to_string(k) + ", ");
}

// The notes' smin in closed form, derived from its code: with x = (b − a)/k and
// h = (1 + x)/2 on |x| < 1, mix(b, a, h) − k·h(1 − h) = min(a, b) − k(1 − |x|)²/4, that is
// min(a, b) − max(k − |a − b|, 0)² / (4k): at most k/4 below the min (at a = b), equal to
// it once |a − b| ≥ k.
double smin_closed_form(double a, double b, double k) {
    double m = std::max(k - std::abs(a - b), 0.0);
    return std::min(a, b) - m * m / (4.0 * k);
}

// The steepest |f(p) − f(q)| / |p − q| over random pairs a short step apart.
float steepest_slope(const SdfObject& o, float extent, uint32_t seed) {
    std::vector<glm::vec3> ps = random_points(5000, extent, seed),
                           qs = random_points(5000, 0.05f, seed + 1);
    float worst = 0.0f;
    for (size_t i = 0; i < ps.size(); ++i) {
        float slope =
            std::abs(sdf::field(o, ps[i]) - sdf::field(o, ps[i] + qs[i])) / glm::length(qs[i]);
        worst = std::max(worst, slope);
    }
    return worst;
}

} // namespace

TEST_CASE("sdf operators: union, intersection and difference of two spheres at hand-computed points",
          "[sdf]") {
    SdfObject u = sdf_object(combine("union", unit_a, unit_b));
    SdfObject i = sdf_object(combine("intersection", unit_a, unit_b));
    SdfObject d = sdf_object(combine("difference", unit_a, unit_b));
    struct Case {
        glm::vec3 p;
        float union_d, intersection_d, difference_d; // by hand from a and b at p
        uint32_t union_m, intersection_m, difference_m;
    };
    const Case cases[] = {
        // a = −0.5, b = 0.5: inside A only; A − B keeps it.
        {{-0.5f, 0, 0}, -0.5f, 0.5f, -0.5f, 0, 1, 0},
        // a = −1, b = 0: on B's surface, which is the bite's wall of A − B and the lens's.
        {{0, 0, 0}, -1.0f, 0.0f, 0.0f, 0, 1, 1},
        // a = 0.2, b = −0.8: inside B only; 0.8 outside A − B (through B's wall).
        {{1.2f, 0, 0}, -0.8f, 0.2f, 0.8f, 1, 0, 1},
        // a = 1.5, b = 0.5: outside both, nearer B; the union's distance is exact.
        {{2.5f, 0, 0}, 0.5f, 1.5f, 1.5f, 1, 0, 0},
        // a = −0.3, b = −0.7: inside both (the lens); outside A − B by 0.7.
        {{0.7f, 0, 0}, -0.7f, -0.3f, 0.7f, 1, 0, 1},
        // a = b = √(0.5² + 2²) − 1 above the middle.
        {{0.5f, 2, 0}, 1.0615528f, 1.0615528f, 1.0615528f, 0, 0, 0},
    };
    for (const Case& c : cases) {
        INFO("p (" << c.p.x << ", " << c.p.y << ", " << c.p.z << ")");
        uint32_t mu = 99, mi = 99, md = 99;
        CHECK(sdf::field(u, c.p, &mu) == Approx(c.union_d).margin(1e-6));
        CHECK(sdf::field(i, c.p, &mi) == Approx(c.intersection_d).margin(1e-6));
        CHECK(sdf::field(d, c.p, &md) == Approx(c.difference_d).margin(1e-6));
        // The material of the child whose surface the result is ("n" is material 1).
        CHECK(mu == c.union_m);
        CHECK(mi == c.intersection_m);
        CHECK(md == c.difference_m);
    }
    // Difference is not symmetric: B − A at p = (1.2, 0, 0) is inside (max(b, −a) = −0.2).
    SdfObject ba = sdf_object(combine("difference", unit_b, unit_a));
    CHECK(sdf::field(ba, glm::vec3(1.2f, 0, 0)) == Approx(-0.2f).margin(1e-6));
}

TEST_CASE("sdf operators: the notes' smin, in closed form and its bounds", "[sdf]") {
    // Hand values: k = 0.5, a = b = 0.2 → 0.2 − 0.5/4 = 0.075; a = 0.4, b = 0 →
    // 0 − (0.5 − 0.4)²/2 = −0.005; |a − b| = 1 ≥ k → the min.
    CHECK(shader::sdf_smin(0.2f, 0.2f, 0.5f) == Approx(0.075f).margin(1e-6));
    CHECK(shader::sdf_smin(0.4f, 0.0f, 0.5f) == Approx(-0.005f).margin(1e-6));
    CHECK(shader::sdf_smin(0.0f, 0.4f, 0.5f) == Approx(-0.005f).margin(1e-6));
    CHECK(shader::sdf_smin(0.7f, -0.3f, 0.5f) == Approx(-0.3f).margin(1e-6));
    CHECK(shader::sdf_smax(-0.5f, -0.5f, 0.4f) == Approx(-0.4f).margin(1e-6));
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> v(-2.0f, 2.0f), kd(0.01f, 1.0f);
    for (int n = 0; n < 30000; ++n) {
        float a = v(rng), b = n % 10 == 0 ? a : v(rng), k = kd(rng);
        float s = shader::sdf_smin(a, b, k);
        INFO("a " << a << " b " << b << " k " << k);
        REQUIRE(s == Approx(smin_closed_form(a, b, k)).margin(2e-6));
        REQUIRE(s <= std::min(a, b) + 1e-6f);
        REQUIRE(s >= std::min(a, b) - k / 4 - 1e-6f);
        if (a == b) REQUIRE(s == Approx(a - k / 4).margin(1e-6)); // the bound is reached
        if (std::abs(a - b) >= k) REQUIRE(s == std::min(a, b));
        REQUIRE(shader::sdf_smin(b, a, k) == Approx(s).margin(1e-6)); // symmetric
        REQUIRE(shader::sdf_smax(a, b, k) == Approx(-smin_closed_form(-a, -b, k)).margin(2e-6));
    }
}

TEST_CASE("sdf operators: smooth union, intersection and difference of spheres at hand-computed points",
          "[sdf]") {
    // Spheres of radius 0.8 at x = ±1, k = 0.5 (closed form: min − max(k − |a − b|, 0)²/4k).
    SdfObject su = sdf_object(smooth("smooth_union", apart_a, apart_b, 0.5f));
    CHECK(sdf::field(su, glm::vec3(0, 0, 0)) == Approx(0.075f).margin(1e-6));      // a = b = 0.2
    CHECK(sdf::field(su, glm::vec3(0, 0.5f, 0)) == Approx(0.19303399f).margin(1e-6)); // a = b = √1.25 − 0.8
    CHECK(sdf::field(su, glm::vec3(0, 0.9f, 0)) == Approx(0.42036240f).margin(1e-6)); // a = b = √1.81 − 0.8
    CHECK(sdf::field(su, glm::vec3(0.2f, 0, 0)) == Approx(-0.005f).margin(1e-6));   // a = 0.4, b = 0
    CHECK(sdf::field(su, glm::vec3(0.5f, 0, 0)) == Approx(-0.3f).margin(1e-6));     // |a − b| = 1 ≥ k
    CHECK(sdf::field(su, glm::vec3(-1.9f, 0, 0)) == Approx(0.1f).margin(1e-6));     // far side of A
    // With k = 1 the blend bridges the 0.4 gap: at the origin 0.2 − 1/4 = −0.05, and on the
    // y axis the surface is where √(1 + y²) − 0.8 = 1/4, at y = √(1.05² − 1) = 0.3201562.
    SdfObject bridge = sdf_object(smooth("smooth_union", apart_a, apart_b, 1.0f));
    CHECK(sdf::field(bridge, glm::vec3(0, 0, 0)) == Approx(-0.05f).margin(1e-6));
    CHECK(sdf::field(bridge, glm::vec3(0, 0.3201562f, 0)) == Approx(0.0f).margin(1e-6));
    CHECK(sdf::field(bridge, glm::vec3(0, 0.31f, 0)) < 0.0f);
    CHECK(sdf::field(bridge, glm::vec3(0, 0.33f, 0)) > 0.0f);

    // Unit spheres at 0 and (1, 0, 0), k = 0.4: smax = max + max(k − |a − b|, 0)²/4k.
    SdfObject si = sdf_object(smooth("smooth_intersection", unit_a, unit_b, 0.4f));
    CHECK(sdf::field(si, glm::vec3(0.5f, 0, 0)) == Approx(-0.4f).margin(1e-6)); // a = b = −0.5
    CHECK(sdf::field(si, glm::vec3(0, 0, 0)) == Approx(0.0f).margin(1e-6));     // |a − b| = 1
    // At the lens's rim the sharp intersection is inside (a = b = √0.89 − 1 = −0.0566019);
    // the smooth one rounds the rim off and leaves the point 0.0433981 outside.
    CHECK(sdf::field(si, glm::vec3(0.5f, 0.8f, 0)) == Approx(0.04339812f).margin(1e-6));
    // A − B smoothly: smax(a, −b); at the rim a = −0.0566019, −b = 0.0566019:
    // 0.0566019 + (0.4 − 0.1132038)²/1.6 = 0.1080094.
    SdfObject sd = sdf_object(smooth("smooth_difference", unit_a, unit_b, 0.4f));
    CHECK(sdf::field(sd, glm::vec3(0.5f, 0.8f, 0)) == Approx(0.10800943f).margin(1e-6));
    CHECK(sdf::field(sd, glm::vec3(0, 0, 0)) == Approx(0.0f).margin(1e-6));     // a = −1, −b = 0
    CHECK(sdf::field(sd, glm::vec3(-0.2f, 0, 0)) == Approx(-0.2f).margin(1e-6)); // a = −0.8, −b = −0.2
}

TEST_CASE("sdf operators: smooth blends of a sphere and a box stay within their bounds", "[sdf]") {
    // The bounds the closed form gives, through the tree (children evaluated separately).
    const char* sphere =
        R"({"type": "sphere", "radius": 0.7, "transform": {"translate": [-0.4, 0, 0]}})";
    const char* box =
        R"({"type": "box", "half_size": [0.5, 0.6, 0.4], "material": "n", "transform": {"translate": [0.3, 0.1, 0]}})";
    SdfObject a = sdf_object(sphere), b = sdf_object(box);
    const float k = 0.3f;
    SdfObject su = sdf_object(smooth("smooth_union", sphere, box, k));
    SdfObject si = sdf_object(smooth("smooth_intersection", sphere, box, k));
    SdfObject sd = sdf_object(smooth("smooth_difference", sphere, box, k));
    for (glm::vec3 p : random_points(10000, 2.0f, 6)) {
        float fa = sdf::field(a, p), fb = sdf::field(b, p);
        float u = sdf::field(su, p), i = sdf::field(si, p), d = sdf::field(sd, p);
        CHECK(u <= std::min(fa, fb) + 1e-6f);
        CHECK(u >= std::min(fa, fb) - k / 4 - 1e-6f);
        CHECK(i >= std::max(fa, fb) - 1e-6f);
        CHECK(i <= std::max(fa, fb) + k / 4 + 1e-6f);
        CHECK(d >= std::max(fa, -fb) - 1e-6f);
        CHECK(d <= std::max(fa, -fb) + k / 4 + 1e-6f);
    }
}

TEST_CASE("sdf operators: every combination, sharp or smooth, is 1-Lipschitz (sampled slopes)",
          "[sdf]") {
    // min, max and negation keep a Lipschitz constant of 1, and so does smin: its partial
    // derivatives are h and 1 − h, a convex combination of the children's gradients. The
    // sampled slope must stay at 1 (a march may step by the field) and reach it (a real
    // distance grows at rate 1 away from the surface).
    const char* sphere =
        R"({"type": "sphere", "radius": 0.7, "transform": {"translate": [-0.4, 0, 0]}})";
    const char* box =
        R"({"type": "box", "half_size": [0.5, 0.6, 0.4], "material": "n", "transform": {"translate": [0.3, 0.1, 0]}})";
    const std::string nodes[] = {
        combine("union", sphere, box),
        combine("intersection", sphere, box),
        combine("difference", sphere, box),
        smooth("smooth_union", sphere, box, 0.3f),
        smooth("smooth_intersection", sphere, box, 0.3f),
        smooth("smooth_difference", sphere, box, 0.3f),
        smooth("smooth_union", apart_a, apart_b, 1.0f),
    };
    for (const std::string& node : nodes) {
        SdfObject o = sdf_object(node);
        INFO(node);
        CHECK(o.lipschitz == 1.0f);
        float worst = steepest_slope(o, 2.0f, 21);
        INFO("steepest sampled slope " << worst);
        CHECK(worst <= 1.0f + 1e-3f);
        CHECK(worst > 0.99f);
    }
}

TEST_CASE("sdf operators: rounding and onion shells at hand-computed points", "[sdf]") {
    // A box of half-size 0.5 rounded by 0.1 is the box swept by a ball of radius 0.1, so
    // outside, its distance is the box's minus 0.1.
    SdfObject rounded = sdf_object(
        R"({"type": "round", "radius": 0.1, "child": {"type": "box", "half_size": [0.5, 0.5, 0.5]}})");
    CHECK(sdf::field(rounded, glm::vec3(0.8f, 0, 0)) == Approx(0.2f).margin(1e-6));
    CHECK(sdf::field(rounded, glm::vec3(0.8f, 0.8f, 0)) == Approx(0.32426407f).margin(1e-6)); // √0.18 − 0.1
    CHECK(sdf::field(rounded, glm::vec3(0, 0, 0)) == Approx(-0.6f).margin(1e-6));
    // The corner moves out along the diagonal by 0.1: its surface at (0.5 + 0.1/√3)·(1, 1, 1).
    CHECK(sdf::field(rounded, glm::vec3(0.55773503f)) == Approx(0.0f).margin(1e-6));
    // A shell of thickness 0.1 about the box's surface: hollow inside.
    SdfObject onion = sdf_object(
        R"({"type": "onion", "thickness": 0.05, "child": {"type": "box", "half_size": [0.5, 0.5, 0.5]}})");
    CHECK(sdf::field(onion, glm::vec3(0, 0, 0)) == Approx(0.45f).margin(1e-6));  // in the hollow
    CHECK(sdf::field(onion, glm::vec3(0.44f, 0, 0)) == Approx(0.01f).margin(1e-6));
    CHECK(sdf::field(onion, glm::vec3(0.5f, 0, 0)) == Approx(-0.05f).margin(1e-6)); // mid-shell
    CHECK(sdf::field(onion, glm::vec3(0.52f, 0, 0)) == Approx(-0.03f).margin(1e-6));
    CHECK(sdf::field(onion, glm::vec3(0.6f, 0, 0)) == Approx(0.05f).margin(1e-6));
}

TEST_CASE("sdf operators: the notes' repetition at hand-computed points", "[sdf]") {
    // Copies of a box of half-size 0.5 every 2 along x and every 3 along z; along the x axis
    // the field is |x − nearest copy's centre| − 0.5.
    SdfObject grid = sdf_object(
        R"({"type": "repeat", "period": [2, 0, 3], "child": {"type": "box", "half_size": [0.5, 0.5, 0.5]}})",
        R"("bounds": {"min": [-200, -1, -200], "max": [200, 1, 200]}, )");
    struct Case {
        glm::vec3 p;
        float d;
    };
    const Case grid_cases[] = {
        {{2.3f, 0, 0}, -0.2f},    // copy at 2
        {{-2.7f, 0, 0}, 0.2f},    // copy at −2 (a truncating fmod would say 2.2)
        {{-5.9f, 0, 0}, -0.4f},   // copy at −6
        {{1.0f, 0, 0}, 0.5f},     // half-way between copies
        {{101.25f, 0, 0}, 0.25f}, // copy at 102
        {{0, 0, 4.0f}, 0.5f},     // copy at z = 3
        {{0, 0, -4.4f}, 0.9f},    // copy at z = −3
        {{0, 4.0f, 0}, 3.5f},     // y has no period: a single copy
    };
    for (const Case& c : grid_cases) {
        INFO("p (" << c.p.x << ", " << c.p.y << ", " << c.p.z << ")");
        CHECK(sdf::field(grid, c.p) == Approx(c.d).margin(2e-5));
    }
    // Bounded repetition: copies at x = −4, −2, ..., 4; beyond, the last copy's field.
    SdfObject limited = sdf_object(
        R"({"type": "repeat_limited", "period": [2, 0, 0], "copies": [2, 0, 0], "child": {"type": "box", "half_size": [0.5, 0.5, 0.5]}})");
    const Case limited_cases[] = {
        {{0.9f, 0, 0}, 0.4f},  {{1.1f, 0, 0}, 0.4f},   {{5.1f, 0, 0}, 0.6f},
        {{6.0f, 0, 0}, 1.5f},  {{-4.7f, 0, 0}, 0.2f},  {{-7.0f, 0, 0}, 2.5f},
        {{3.8f, 0, 0}, -0.3f}, {{0, 0, 2.0f}, 1.5f},
    };
    for (const Case& c : limited_cases) {
        INFO("p (" << c.p.x << ", " << c.p.y << ", " << c.p.z << ")");
        CHECK(sdf::field(limited, c.p) == Approx(c.d).margin(1e-6));
    }
    CHECK(limited.bounds_min.x == Approx(-4.5f));
    CHECK(limited.bounds_max.x == Approx(4.5f));
}

TEST_CASE("sdf operators: distorted fields change no faster than their Lipschitz factor", "[sdf]") {
    struct Distortion {
        std::string node;
        float factor; // by hand: 1 + |k|·reach, or 1 + 3·amplitude·frequency
    };
    const Distortion distortions[] = {
        // Twist by 1.5 rad per unit of y; the box reaches √(0.6² + 0.6²) from the y axis.
        {R"({"type": "twist", "rate": 1.5, "child": {"type": "box", "half_size": [0.6, 1.5, 0.6]}})",
         1.0f + 1.5f * 0.84852814f},
        // Bend by 0.8 rad per unit of x; the box's corners are √2.5 from the origin.
        {R"({"type": "bend", "rate": 0.8, "child": {"type": "box", "half_size": [1.5, 0.3, 0.4]}})",
         1.0f + 0.8f * 1.58113883f},
        // Noise of amplitude 0.1 at frequency 4, whose gradient is below 3 (noise_test).
        {R"({"type": "displace", "amplitude": 0.1, "frequency": 4, "child": {"type": "sphere", "radius": 1}})",
         1.0f + 3.0f * 0.1f * 4.0f},
    };
    for (const Distortion& dist : distortions) {
        SdfObject o = sdf_object(dist.node);
        INFO(dist.node << ": lipschitz " << o.lipschitz);
        CHECK(o.lipschitz == Approx(dist.factor).epsilon(1e-5));
        float worst = steepest_slope(o, 2.0f, 9);
        INFO("steepest sampled slope " << worst);
        CHECK(worst <= o.lipschitz * 1.001f);
        CHECK(worst > 1.0f); // distorted: steeper than a distance somewhere
        // What the march relies on: from a point outside, no step of up to the safe
        // distance in any direction reaches the inside.
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        int overshoots = 0, tried = 0;
        for (glm::vec3 p : random_points(2000, 2.5f, 12)) {
            float s = sdf::safe_distance(o, p);
            if (!(s > 0.0f)) continue;
            ++tried;
            glm::vec3 dir = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(1e-4f));
            for (int j = 1; j <= 16; ++j)
                if (sdf::field(o, p + dir * (s * float(j) / 16.0f)) < -1e-5f) {
                    ++overshoots;
                    break;
                }
        }
        CHECK(tried > 500);
        CHECK(overshoots == 0);
    }
}
