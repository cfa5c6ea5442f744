// Random primitive soups and rays for the BVH tests (CPU and GPU layouts alike).
#pragma once

#include "render/flat_scene.h"
#include "shared/math/intersect.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace lantern::test {

// `triangles` small triangles and `spheres` spheres scattered in [-10, 10]^3, all with
// material 0 (a Scene, so that both backends can be built from it).
inline Scene random_soup(size_t triangles, size_t spheres, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-10.0f, 10.0f), small(-0.8f, 0.8f), rad(0.05f, 0.6f);
    Scene s;
    s.materials.push_back(Material{});
    TriangleMesh mesh;
    for (size_t i = 0; i < triangles; ++i) {
        glm::vec3 c(pos(rng), pos(rng), pos(rng));
        for (int k = 0; k < 3; ++k) {
            mesh.indices.push_back(uint32_t(mesh.positions.size()));
            mesh.positions.push_back(c + glm::vec3(small(rng), small(rng), small(rng)));
        }
    }
    if (triangles) s.meshes.push_back(mesh);
    for (size_t i = 0; i < spheres; ++i)
        s.spheres.push_back(Sphere{glm::vec3(pos(rng), pos(rng), pos(rng)), rad(rng), 0});
    return s;
}

// Rays from random points in [-12, 12]^3 in uniformly random directions, with a random
// t_max for a fifth of them (the rest unbounded).
inline std::vector<shader::GpuRay> random_rays(size_t count, uint32_t seed, float extent = 12.0f) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-extent, extent), uni(0.0f, 1.0f);
    std::vector<shader::GpuRay> rays(count);
    for (auto& r : rays) {
        glm::vec3 o(pos(rng), pos(rng), pos(rng));
        float z = 1.0f - 2.0f * uni(rng), phi = 6.2831853f * uni(rng);
        float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
        glm::vec3 d(s * std::cos(phi), s * std::sin(phi), z);
        float t_max = uni(rng) < 0.2f ? 1.0f + 20.0f * uni(rng) : shader::FLOAT_MAX;
        r.origin_tmin = glm::vec4(o, 0.0f);
        r.direction_tmax = glm::vec4(d, t_max);
    }
    return rays;
}

} // namespace lantern::test

namespace lantern::test {

// The reference answer by testing every primitive (shared/math/intersect.h): the closest hit's
// global id and t, or for any-hit rays prim 0 when anything is hit.
inline shader::GpuHit brute_force_hit(const FlatScene& flat, const shader::GpuRay& ray,
                                      bool any_hit) {
    glm::vec3 o(ray.origin_tmin), d(ray.direction_tmax);
    shader::GpuHit hit{ray.direction_tmax.w, shader::INVALID_ID, 0.0f, 0.0f};
    for (const shader::GpuPrimitive& p : flat.primitives) {
        float t, u, v;
        if (!shader::intersect_primitive(p, o, d, hit.t, t, u, v)) continue;
        hit = {t, shader::prim_global_id(p), u, v};
        if (any_hit) {
            hit.prim = 0;
            break;
        }
    }
    return hit;
}

} // namespace lantern::test
