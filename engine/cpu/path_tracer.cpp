#include "cpu/path_tracer.h"

#include "shared/camera.h"
#include "shared/rng.h"
#include "shared/sobol.h"
#include "shared/surface.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>

namespace lantern::cpu {

using namespace shader;

namespace {

// The C++ context of the shared integrator: what GLSL has as buffers and functions, this
// struct has as members. See the header of shared/path_integrator.h.
struct IntegratorContext {
    FrameParams frame;
    const GpuPrimitive* primitives;
    const GpuMaterial* materials;
    const GpuEmitter* emitters;
    const GpuPointLight* point_lights;
    const EmbreeScene* embree;

    bool trace_closest(vec3 o, vec3 d, float t_max, float& t, uint& prim_index, float& u,
                       float& v) const {
        return embree->closest(o, d, t_max, t, prim_index, u, v);
    }
    bool trace_occluded(vec3 o, vec3 d, float t_max) const { return embree->occluded(o, d, t_max); }

#include "shared/path_integrator.h"
};

} // namespace

PathTracer::PathTracer(const Scene& scene) : flat_(flatten_scene(scene)) {
    frame_ = make_frame_params(scene, flat_);
    embree_ = std::make_unique<EmbreeScene>(flat_);
}

PathTracer::~PathTracer() = default;

Image PathTracer::render(const RenderOptions& options, RenderStats* stats) {
    auto t0 = std::chrono::steady_clock::now();
    IntegratorContext ctx{frame_,
                          flat_.primitives.data(),
                          flat_.materials.data(),
                          flat_.emitters.data(),
                          flat_.point_lights.data(),
                          embree_.get()};
    const uint32_t w = frame_.width, h = frame_.height;
    std::vector<glm::vec4> sums(size_t(w) * h, glm::vec4(0.0f));
    const uint32_t per_pass = samples_per_pass(w, h, options.spp);
    RenderStats local;
    uint32_t done = 0;
    while (done < options.spp) {
        if (options.cancel && options.cancel->load()) break;
        uint32_t count = std::min(per_pass, options.spp - done);
        uint32_t begin = options.sample_offset + done;
        tbb::parallel_for(tbb::blocked_range<uint32_t>(0, h), [&](const tbb::blocked_range<uint32_t>& rows) {
            IntegratorContext local_ctx = ctx;
            for (uint32_t y = rows.begin(); y != rows.end(); ++y)
                for (uint32_t x = 0; x < w; ++x)
                    sums[size_t(y) * w + x] +=
                        glm::vec4(local_ctx.pixel_radiance_sum(x, y, begin, count), float(count));
        });
        local.passes++;
        done += count;
        if (options.progress) options.progress(done, options.spp);
    }
    Image image = make_image(w, h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            glm::vec4 s = sums[size_t(y) * w + x];
            image.set(x, y, s.w > 0.0f ? glm::vec3(s) / s.w : glm::vec3(0.0f));
        }
    local.samples_per_pixel = done;
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    return image;
}

} // namespace lantern::cpu
