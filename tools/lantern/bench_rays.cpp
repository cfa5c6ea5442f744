#include "bench_rays.h"

#include "core/aabb.h"

#include "shared/math/sampling.h"
#include "shared/math/surface.h"

#include "render/primitive_bounds.h"

#include <random>

namespace lantern::cli {

namespace {

glm::vec3 scene_centre(const FlatScene& flat, float& radius) {
    const Aabb box = world_bounds(flat);
    if (box.empty()) {
        radius = 1.0f;
        return glm::vec3(0.0f);
    }
    radius = 0.5f * glm::length(box.extent());
    return box.center();
}

shader::GpuRay make_ray(glm::vec3 o, glm::vec3 d, float t_max) {
    shader::GpuRay r;
    r.origin_tmin = glm::vec4(o, 0.0f);
    r.direction_tmax = glm::vec4(d, t_max);
    return r;
}

} // namespace

std::vector<RayBatch> make_ray_batches(const Scene& scene, const FlatScene& flat,
                                       const cpu::EmbreeScene& embree, uint32_t width,
                                       uint32_t height, uint32_t seed) {
    Scene framed = scene;
    framed.film.width = width;
    framed.film.height = height;
    std::vector<RayBatch> batches(3);
    batches[0].name = "primary";
    batches[0].rays = camera_rays(make_frame_params(framed, flat));
    batches[1].name = "shadow";
    batches[1].any_hit = true;
    batches[2].name = "diffuse";
    const std::vector<shader::GpuHit> hits = embree.trace(batches[0].rays, false);

    float radius;
    glm::vec3 centre = scene_centre(flat, radius);
    const glm::vec3 sun = centre + 10.0f * radius * glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> uni(0.0f, 1.0f);
    for (size_t i = 0; i < hits.size(); ++i) {
        if (hits[i].prim == shader::INVALID_ID) continue;
        const shader::GpuRay& ray = batches[0].rays[i];
        glm::vec3 o(ray.origin_tmin), d(ray.direction_tmax);
        shader::SurfacePoint s = shader::surface_point(flat.primitives[hits[i].prim], o, d,
                                                       hits[i].t, hits[i].u, hits[i].v);
        glm::vec3 n = glm::dot(s.normal, d) < 0.0f ? s.normal : -s.normal;
        glm::vec3 origin = shader::offset_origin(s.position, n);

        glm::vec3 light = sun;
        if (!flat.point_lights.empty()) {
            light = glm::vec3(flat.point_lights[i % flat.point_lights.size()].position);
        } else if (!flat.emitters.empty()) {
            const shader::GpuEmitter& e = flat.emitters[i % flat.emitters.size()];
            light = shader::sample_primitive(e.prim, glm::vec2(uni(rng), uni(rng))).position;
        }
        glm::vec3 to_light = light - origin;
        float dist = glm::length(to_light);
        if (dist > 0.0f)
            batches[1].rays.push_back(make_ray(origin, to_light / dist, dist * (1.0f - 1e-4f)));

        glm::vec3 local = shader::sample_cosine_hemisphere(glm::vec2(uni(rng), uni(rng)));
        batches[2].rays.push_back(
            make_ray(origin, glm::normalize(shader::to_world(local, n)), shader::FLOAT_MAX));
    }
    return batches;
}

double hit_agreement(const std::vector<shader::GpuHit>& a, const std::vector<shader::GpuHit>& b,
                     bool any_hit) {
    if (a.size() != b.size()) return 0.0;
    if (a.empty()) return 1.0;
    size_t same = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        if (any_hit)
            same += (a[i].prim != shader::INVALID_ID) == (b[i].prim != shader::INVALID_ID);
        else
            same += a[i].prim == b[i].prim;
    }
    return double(same) / double(a.size());
}

} // namespace lantern::cli
