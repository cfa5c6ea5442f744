#include "cpu/path_tracer.h"

#include "cpu/scene_context.h"
#include "sdf/marcher.h"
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

namespace {

// The C++ context of the shared integrator: what GLSL has as buffers and functions, this
// struct has as members. See the header of shared/integrators/path_integrator.h. The SDF marcher gives
// it the soft shadows and SDF ambient occlusion of shared/integrators/sphere_trace.h; the camera ray's
// steps are those Embree's SDF user geometry counts on this thread.
struct IntegratorContext : SceneContext, sdf::Marcher {
    bool trace_occluded_surfaces(vec3 o, vec3 d, float t_max) const {
        return embree->occluded_surfaces(o, d, t_max);
    }
    void sdf_steps_reset() const { sdf_steps_counter() = 0; }
    uint sdf_steps_read() const { return sdf_steps_counter(); }
#define SDF_CONTEXT 1
#include "shared/integrators/texture_eval.h"
#include "shared/integrators/environment.h"
#include "shared/integrators/path_integrator.h"
#undef SDF_CONTEXT
};

} // namespace

PathTracer::PathTracer(const PreparedScene& scene, uint32_t mode)
    : scene_(scene), frame_(scene.frame()) {
    frame_.integrator = mode;
}

PathTracer::~PathTracer() = default;

Image PathTracer::render(const RenderOptions& options, RenderStats* stats,
                         std::vector<ImageLayer>* aovs, ExactFilm* film) {
    auto t0 = std::chrono::steady_clock::now();
    const FlatScene& flat = scene_.flat();
    IntegratorContext ctx{
        scene_.context(frame_),
        sdf::Marcher{flat.sdf_objects.data(), uint32_t(flat.sdf_objects.size())}};
    const uint32_t w = frame_.width, h = frame_.height;
    const PixelRect window = resolve_crop(options, w, h);
    ExactFilm sums = make_film(flat.sdf_objects.empty() ? FilmKind::path : FilmKind::path_steps,
                               window.width, window.height);
    RenderStats local;
    local.window = window;
    // Same plan as the GPU driver (run_passes): each pixel adds one sum per pass, so the two
    // backends group and order their samples alike.
    run_passes(options, w, h, [&](uint32_t begin, uint32_t count, uint32_t) {
        tbb::parallel_for(tbb::blocked_range<uint32_t>(0, window.height),
                          [&](const tbb::blocked_range<uint32_t>& rows) {
            IntegratorContext local_ctx = ctx;
            for (uint32_t y = rows.begin(); y != rows.end(); ++y)
                for (uint32_t x = 0; x < window.width; ++x) {
                    glm::i64vec2* pixel =
                        sums.sums.data() + (size_t(y) * window.width + x) * PATH_SUM_CHANNELS;
                    for (uint32_t s = begin; s < begin + count; ++s) {
                        IntegratorContext::FirstHit first;
                        const vec3 c = local_ctx.pixel_sample(window.x + x, window.y + y, s, first);
                        for (uint32_t k = 0; k < 3; ++k)
                            exact_accumulate(pixel[PATH_SUM_RADIANCE + k], c[k]);
                        for (uint32_t k = PATH_SUM_ALBEDO; k < PATH_SUM_CHANNELS; ++k)
                            exact_accumulate(pixel[k], local_ctx.aov_channel(first, k));
                    }
                    pixel[PATH_SUM_COUNT] =
                        exact_add(pixel[PATH_SUM_COUNT], exact_from_count(count));
                }
        });
    }, local);
    DevelopedFilm developed = develop(sums);
    if (aovs) *aovs = std::move(developed.layers);
    if (film) *film = std::move(sums);
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    return std::move(developed.beauty);
}

} // namespace lantern::cpu
