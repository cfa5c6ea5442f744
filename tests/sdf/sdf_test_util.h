// Helpers for the SDF tests: objects from a JSON node, random points, and an exact
// distance to an ellipsoid to check the ellipsoid bound against.
#pragma once

#include "scene/loader.h"
#include "scene/scene.h"

#include <catch2/catch.hpp>

#include <glm/glm.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace lantern::test {

// A scene with one material "m" and one SDF object whose root is `node` (JSON text).
inline Scene sdf_scene(const std::string& node, const std::string& object_extra = "") {
    std::string text = R"({"materials": {"m": {"type": "diffuse"}, "n": {"type": "mirror"}},
                           "sdf": [{"material": "m", )" +
                       object_extra + R"("root": )" + node + "}]}";
    return load_scene_json(text, "test.json", "");
}

inline SdfObject sdf_object(const std::string& node, const std::string& object_extra = "") {
    return sdf_scene(node, object_extra).sdf_objects.at(0);
}

inline std::vector<glm::vec3> random_points(size_t n, float extent, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-extent, extent);
    std::vector<glm::vec3> out(n);
    for (auto& p : out)
        p = glm::vec3(u(rng), u(rng), u(rng));
    return out;
}

// Exact signed distance from p to the ellipsoid with semi-axes r (Eberly): the nearest point
// is x_i = r_i² p_i / (t + r_i²) for the root t > -min r_i² of Σ (r_i p_i / (t + r_i²))² = 1,
// found by bisection in double precision.
inline double ellipsoid_distance(glm::dvec3 p, glm::dvec3 r) {
    glm::dvec3 q = glm::abs(p);
    double rmin2 = std::min(r.x * r.x, std::min(r.y * r.y, r.z * r.z));
    auto f = [&](double t) {
        double s = 0.0;
        for (int i = 0; i < 3; ++i) {
            double v = r[i] * q[i] / (t + r[i] * r[i]);
            s += v * v;
        }
        return s - 1.0;
    };
    double lo = -rmin2, hi = glm::length(q) * std::max(r.x, std::max(r.y, r.z)) + 1.0;
    for (int it = 0; it < 200; ++it) {
        double mid = 0.5 * (lo + hi);
        (f(mid) > 0.0 ? lo : hi) = mid;
    }
    double t = 0.5 * (lo + hi);
    glm::dvec3 x;
    for (int i = 0; i < 3; ++i)
        x[i] = r[i] * r[i] * q[i] / (t + r[i] * r[i]);
    double d = glm::length(q - x);
    glm::dvec3 w = q / r;
    return glm::dot(w, w) < 1.0 ? -d : d;
}

} // namespace lantern::test
