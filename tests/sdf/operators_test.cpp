// Operator identities of the SDF trees (union = min, intersection = max, difference =
// max(a, −b), smooth versions near them, repetition periodic, shells and rounding), the
// materials the combinations pick, and the Lipschitz factor of distorted fields.
#include "sdf/evaluate.h"
#include "sdf_test_util.h"

#include <algorithm>

using namespace lantern;
using test::random_points;
using test::sdf_object;

namespace {

const char* sphere_a =
    R"({"type": "sphere", "radius": 0.7, "transform": {"translate": [-0.4, 0, 0]}})";
const char* box_b =
    R"({"type": "box", "half_size": [0.5, 0.6, 0.4], "material": "n", "transform": {"translate": [0.3, 0.1, 0]}})";

std::string combine(const std::string& type, const std::string& extra = "") {
    return R"({"type": ")" + type + R"(", )" + extra + R"("children": [)" + sphere_a + ", " +
           box_b + "]}";
}

} // namespace

TEST_CASE("sdf operators: sharp combinations are min, max and max(a, -b)", "[sdf]") {
    SdfObject a = sdf_object(sphere_a), b = sdf_object(box_b);
    SdfObject u = sdf_object(combine("union")), i = sdf_object(combine("intersection")),
              d = sdf_object(combine("difference"));
    for (glm::vec3 p : random_points(10000, 2.0f, 5)) {
        float fa = sdf::field(a, p), fb = sdf::field(b, p);
        uint32_t m = 99;
        CHECK(sdf::field(u, p, &m) == std::min(fa, fb));
        CHECK(m == (fb < fa ? 1u : 0u)); // the nearer child's material ("n" is material 1)
        CHECK(sdf::field(i, p) == std::max(fa, fb));
        CHECK(sdf::field(d, p) == std::max(fa, -fb));
    }
}

TEST_CASE("sdf operators: smooth blends stay within k/4 and tend to the sharp ones", "[sdf]") {
    SdfObject a = sdf_object(sphere_a), b = sdf_object(box_b);
    const float k = 0.3f;
    SdfObject su = sdf_object(combine("smooth_union", R"("radius": 0.3, )"));
    SdfObject si = sdf_object(combine("smooth_intersection", R"("radius": 0.3, )"));
    SdfObject sd = sdf_object(combine("smooth_difference", R"("radius": 0.3, )"));
    SdfObject tiny = sdf_object(combine("smooth_union", R"("radius": 1e-6, )"));
    for (glm::vec3 p : random_points(10000, 2.0f, 6)) {
        float fa = sdf::field(a, p), fb = sdf::field(b, p);
        float u = sdf::field(su, p);
        CHECK(u <= std::min(fa, fb) + 1e-6f);
        CHECK(u >= std::min(fa, fb) - k / 4 - 1e-6f);
        if (std::abs(fa - fb) >= k) CHECK(u == Approx(std::min(fa, fb)).margin(1e-6));
        float i = sdf::field(si, p);
        CHECK(i >= std::max(fa, fb) - 1e-6f);
        CHECK(i <= std::max(fa, fb) + k / 4 + 1e-6f);
        float d = sdf::field(sd, p);
        CHECK(d >= std::max(fa, -fb) - 1e-6f);
        CHECK(sdf::field(tiny, p) == Approx(std::min(fa, fb)).margin(1e-5));
    }
}

TEST_CASE("sdf operators: rounding, onion shells and repetition", "[sdf]") {
    SdfObject box = sdf_object(R"({"type": "box", "half_size": [0.5, 0.5, 0.5]})");
    SdfObject rounded = sdf_object(
        R"({"type": "round", "radius": 0.1, "child": {"type": "box", "half_size": [0.5, 0.5, 0.5]}})");
    SdfObject onion = sdf_object(
        R"({"type": "onion", "thickness": 0.05, "child": {"type": "box", "half_size": [0.5, 0.5, 0.5]}})");
    SdfObject grid = sdf_object(
        R"({"type": "repeat", "period": [2, 0, 3], "child": {"type": "box", "half_size": [0.5, 0.5, 0.5]}})",
        R"("bounds": {"min": [-10, -1, -10], "max": [10, 1, 10]}, )");
    SdfObject limited = sdf_object(
        R"({"type": "repeat_limited", "period": [2, 0, 0], "copies": [2, 0, 0], "child": {"type": "box", "half_size": [0.5, 0.5, 0.5]}})");
    for (glm::vec3 p : random_points(10000, 3.0f, 8)) {
        float f = sdf::field(box, p);
        CHECK(sdf::field(rounded, p) == f - 0.1f);
        CHECK(sdf::field(onion, p) == std::abs(f) - 0.05f);
        // The notes' mod repetition: periodic, and the original cell unchanged.
        CHECK(sdf::field(grid, p + glm::vec3(2, 0, 3)) == Approx(sdf::field(grid, p)).margin(1e-5));
        if (std::abs(p.x) < 1.0f && std::abs(p.z) < 1.5f) CHECK(sdf::field(grid, p) == f);
        // Bounded repetition: copies at x = -4..4; beyond, the field is the last copy's.
        if (p.x > 4.0f - 1.0f)
            CHECK(sdf::field(limited, p) ==
                  Approx(sdf::field(box, p - glm::vec3(4, 0, 0))).margin(1e-6));
    }
    CHECK(limited.bounds_min.x == Approx(-4.5f));
    CHECK(limited.bounds_max.x == Approx(4.5f));
}

TEST_CASE("sdf operators: distorted fields change no faster than their Lipschitz factor", "[sdf]") {
    for (
        const std::string node :
        {R"({"type": "twist", "rate": 1.5, "child": {"type": "box", "half_size": [0.6, 1.5, 0.6]}})",
         R"({"type": "bend", "rate": 0.8, "child": {"type": "box", "half_size": [1.5, 0.3, 0.4]}})",
         R"({"type": "displace", "amplitude": 0.1, "frequency": 4, "child": {"type": "sphere", "radius": 1}})"}) {
        SdfObject o = sdf_object(node);
        INFO(node << ": lipschitz " << o.lipschitz);
        CHECK(o.lipschitz > 1.0f);
        std::vector<glm::vec3> ps = random_points(5000, 2.0f, 9),
                               qs = random_points(5000, 0.05f, 10);
        float worst = 0.0f;
        for (size_t i = 0; i < ps.size(); ++i) {
            glm::vec3 q = ps[i] + qs[i];
            float slope = std::abs(sdf::field(o, ps[i]) - sdf::field(o, q)) / glm::length(qs[i]);
            worst = std::max(worst, slope);
        }
        INFO("steepest sampled slope " << worst);
        CHECK(worst <= o.lipschitz * 1.001f);
        CHECK(sdf::safe_distance(o, ps[0]) == sdf::field(o, ps[0]) / o.lipschitz);
    }
}
