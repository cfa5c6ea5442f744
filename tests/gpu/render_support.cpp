#include "render_support.h"

#include "gpu_support.h"

#include "cpu/path_tracer.h"
#include "gpu/path_tracer.h"
#include "gpu/ray_tracer.h"
#include "scene/flat_scene.h"

#include <cmath>

namespace lantern::test {

Image render_gpu(const Scene& scene, uint32_t spp, uint32_t sample_offset) {
    gpu::PathTracer tracer(gpu_context(), scene);
    RenderOptions o;
    o.spp = spp;
    o.sample_offset = sample_offset;
    return tracer.render(o);
}

Image render_embree(const Scene& scene, uint32_t spp, uint32_t sample_offset) {
    cpu::PathTracer tracer(scene);
    RenderOptions o;
    o.spp = spp;
    o.sample_offset = sample_offset;
    return tracer.render(o);
}

HitAgreement compare_primary_hits(const Scene& scene) {
    FlatScene flat = flatten_scene(scene);
    auto rays = camera_rays(make_frame_params(scene, flat));
    gpu::RayTracer gpu_tracer(gpu_context(), scene);
    auto gpu_hits = gpu_tracer.trace(rays, false);
    cpu::EmbreeScene embree(flat);
    auto cpu_hits = embree.trace(rays, false);
    HitAgreement a;
    a.rays = rays.size();
    for (size_t i = 0; i < rays.size(); ++i) {
        if (gpu_hits[i].prim != cpu_hits[i].prim) continue;
        a.same_prim++;
        if (gpu_hits[i].prim == shader::INVALID_ID) continue;
        a.hits++;
        double rel = std::abs(double(gpu_hits[i].t) - cpu_hits[i].t) / std::abs(double(cpu_hits[i].t));
        a.max_rel_t_error = std::max(a.max_rel_t_error, rel);
    }
    return a;
}

} // namespace lantern::test
