#include "cpu/ao.h"

#include "cpu/scene_context.h"

#include "render/ao_settings.h"
#include "shared/math/bsdf.h"
#include "shared/math/camera.h"
#include "shared/math/noise.h"
#include "shared/math/rng.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>

namespace lantern::cpu {

using namespace shader;

// The C++ context of the shared AO code (as IntegratorContext in path_tracer.cpp): GLSL's
// buffers are member arrays, the ray queries Embree's.
struct AmbientOcclusion::Context : SceneContext {
    const GpuGBufferTexel* gbuffer = nullptr;
    const float* ssao_raw = nullptr;

#include "shared/integrators/texture_eval.h"
#include "shared/integrators/environment.h"
#include "shared/integrators/path_integrator.h"
#include "shared/integrators/gbuffer.h"
#include "shared/integrators/ssao.h"
};

namespace {

// Runs f(x, y) for every pixel of `window`, rows on all cores.
template <class F> void for_pixels(PixelRect window, const F& f) {
    tbb::parallel_for(tbb::blocked_range<uint32_t>(window.y, window.y + window.height),
                      [&](const tbb::blocked_range<uint32_t>& rows) {
                          for (uint32_t y = rows.begin(); y != rows.end(); ++y)
                              for (uint32_t x = window.x; x < window.x + window.width; ++x)
                                  f(x, y);
                      });
}

} // namespace

AmbientOcclusion::AmbientOcclusion(const PreparedScene& scene)
    : scene_(scene), settings_(resolve_ao_settings(scene.scene().ao, scene.flat())),
      frame_(scene.frame()) {
}

AmbientOcclusion::~AmbientOcclusion() = default;

AmbientOcclusion::Context AmbientOcclusion::make_context() const {
    return Context{scene_.context(), gbuffer_.data(), nullptr};
}

const std::vector<GpuGBufferTexel>& AmbientOcclusion::gbuffer() {
    if (!gbuffer_.empty() || frame_.width == 0) return gbuffer_;
    std::vector<GpuGBufferTexel> texels(size_t(frame_.width) * frame_.height);
    const Context ctx = make_context();
    for_pixels(PixelRect{0, 0, frame_.width, frame_.height}, [&](uint32_t x, uint32_t y) {
        Context local = ctx;
        texels[size_t(y) * frame_.width + x] = local.gbuffer_texel(x, y);
    });
    gbuffer_ = std::move(texels);
    hit_.resize(gbuffer_.size());
    for (size_t i = 0; i < gbuffer_.size(); ++i) hit_[i] = gbuffer_[i].position_depth.w > 0.0f;
    return gbuffer_;
}

AoFrame AmbientOcclusion::ssao(RenderStats* stats) {
    auto t0 = std::chrono::steady_clock::now();
    gbuffer();
    const PixelRect all{0, 0, frame_.width, frame_.height};
    const AoPassParams p = ao_pass_params(settings_);
    std::vector<float> raw(all.pixel_count()), blurred(all.pixel_count());
    Context ctx = make_context();
    for_pixels(all, [&](uint32_t x, uint32_t y) {
        Context local = ctx;
        raw[size_t(y) * frame_.width + x] = local.ssao_pixel(x, y, p);
    });
    if (settings_.blur > 0) {
        ctx.ssao_raw = raw.data();
        for_pixels(all, [&](uint32_t x, uint32_t y) {
            Context local = ctx;
            blurred[size_t(y) * frame_.width + x] = local.ssao_blur_pixel(x, y, p);
        });
    } else {
        blurred = raw;
    }
    AoFrame out{frame_.width, frame_.height, std::move(blurred), hit_};
    if (stats) {
        *stats = RenderStats{};
        stats->samples_per_pixel = stats->passes = stats->samples_per_pass = 1;
        stats->window = all;
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return out;
}

AoFrame AmbientOcclusion::rtao(const RenderOptions& options, RenderStats* stats) {
    auto t0 = std::chrono::steady_clock::now();
    gbuffer();
    const PixelRect window = resolve_crop(options, frame_.width, frame_.height);
    std::vector<glm::vec2> sums(size_t(frame_.width) * frame_.height, glm::vec2(0.0f));
    RenderOptions plan = options;
    plan.dispatch_budget = std::max<uint64_t>(1, options.dispatch_budget / settings_.samples);
    const Context ctx = make_context();
    RenderStats local;
    local.window = window;
    run_passes(plan, frame_.width, frame_.height, [&](uint32_t begin, uint32_t count, uint32_t) {
        for_pixels(window, [&](uint32_t x, uint32_t y) {
            Context c = ctx;
            size_t i = size_t(y) * frame_.width + x;
            const GpuGBufferTexel& g = gbuffer_[i];
            sums[i] += c.rtao_samples(g.position_depth, vec3(g.normal), uint(i), begin, count,
                                      settings_.samples, settings_.max_distance);
        });
    }, local);
    std::vector<float> values(sums.size(), 1.0f);
    for (size_t i = 0; i < sums.size(); ++i)
        if (sums[i].y > 0.0f) values[i] = sums[i].x / sums[i].y;
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    return AoFrame{frame_.width, frame_.height, std::move(values), hit_};
}

} // namespace lantern::cpu
