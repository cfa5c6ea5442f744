// The sphere tracer of shared/integrators/sphere_trace.h in its C++ context (sdf::Marcher): hits and
// misses against the closed form, marching out of a surface and inside a solid, normals,
// the notes' soft shadows and SDF ambient occlusion.
#include "sdf/marcher.h"
#include "render/flat_scene.h"
#include "shared/math/surface.h"
#include "sdf_test_util.h"

using namespace lantern;
using test::sdf_object;

namespace {

sdf::Marcher marcher_of(const std::vector<SdfObject>& objects) {
    return sdf::Marcher{objects.data(), uint32_t(objects.size())};
}

shader::GpuPrimitive box_prim(const SdfObject& o, uint32_t index) {
    shader::GpuPrimitive p;
    p.p0 = glm::vec4(o.bounds_min, glm::uintBitsToFloat(shader::PRIM_SDF));
    p.p1 = glm::vec4(o.bounds_max, 0.0f);
    p.p2 = glm::vec4(glm::uintBitsToFloat(index), 0.0f, 0.0f, 0.0f);
    return p;
}

} // namespace

TEST_CASE("sdf march: hits a sphere where the closed form does, with its normal", "[sdf]") {
    std::vector<SdfObject> objects = {sdf_object(R"({"type": "sphere", "radius": 1})")};
    sdf::Marcher m = marcher_of(objects);
    shader::GpuPrimitive prim = box_prim(objects[0], 0);
    for (float y : {0.0f, 0.3f, 0.7f, 0.95f}) {
        glm::vec3 o(-3.0f, y, 0.0f), d(1.0f, 0.0f, 0.0f);
        float t, u, v;
        REQUIRE(m.sdf_intersect_primitive(prim, o, d, 1e30f, t, u, v));
        float exact = 3.0f - std::sqrt(1.0f - y * y);
        CHECK(t == Approx(exact).margin(1e-3));
        glm::vec3 n = shader::sdf_decode_normal(u);
        CHECK(glm::dot(n, glm::normalize(o + t * d)) > 0.999f);
        CHECK(v == 0.0f); // material 0
    }
    float t, u, v;
    CHECK_FALSE(m.sdf_intersect_primitive(prim, {-3, 1.05f, 0}, {1, 0, 0}, 1e30f, t, u, v));
    CHECK_FALSE(m.sdf_intersect_primitive(prim, {-3, 0, 0}, {1, 0, 0}, 1.5f, t, u, v)); // t_max
    // A ray leaving the surface outwards misses; one refracted inwards finds the far side.
    CHECK_FALSE(m.sdf_intersect_primitive(prim, {-1.00002f, 0, 0}, {-1, 0, 0}, 1e30f, t, u, v));
    REQUIRE(m.sdf_intersect_primitive(prim, {-0.99998f, 0, 0}, {1, 0, 0}, 1e30f, t, u, v));
    CHECK(t == Approx(2.0f).margin(1e-3));
    CHECK(m.sdf_steps_taken > 0u);
}

TEST_CASE("sdf march: the notes' soft shadows and SDF ambient occlusion", "[sdf]") {
    std::vector<SdfObject> objects = {
        sdf_object(R"({"type": "sphere", "radius": 0.5, "transform": {"translate": [0, 1, 0]}})"),
        sdf_object(R"({"type": "plane", "normal": [0, 1, 0], "offset": 0})",
                   R"("bounds": {"min": [-5, -1, -5], "max": [5, 0, 5]}, )")};
    sdf::Marcher m = marcher_of(objects);
    glm::vec3 up(0, 1, 0);
    for (bool improved : {false, true}) {
        // Towards a light at y = 3 from points on the ground further and further from under
        // the sphere: blocked, then a penumbra that brightens, then lit.
        CHECK(m.sdf_soft_shadow({0, 0.001f, 0}, up, 3.0f, 8.0f, improved) == 0.0f);
        float previous = 0.0f;
        for (float x : {0.75f, 0.85f, 0.95f, 1.05f}) {
            glm::vec3 p(x, 0.001f, 0.0f);
            glm::vec3 to_light = glm::vec3(0, 3, 0) - p;
            float s = m.sdf_soft_shadow(p, glm::normalize(to_light), glm::length(to_light), 8.0f,
                                        improved);
            INFO("x " << x << " improved " << improved << ": " << s);
            CHECK(s > previous);
            CHECK(s <= 1.0f);
            previous = s;
        }
        glm::vec3 far(4.0f, 0.001f, 4.0f);
        CHECK(m.sdf_soft_shadow(far, up, 3.0f, 8.0f, improved) == Approx(1.0f));
    }
    // Open ground is unoccluded; the ground under the sphere's side is not.
    CHECK(m.sdf_ambient_occlusion({4, 0.001f, 4}, up, 0.5f) == Approx(1.0f).margin(1e-3));
    CHECK(m.sdf_ambient_occlusion({0.45f, 0.001f, 0}, up, 0.8f) < 0.8f);
}

TEST_CASE("sdf march: tetrahedron and central-difference normals are the gradient", "[sdf]") {
    const char* torus = R"({"type": "torus", "major_radius": 1, "minor_radius": 0.3})";
    for (const char* normals : {"tetrahedron", "central"}) {
        std::vector<SdfObject> objects = {
            sdf_object(torus, std::string(R"("normals": ")") + normals + "\", ")};
        sdf::Marcher m = marcher_of(objects);
        for (glm::vec3 p : test::random_points(200, 1.5f, 4)) {
            glm::vec2 radial = glm::normalize(glm::vec2(p.x, p.z));
            glm::vec3 ring(radial.x, 0.0f, radial.y);
            // The nearest surface point's outward normal: from the ring towards p.
            glm::vec3 exact = glm::normalize(p - ring);
            glm::vec3 on_surface = ring + 0.3f * exact;
            glm::vec3 n = m.sdf_normal(0, on_surface, 1e-4f);
            INFO(normals);
            CHECK(glm::dot(n, exact) > 0.9999f);
        }
    }
}

TEST_CASE("sdf march: rays leaving a hit point do not hit the surface again", "[sdf]") {
    // Hit points lie within the relative epsilon of the surface, on either side; a ray
    // spawned from one (offset as the integrators do, shared/math/surface.h) must reach the
    // far side of the solid (inwards) or escape (outwards). The sphere's box is tight: its
    // far pole touches the box's face (flatten_scene pads it a hair).
    Scene scene = test::sdf_scene(
        R"({"type": "sphere", "radius": 1, "transform": {"translate": [0, 0, 5]}})");
    FlatScene flat = flatten_scene(scene);
    const std::vector<SdfObject>& objects = flat.sdf_objects;
    sdf::Marcher m = marcher_of(objects);
    shader::GpuPrimitive prim = flat.primitives.back();
    size_t hits = 0, self_hits = 0, escapes_missed = 0;
    // Down to a cosine of incidence of 0.1 (more grazing rays keep the march's point, short
    // of the surface: shared/integrators/sphere_trace.h, sdf_intersect_primitive).
    for (float y = 0.0f; y < 0.995f; y += 0.0007f) {
        glm::vec3 o(0, y, -5), d(0, 0, 1);
        float t, u, v;
        if (!m.sdf_intersect_primitive(prim, o, d, 1e30f, t, u, v)) continue;
        ++hits;
        glm::vec3 p = o + t * d;
        glm::vec3 n = shader::sdf_decode_normal(u);
        glm::vec3 inward = glm::normalize(d - 0.3f * n);
        float t2;
        if (m.sdf_intersect_primitive(prim, shader::offset_origin(p, -n), inward, 1e30f, t2, u, v)) {
            if (t2 < 1e-2f) ++self_hits;
        } else {
            ++self_hits; // lost inside
        }
        glm::vec3 outward = glm::reflect(d, n);
        if (m.sdf_intersect_primitive(prim, shader::offset_origin(p, n), outward, 1e30f, t2, u, v))
            ++escapes_missed;
    }
    INFO(hits << " hits, " << self_hits << " inward rays hit their own start, " << escapes_missed
              << " reflected rays hit the sphere again");
    CHECK(hits > 1000);
    CHECK(self_hits == 0);
    CHECK(escapes_missed == 0);
}
