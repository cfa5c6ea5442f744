// Each SDF primitive against its closed form, written here independently of
// shaders/shared/math/sdf_primitives.h, at 10⁴ random points (≤ 1e-5 absolute), and the bound
// primitives (ellipsoid, non-uniformly scaled nodes) against the true distance: never more.
#include "sdf/evaluate.h"
#include "sdf_test_util.h"

#include <algorithm>

using namespace lantern;
using test::random_points;
using test::sdf_object;

namespace {

const size_t kPoints = 10000;
// For the unbounded primitives (the objects need a box; the field is tested everywhere).
const std::string kBounds = R"("bounds": {"min": [-3, -3, -3], "max": [3, 3, 3]}, )";

template <typename Exact>
void check_against(const std::string& node, Exact exact, const std::string& extra = "") {
    const float extent = 2.5f;
    SdfObject o = sdf_object(node, extra);
    double worst = 0.0;
    for (glm::vec3 p : random_points(kPoints, extent, 7)) {
        double e = exact(glm::dvec3(p));
        worst = std::max(worst, std::abs(double(sdf::field(o, p)) - e));
    }
    INFO(node << ": largest error " << worst);
    CHECK(worst <= 1e-5);
}

// Signed distance to the 2D segment ab (unsigned) in double.
double segment2(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    glm::dvec2 ab = b - a;
    double h = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - a - h * ab);
}

double box_exact(glm::dvec3 p, glm::dvec3 b) {
    glm::dvec3 nearest = glm::clamp(p, -b, b);
    glm::dvec3 q = glm::abs(p);
    bool inside = q.x <= b.x && q.y <= b.y && q.z <= b.z;
    if (!inside) return glm::length(p - nearest);
    return -std::min({b.x - q.x, b.y - q.y, b.z - q.z});
}

} // namespace

TEST_CASE("sdf primitives: exact distances match their closed forms", "[sdf]") {
    check_against(R"({"type": "sphere", "radius": 0.8})",
                  [](glm::dvec3 p) { return glm::length(p) - 0.8; });
    check_against(R"({"type": "box", "half_size": [0.5, 1.0, 0.25]})", [](glm::dvec3 p) {
        return box_exact(p, {0.5, 1.0, 0.25});
    });
    // The Minkowski sum of a box and a ball: the distance to the shrunk box less r.
    check_against(R"({"type": "rounded_box", "half_size": [0.5, 1.0, 0.7], "radius": 0.2})",
                  [](glm::dvec3 p) {
                      return box_exact(p, {0.3, 0.8, 0.5}) - 0.2;
                  });
    check_against(R"({"type": "cylinder", "radius": 0.6})",
                  [](glm::dvec3 p) { return std::hypot(p.x, p.z) - 0.6; }, kBounds);
    check_against(R"({"type": "capped_cylinder", "radius": 0.6, "half_height": 0.9})",
                  [](glm::dvec3 p) {
                      double rho = std::hypot(p.x, p.z), y = std::abs(p.y);
                      double r = 0.6, h = 0.9;
                      if (rho <= r && y <= h) return -std::min(r - rho, h - y);
                      if (rho <= r) return y - h;
                      if (y <= h) return rho - r;
                      return std::hypot(rho - r, y - h);
                  });
    check_against(R"({"type": "torus", "major_radius": 1.0, "minor_radius": 0.3})",
                  [](glm::dvec3 p) { return std::hypot(std::hypot(p.x, p.z) - 1.0, p.y) - 0.3; });
    check_against(
        R"({"type": "capsule", "a": [-0.5, 0.2, 0.1], "b": [0.7, -0.4, 0.3], "radius": 0.25})",
        [](glm::dvec3 p) {
            glm::dvec3 a(-0.5, 0.2, 0.1), b(0.7, -0.4, 0.3);
            double h = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
            return glm::length(p - (a + h * (b - a))) - 0.25;
        });
    // Cone: in the (radial, y) half-plane, the distance to the triangle apex (0, 0), rim
    // (r, -h), foot (0, -h), negative inside it.
    check_against(R"({"type": "cone", "radius": 0.7, "height": 1.2})", [](glm::dvec3 p) {
        glm::dvec2 w(std::hypot(p.x, p.z), p.y);
        double r = 0.7, h = 1.2;
        double d = std::min(segment2(w, {0, 0}, {r, -h}), segment2(w, {0, -h}, {r, -h}));
        bool inside = w.y <= 0 && w.y >= -h && w.x <= -w.y * r / h;
        return inside ? -d : d;
    });
    check_against(R"({"type": "plane", "normal": [1, 2, 2], "offset": 0.3})",
                  [](glm::dvec3 p) { return (p.x + 2 * p.y + 2 * p.z) / 3.0 - 0.3; }, kBounds);
    // Octahedron: Quilez's exact form (a different derivation from the shared code's).
    check_against(R"({"type": "octahedron", "size": 1.1})", [](glm::dvec3 p0) {
        double s = 1.1;
        glm::dvec3 p = glm::abs(p0);
        double m = p.x + p.y + p.z - s;
        glm::dvec3 q;
        if (3.0 * p.x < m)
            q = p;
        else if (3.0 * p.y < m)
            q = glm::dvec3(p.y, p.z, p.x);
        else if (3.0 * p.z < m)
            q = glm::dvec3(p.z, p.x, p.y);
        else
            return m * 0.57735026918962576;
        double k = std::clamp(0.5 * (q.z - q.y + s), 0.0, s);
        return glm::length(glm::dvec3(q.x, q.y - s + k, q.z - k));
    });
}

TEST_CASE("sdf primitives: transforms move the point, uniform scale scales the distance", "[sdf]") {
    check_against(
        R"({"type": "sphere", "radius": 0.5, "transform": {"translate": [0.3, -0.2, 0.1], "scale": 2}})",
        [](glm::dvec3 p) { return glm::length(p - glm::dvec3(0.3, -0.2, 0.1)) - 1.0; });
    check_against(
        R"({"type": "box", "half_size": [0.5, 1.0, 0.25], "transform": {"rotate": [0, 90, 0]}})",
        [](glm::dvec3 p) {
            return box_exact(p, {0.25, 1.0, 0.5});
        });
}

TEST_CASE("sdf primitives: bounds never over-estimate the distance", "[sdf]") {
    SdfObject ellipsoid = sdf_object(R"({"type": "ellipsoid", "radii": [1.2, 0.5, 0.8]})");
    // A sphere stretched by a non-uniform scale is an ellipsoid too; its distance is scaled
    // by the smallest stretch (a bound).
    SdfObject stretched =
        sdf_object(R"({"type": "sphere", "radius": 0.5, "transform": {"scale": [2.4, 1.0, 1.6]}})");
    CHECK(stretched.nodes[stretched.root].distance_scale == Approx(1.0f));
    size_t sign_errors = 0, over = 0;
    double closest_match = 1e9;
    for (glm::vec3 p : random_points(kPoints, 2.5f, 11)) {
        double exact = test::ellipsoid_distance(glm::dvec3(p), {1.2, 0.5, 0.8});
        for (const SdfObject* o : {&ellipsoid, &stretched}) {
            double b = sdf::field(*o, p);
            if ((b < 0) != (exact < 0) && std::abs(exact) > 1e-6) ++sign_errors;
            if (std::abs(b) > std::abs(exact) + 1e-5) ++over;
        }
        closest_match = std::min(
            closest_match, std::abs(std::abs(double(sdf::field(ellipsoid, p))) - std::abs(exact)));
    }
    CHECK(sign_errors == 0);
    CHECK(over == 0);
    CHECK(closest_match < 1e-3); // a bound, but a tight one somewhere (on the axes)
}

TEST_CASE("sdf bezier: iterative and adaptive distances approach the curve's true distance", "[sdf]") {
    const std::string points =
        R"("points": [[-1, 0, 0], [-0.3, 1.2, 0.2], [0.4, -1.0, -0.3], [1, 0.2, 0]], "radius": 0.1)";
    SdfObject iterative = sdf_object(R"({"type": "bezier", )" + points + R"(, "segments": 64})");
    SdfObject adaptive =
        sdf_object(R"({"type": "bezier", )" + points +
                   R"(, "method": "adaptive", "max_depth": 10, "flatness": 0.0005})");
    // Reference: the nearest of 20000 points along the curve.
    auto bez = [](double t) {
        glm::dvec3 p0(-1, 0, 0), p1(-0.3, 1.2, 0.2), p2(0.4, -1.0, -0.3), p3(1, 0.2, 0);
        double s = 1 - t;
        return s * s * s * p0 + 3 * s * s * t * p1 + 3 * s * t * t * p2 + t * t * t * p3;
    };
    std::vector<glm::dvec3> curve(20001);
    for (size_t i = 0; i < curve.size(); ++i)
        curve[i] = bez(double(i) / 20000.0);
    double worst_i = 0, worst_a = 0;
    for (glm::vec3 p : random_points(500, 1.5f, 3)) {
        double best = 1e9;
        for (const auto& c : curve)
            best = std::min(best, glm::length(glm::dvec3(p) - c));
        best -= 0.1;
        worst_i = std::max(worst_i, std::abs(sdf::field(iterative, p) - best));
        worst_a = std::max(worst_a, std::abs(sdf::field(adaptive, p) - best));
    }
    INFO("iterative " << worst_i << ", adaptive " << worst_a);
    CHECK(worst_i < 5e-3);
    CHECK(worst_a < 2e-3);
}
