// The ray set the CSG and traced-implicit GPU tests trace on both backends: `count` rays,
// half from well outside (a cube of half-size `far` about `centre`) and half from points near
// the shapes (a box of half-sizes `near` about `centre`, many inside them); then, where those
// hit a PRIM_CSG primitive in Embree, one ray from just inside into the shape (as a refracted
// ray leaves: even indices from `outside`) and one from just outside away from it (as a
// reflected, shadow or AO ray leaves), offset as shared/math/surface.h offset_origin does;
// then all of them again with a short reach (the second half), as AO and shadow rays have.
#pragma once

#include "cpu/embree_scene.h"
#include "render/flat_scene.h"
#include "shared/data/sdf_hit.h"
#include "shared/math/surface.h"

#include <glm/geometric.hpp>

#include <random>
#include <vector>

namespace lantern::test {

struct CsgRays {
    std::vector<shader::GpuRay> rays;
    size_t outside = 0; // the first rays, from outside and near; those after leave hits
};

inline CsgRays csg_rays(const FlatScene& flat, cpu::EmbreeScene& embree, glm::vec3 centre,
                        float far, glm::vec3 near, int count, uint32_t seed) {
    CsgRays out;
    std::vector<shader::GpuRay>& rays = out.rays;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < count; ++i) {
        const glm::vec3 o = i % 2 ? centre + far * glm::vec3(u(rng), u(rng), u(rng))
                                  : centre + near * glm::vec3(u(rng), u(rng), u(rng));
        const glm::vec3 d =
            glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0.0f, 1e-3f, 0.0f));
        shader::GpuRay r;
        r.origin_tmin = glm::vec4(o, 0.0f);
        r.direction_tmax = glm::vec4(d, 1e30f);
        rays.push_back(r);
    }
    out.outside = rays.size();
    const std::vector<shader::GpuHit> first = embree.trace(rays, false);
    for (size_t i = 0, n = rays.size(); i < n; ++i) {
        if (first[i].prim == shader::INVALID_ID ||
            shader::prim_kind(flat.primitives[first[i].prim]) != shader::PRIM_CSG)
            continue;
        const glm::vec3 normal = shader::sdf_decode_normal(first[i].u);
        const glm::vec3 p =
            glm::vec3(rays[i].origin_tmin) + first[i].t * glm::vec3(rays[i].direction_tmax);
        glm::vec3 d = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        if (glm::dot(d, normal) > 0.0f) d = -d;
        shader::GpuRay r;
        r.origin_tmin = glm::vec4(shader::offset_origin(p, -normal), 0.0f);
        r.direction_tmax = glm::vec4(d, 1e30f);
        rays.push_back(r);
        r.origin_tmin = glm::vec4(shader::offset_origin(p, normal), 0.0f);
        r.direction_tmax = glm::vec4(-d, 1e30f);
        rays.push_back(r);
    }
    for (size_t i = 0, n = rays.size(); i < n; ++i) {
        shader::GpuRay r = rays[i];
        r.direction_tmax.w = 0.05f + 0.5f * (u(rng) + 1.0f);
        rays.push_back(r);
    }
    return out;
}

} // namespace lantern::test
