// CSG shapes by ray intervals (shaders/shared/integrators/csg.h), in C++: hits and normals
// against the SDF of the same tree (shared/math/sdf_primitives.h through engine/sdf's
// evaluator: an independent description of the same solids), the torus's roots against
// their closed form, the postfix program and box, and bad input with its JSON path.
#include "render/flat_scene.h"
#include "scene/loader.h"
#include "scene/scene_test_util.h"
#include "sdf/evaluate.h"
#include "shared/data/sdf_hit.h"
#include "shared/geometry/implicit_field.h"

#include <catch2/catch.hpp>

#include <random>

using namespace lantern;
using namespace lantern::shader;

namespace {

// The shared interval walk over a flattened scene's node records.
struct CsgContext {
    const GpuTriangleShading* shading;
#include "shared/integrators/csg.h"
};

// Every solid kind, nested operations, a rotation, a non-uniform scale and a material per
// subtree: a tree both the "sdf" section and a "csg" shape read.
const char* every_solid = R"({"type": "union", "children": [
  {"type": "difference", "children": [
    {"type": "intersection", "children": [
      {"type": "box", "half_size": [0.75, 0.75, 0.75]},
      {"type": "sphere", "radius": 1.0}]},
    {"type": "union", "material": "n", "children": [
      {"type": "capped_cylinder", "radius": 0.45, "half_height": 1.2},
      {"type": "capped_cylinder", "radius": 0.45, "half_height": 1.2, "transform": {"rotate": [90, 0, 0]}},
      {"type": "capped_cylinder", "radius": 0.45, "half_height": 1.2, "transform": {"rotate": [0, 0, 90]}}]}]},
  {"type": "difference", "transform": {"translate": [1.8, 0.2, 0], "rotate": [30, 0, 20]}, "children": [
    {"type": "torus", "major_radius": 0.6, "minor_radius": 0.22},
    {"type": "box", "half_size": [1, 0.5, 0.5], "transform": {"translate": [0, 0, -0.5]}}]},
  {"type": "difference", "transform": {"translate": [-1.6, 0.5, 0.4]}, "children": [
    {"type": "cone", "radius": 0.6, "height": 1.4},
    {"type": "sphere", "radius": 0.35, "transform": {"translate": [0.3, -0.6, -0.3], "scale": [1, 1.5, 0.8]}}]},
  {"type": "intersection", "transform": {"translate": [0, -1.3, 0.5]}, "children": [
    {"type": "cylinder", "radius": 0.3, "transform": {"rotate": [0, 0, 90]}},
    {"type": "box", "half_size": [1.2, 0.4, 0.4]}]}]})";

Scene both_ways(const std::string& tree) {
    const std::string text = R"({"materials": {"m": {"type": "diffuse"}, "n": {"type": "mirror"}},
        "shapes": [{"type": "csg", "material": "m", "root": )" +
                             tree + R"(}], "sdf": [{"material": "m", "root": )" + tree + "}]}";
    return load_scene_json(text, "csg.json", "");
}

GpuPrimitive csg_primitive(const FlatScene& flat) {
    for (const GpuPrimitive& p : flat.primitives)
        if (prim_kind(p) == PRIM_CSG) return p;
    FAIL("no CSG primitive");
    return GpuPrimitive{};
}

struct RandomRays {
    std::mt19937 rng{7};
    std::uniform_real_distribution<float> u{-1.0f, 1.0f};
    // From a sphere of radius 4 towards a point of the box -2.2..2.2.
    void next(glm::vec3& o, glm::vec3& d) {
        glm::vec3 s;
        do {
            s = glm::vec3(u(rng), u(rng), u(rng));
        } while (glm::dot(s, s) > 1.0f || glm::dot(s, s) < 1e-4f);
        o = 4.0f * glm::normalize(s);
        glm::vec3 target = 2.2f * glm::vec3(u(rng), u(rng), u(rng));
        d = glm::normalize(target - o);
    }
};

} // namespace

TEST_CASE("csg: hits lie where the same tree's SDF first turns negative", "[csg]") {
    Scene scene = both_ways(every_solid);
    FlatScene flat = flatten_scene(scene);
    CsgContext ctx{flat.shading.data()};
    const GpuPrimitive prim = csg_primitive(flat);
    const SdfObject& sdf = scene.sdf_objects.at(0);
    RandomRays rays;
    const int count = 4000, samples = 4000;
    const float span = 8.0f, step = span / samples;
    int hits = 0, disagreements = 0, normals_off = 0, materials_off = 0;
    for (int r = 0; r < count; ++r) {
        glm::vec3 o, d;
        rays.next(o, d);
        float t = 0.0f, u = 0.0f, v = 0.0f;
        bool hit = ctx.csg_intersect_primitive(prim, o, d, 1e30f, t, u, v);
        // The first sample inside the SDF's solid.
        int first = -1;
        for (int i = 1; i <= samples && first < 0; ++i)
            if (sdf::field(sdf, o + (i * step) * d, nullptr) < 0.0f) first = i;
        if (hit != (first >= 0)) {
            // A sliver thinner than the sampling step, or a grazing touch: the field is 0 there.
            if (!(hit && std::abs(sdf::field(sdf, o + t * d, nullptr)) < 1e-4f)) ++disagreements;
            continue;
        }
        if (!hit) continue;
        ++hits;
        if (!(t >= (first - 1) * step - 1e-4f && t <= first * step + 1e-4f)) {
            ++disagreements;
            continue;
        }
        // The normal: the SDF's gradient there (central differences), outward.
        glm::vec3 p = o + t * d, g;
        const float h = 1e-4f;
        for (int a = 0; a < 3; ++a) {
            glm::vec3 e(0.0f);
            e[a] = h;
            g[a] = sdf::field(sdf, p + e, nullptr) - sdf::field(sdf, p - e, nullptr);
        }
        if (glm::dot(sdf_decode_normal(u), glm::normalize(g)) < 0.999f) ++normals_off;
        uint32_t m = 0;
        sdf::field(sdf, p - 1e-3f * sdf_decode_normal(u), &m);
        if (uint32_t(v) != m) ++materials_off;
    }
    INFO(hits << " hits of " << count << " rays; " << disagreements << " disagree with the SDF, "
              << normals_off << " normals and " << materials_off << " materials differ");
    CHECK(hits > count / 4);
    CHECK(disagreements <= count / 1000);
    // Edges and corners, where the gradient is of neither face.
    CHECK(normals_off <= hits / 100);
    CHECK(materials_off <= hits / 100);
}

TEST_CASE("csg: a ray that starts inside leaves through the surface, the normal outward",
          "[csg]") {
    Scene scene = both_ways(every_solid);
    FlatScene flat = flatten_scene(scene);
    CsgContext ctx{flat.shading.data()};
    const GpuPrimitive prim = csg_primitive(flat);
    // From inside the cube-sphere part (a corner region, outside the drilled cylinders).
    const glm::vec3 o(0.55f, 0.55f, 0.3f);
    REQUIRE(sdf::field(scene.sdf_objects[0], o, nullptr) < 0.0f);
    const glm::vec3 d = glm::normalize(glm::vec3(1.0f, 0.2f, 0.1f));
    float t = 0, u = 0, v = 0;
    REQUIRE(ctx.csg_intersect_primitive(prim, o, d, 1e30f, t, u, v));
    CHECK(std::abs(sdf::field(scene.sdf_objects[0], o + t * d, nullptr)) < 1e-5f);
    CHECK(glm::dot(sdf_decode_normal(u), d) > 0.0f);
    // And t_max before the surface: no hit.
    CHECK_FALSE(ctx.csg_intersect_primitive(prim, o, d, 0.99f * t, t, u, v));
}

TEST_CASE("csg: a torus's four crossings of its axis plane are at R - r, R + r", "[csg]") {
    CsgContext ctx{nullptr};
    for (float scale : {1.0f, 0.01f, 100.0f}) {
        const float R = 1.0f * scale, r = 0.25f * scale;
        const glm::vec3 o(-5.0f * scale, 0.0f, 0.0f);
        // A direction of any length: t is in its units.
        const glm::vec3 d(2.0f, 0.0f, 0.0f);
        glm::vec4 iv = ctx.csg_torus(o, d, R, r);
        INFO("scale " << scale);
        CHECK(iv.x == Approx(0.5f * (5.0f * scale - R - r)).epsilon(1e-6));
        CHECK(iv.y == Approx(0.5f * (5.0f * scale - R + r)).epsilon(1e-6));
        CHECK(iv.z == Approx(0.5f * (5.0f * scale + R - r)).epsilon(1e-6));
        CHECK(iv.w == Approx(0.5f * (5.0f * scale + R + r)).epsilon(1e-6));
    }
    // Through the hole along the axis: nothing; across one side of the tube: one interval.
    glm::vec4 none = ctx.csg_torus(glm::vec3(0, -3, 0), glm::vec3(0, 1, 0), 1.0f, 0.25f);
    CHECK_FALSE(none.x <= none.y);
    glm::vec4 one = ctx.csg_torus(glm::vec3(1, -3, 0), glm::vec3(0, 1, 0), 1.0f, 0.25f);
    CHECK(one.x == Approx(2.75f).epsilon(1e-6));
    CHECK(one.y == Approx(3.25f).epsilon(1e-6));
    CHECK_FALSE(one.z <= one.w);
}

TEST_CASE("csg: the tree is kept in postfix order with its box", "[csg]") {
    const std::string part = R"({"type": "difference", "children": [
        {"type": "intersection", "children": [
          {"type": "box", "half_size": [0.75, 0.75, 0.75]}, {"type": "sphere", "radius": 1.0}]},
        {"type": "union", "material": "n", "children": [
          {"type": "capped_cylinder", "radius": 0.45, "half_height": 1.2},
          {"type": "capped_cylinder", "radius": 0.45, "half_height": 1.2, "transform": {"rotate": [90, 0, 0]}},
          {"type": "capped_cylinder", "radius": 0.45, "half_height": 1.2, "transform": {"rotate": [0, 0, 90]}}]}]})";
    Scene scene = both_ways(part);
    REQUIRE(scene.csg_shapes.size() == 1);
    const CsgShape& csg = scene.csg_shapes[0];
    std::vector<uint32_t> kinds;
    for (const CsgNode& n : csg.program)
        kinds.push_back(n.kind);
    CHECK(kinds == std::vector<uint32_t>{CSG_BOX, CSG_SPHERE, CSG_INTERSECTION,
                                         CSG_CAPPED_CYLINDER, CSG_CAPPED_CYLINDER, CSG_UNION,
                                         CSG_CAPPED_CYLINDER, CSG_UNION, CSG_DIFFERENCE});
    CHECK(csg.program[0].material == 0u);
    CHECK(csg.program[3].material == 1u);
    // The difference's box is its first child's: the cube's (the sphere is larger).
    test::check_near(csg.bounds_min, glm::vec3(-0.75f), 1e-3f);
    test::check_near(csg.bounds_max, glm::vec3(0.75f), 1e-3f);
}
