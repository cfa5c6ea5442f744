// Implicit surfaces traced directly (shaders/shared/geometry/implicit_trace.h), in C++: a
// single ball of each field against the closed form of its sphere, a ten-ball field against
// a dense march along each ray (the first crossing, not a later one), rays that start
// inside, the interval bound against sampled values, and the scene plumbing ("render":
// "trace" keeps the shape out of the tessellation and in the flat scene as a PRIM_CSG).
#include "geometry/implicit_polygonise.h"
#include "render/flat_scene.h"
#include "scene/loader.h"
#include "scene/scene_test_util.h"
#include "shared/data/sdf_hit.h"
#include "shared/geometry/implicit_field.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <sstream>

using namespace lantern;
using namespace lantern::shader;

namespace {

struct TraceContext {
    const GpuTriangleShading* shading;
#include "shared/integrators/csg.h"
};

// The flat scene's one PRIM_CSG primitive.
GpuPrimitive traced_primitive(const FlatScene& flat) {
    for (const GpuPrimitive& p : flat.primitives)
        if (prim_kind(p) == PRIM_CSG) return p;
    FAIL("no PRIM_CSG primitive");
    return {};
}

Scene scene_of(const std::string& implicit_shape) {
    return load_scene_json(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "background": [1, 1, 1], "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
      "shapes": [)" + implicit_shape + "]}",
                           "trace.json", ".");
}

// The radius at which one ball's field (strength a, radius b) equals T, in double.
double single_ball_radius(uint32_t field, double a, double b, double T) {
    if (field == IMPLICIT_BLOBBY) return b * std::sqrt(std::log(a / T));
    auto F = [&](double r) {
        double q = r * r / (b * b);
        if (r >= b) return 0.0;
        if (field == IMPLICIT_METABALLS)
            return 9.0 * q < 1.0 ? a * (1.0 - 3.0 * q) : 1.5 * a * (1.0 - r / b) * (1.0 - r / b);
        return a * (1.0 - 4.0 / 9.0 * q * q * q + 17.0 / 9.0 * q * q - 22.0 / 9.0 * q);
    };
    double lo = 0.0, hi = b; // F falls from a to 0
    for (int i = 0; i < 200; ++i) {
        double m = 0.5 * (lo + hi);
        (F(m) >= T ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
}

struct Rays {
    std::mt19937 rng{11};
    std::uniform_real_distribution<float> u{-1.0f, 1.0f};
    glm::vec3 in_ball(float radius) {
        glm::vec3 s;
        do {
            s = glm::vec3(u(rng), u(rng), u(rng));
        } while (glm::dot(s, s) > 1.0f || glm::dot(s, s) < 1e-4f);
        return radius * s;
    }
};

} // namespace

TEST_CASE("implicit trace: one ball of each field hits its sphere where the closed form does",
          "[implicit]") {
    struct Case {
        const char* field;
        uint32_t kind;
    };
    for (Case c : {Case{"metaballs", IMPLICIT_METABALLS}, Case{"soft_objects", IMPLICIT_SOFT_OBJECTS},
                   Case{"blobby", IMPLICIT_BLOBBY}}) {
        const glm::vec3 centre(0.3f, -0.2f, 0.1f);
        const float a = 1.3f, b = 0.8f, T = 0.45f;
        std::ostringstream shape;
        shape << R"({"type": "implicit", "render": "trace", "material": "m", "field": ")" << c.field
              << R"(", "threshold": )" << T << R"(, "balls": [{"center": [0.3, -0.2, 0.1], "strength": )"
              << a << R"(, "radius": )" << b << "}]}";
        Scene scene = scene_of(shape.str());
        REQUIRE(scene.implicit_surfaces.size() == 1);
        REQUIRE(scene.implicit_surfaces[0].traced);
        FlatScene flat = flatten_scene(scene);
        TraceContext ctx{flat.shading.data()};
        const GpuPrimitive prim = traced_primitive(flat);
        const float R = float(single_ball_radius(c.kind, a, b, T));
        Rays rays;
        int hits = 0, wrong = 0, normals_off = 0, from_inside = 0;
        float worst = 0.0f;
        for (int r = 0; r < 3000; ++r) {
            // From outside towards a point near the sphere, or (every fourth ray) from inside.
            const bool inside = r % 4 == 0;
            const glm::vec3 o = centre + (inside ? rays.in_ball(0.9f * R) : 3.0f * glm::normalize(rays.in_ball(1.0f)));
            const glm::vec3 d = glm::normalize(centre + rays.in_ball(1.3f * R) - o);
            // The closed form: |o + t d - centre| = R (in double: it is ill-conditioned near
            // grazing rays).
            const glm::dvec3 oc = glm::dvec3(o) - glm::dvec3(centre), dd = glm::dvec3(d);
            const double bq = glm::dot(oc, dd), cq = glm::dot(oc, oc) - double(R) * R, disc = bq * bq - cq;
            const bool expect = disc > 1e-4 * R * R && (inside || -bq - std::sqrt(disc) > 0.0);
            const float t_expect = float(inside ? -bq + std::sqrt(std::max(disc, 0.0))
                                                : -bq - std::sqrt(std::max(disc, 0.0)));
            float t = 0, u = 0, v = 0;
            const bool hit = ctx.csg_intersect_primitive(prim, o, d, 1e30f, t, u, v);
            if (disc > -1e-4 * R * R && disc < 1e-4 * R * R) continue; // grazing: either
            if (hit != expect) {
                ++wrong;
                continue;
            }
            if (!hit) continue;
            ++hits;
            if (inside) ++from_inside;
            worst = std::max(worst, std::abs(glm::length(o + t * d - centre) - R));
            const glm::vec3 n = glm::normalize(o + t_expect * d - centre);
            if (glm::dot(sdf_decode_normal(u), n) < 0.9999f) ++normals_off;
            CHECK(uint32_t(v) == 0u);
        }
        INFO(c.field << ": sphere radius " << R << ", " << hits << " hits (" << from_inside
                     << " from inside), " << wrong << " wrong, hits off the sphere by up to " << worst
                     << ", " << normals_off << " normals off");
        CHECK(hits > 1500);
        CHECK(from_inside > 500);
        CHECK(wrong == 0);
        // Measured: up to 3.9e-7 (float rounding of the field near T).
        CHECK(worst < 1e-6f);
        CHECK(normals_off == 0);
    }
}

TEST_CASE("implicit trace: many balls' first crossing, as a dense march finds it", "[implicit]") {
    Scene scene = load_scene_file(test::source_path("scenes/geometry/metaballs.json"));
    REQUIRE(!scene.implicit_surfaces.empty());
    ImplicitSurface surface = scene.implicit_surfaces[0];
    surface.traced = true;
    scene.implicit_surfaces = {surface};
    scene.meshes.clear();
    FlatScene flat = flatten_scene(scene);
    TraceContext ctx{flat.shading.data()};
    const GpuPrimitive prim = traced_primitive(flat);
    const ImplicitPlan plan = plan_implicit(surface);
    const glm::vec3 middle(0.1f, 0.9f, 0.0f);
    Rays rays;
    const int samples = 20000;
    int hits = 0, disagreements = 0, off_surface = 0;
    for (int r = 0; r < 1500; ++r) {
        const glm::vec3 o = middle + 4.0f * glm::normalize(rays.in_ball(1.0f));
        const glm::vec3 d = glm::normalize(middle + rays.in_ball(1.6f) - o);
        float t = 0, u = 0, v = 0;
        const bool hit = ctx.csg_intersect_primitive(prim, o, d, 1e30f, t, u, v);
        const float span = 8.0f, step = span / samples;
        int first = -1;
        for (int i = 1; i <= samples && first < 0; ++i)
            if (implicit_field_at(plan, o + (i * step) * d) >= surface.threshold) first = i;
        if (hit != (first >= 0)) {
            // A touch thinner than the march's step: the field is T there.
            if (!(hit && std::abs(implicit_field_at(plan, o + t * d) - surface.threshold) < 1e-4f))
                ++disagreements;
            continue;
        }
        if (!hit) continue;
        ++hits;
        if (!(t >= (first - 1) * step - 1e-5f && t <= first * step + 1e-5f)) ++disagreements;
        if (std::abs(implicit_field_at(plan, o + t * d) - surface.threshold) > 1e-5f) ++off_surface;
    }
    INFO(hits << " hits; " << disagreements << " disagree with the march, " << off_surface
              << " off the surface");
    CHECK(hits > 300);
    CHECK(disagreements == 0);
    CHECK(off_surface == 0);
}

TEST_CASE("implicit trace: the interval bound holds the field over random segments", "[implicit]") {
    Scene scene = load_scene_file(test::source_path("scenes/geometry/metaballs.json"));
    for (ImplicitSurface surface : scene.implicit_surfaces) {
        Scene one = scene;
        one.meshes.clear();
        surface.traced = true;
        one.implicit_surfaces = {surface};
        FlatScene flat = flatten_scene(one);
        TraceContext ctx{flat.shading.data()};
        const GpuPrimitive prim = traced_primitive(flat);
        const uint32_t first = floatBitsToUint(prim.p2.x) & ~CSG_BITS;
        const uint32_t count = floatBitsToUint(prim.p2.y) & ~CSG_BITS;
        glm::vec3 lo, hi;
        implicit_bounds(surface, lo, hi);
        const glm::vec3 mid = 0.5f * (lo + hi);
        Rays rays;
        int straddles = 0, broken = 0;
        for (int s = 0; s < 2000; ++s) {
            const glm::vec3 o = mid + rays.in_ball(0.3f * glm::length(hi - lo));
            const glm::vec3 d = rays.in_ball(1.0f);
            const float ta = 0.5f * (rays.u(rays.rng) + 1.0f), tb = ta + 0.3f * (rays.u(rays.rng) + 1.0f);
            // The bound straddles T, or every sample of the segment is on one side of it.
            const bool may = ctx.implicit_trace_may_cross(first, count, surface.field, surface.threshold,
                                                          o, d, glm::dot(d, d), ta, tb);
            straddles += may;
            if (may) continue;
            bool hot0 = ctx.implicit_trace_field(first, count, surface.field, o, d, ta) >= surface.threshold;
            for (int i = 1; i <= 200; ++i) {
                const float t = ta + (tb - ta) * float(i) / 200.0f;
                if ((ctx.implicit_trace_field(first, count, surface.field, o, d, t) >= surface.threshold) != hot0) {
                    ++broken;
                    break;
                }
            }
        }
        INFO(surface.name << ": " << straddles << " of 2000 segments may cross; " << broken
                          << " said not to cross do");
        CHECK(straddles > 50);
        CHECK(broken == 0);
    }
}

TEST_CASE("implicit trace: \"render\": \"trace\" keeps the shape for the traversals", "[implicit]") {
    Scene scene = scene_of(R"({"type": "implicit", "render": "trace", "material": "m",
        "threshold": 0.5, "balls": [{"center": [0, 0, 0], "radius": 1}]},
      {"type": "implicit", "material": "m", "threshold": 0.5, "resolution": 16,
        "balls": [{"center": [3, 0, 0], "radius": 1}]})");
    REQUIRE(scene.implicit_surfaces.size() == 2);
    CHECK(scene.implicit_surfaces[0].traced);
    CHECK_FALSE(scene.implicit_surfaces[1].traced);
    // One to polygonise is left out of the flat scene until tessellate_scene makes its mesh
    // (tests/gpu/implicit_test.cpp runs it over both).
    FlatScene flat = flatten_scene(scene);
    CHECK(flat.csg_count == 1);
    const GpuPrimitive prim = traced_primitive(flat);
    CHECK(floatBitsToUint(prim.p2.z) == (CSG_SHAPE_IMPLICIT | CSG_BITS));
    CHECK(floatBitsToUint(prim.p2.y) == (2u | CSG_BITS)); // the head and one ball
    // Its box: the ball's reach, and a hair.
    CHECK(prim.p0.x == Approx(-1.0f).margin(1e-3));
    CHECK(prim.p1.y == Approx(1.0f).margin(1e-3));

    CHECK_THROWS_WITH(scene_of(R"({"type": "implicit", "render": "raymarch", "material": "m",
        "threshold": 0.5, "balls": [{"center": [0, 0, 0], "radius": 1}]})"),
                      Catch::Contains("shapes[0].render") &&
                          Catch::Contains("expected polygonise or trace"));
}
