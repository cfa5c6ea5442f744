#include "gpu/path_tracer.h"

#include "core/error.h"
#include "shared/data/bindings.h"
#include "gpu/accumulation_image.h"
#include "gpu/passes.h"
#include "gpu/scene_kernel.h"

#include "shaders/pathtrace.spv.h"

#include <chrono>

namespace lantern::gpu {

static_assert(kTileSize % PATHTRACE_GROUP_X == 0 && kTileSize % PATHTRACE_GROUP_Y == 0,
              "tiles are whole work groups");

PathTracer::PathTracer(const PreparedScene& scene, uint32_t mode)
    : scene_(scene), frame_(scene.frame()) {
    frame_.integrator = mode;
    frame_buffer_ = vk::make_buffer(scene.ctx(), std::vector<shader::FrameParams>{frame_},
                                    "the frame");
    pipeline_ = make_scene_kernel(scene.ctx(), scene.flat(),
                                  {"kernels/pathtrace.comp", lantern_spv_pathtrace,
                                   sizeof(lantern_spv_pathtrace), PATHTRACE_BINDING_COUNT,
                                   sizeof(shader::PassParams), "pathtrace"},
                                  mode);
}

PathTracer::~PathTracer() = default;

Image PathTracer::render(const RenderOptions& options, RenderStats* stats,
                         std::vector<ImageLayer>* aovs, ExactFilm* film) {
    auto t0 = std::chrono::steady_clock::now();
    vk::Context& ctx = scene_.ctx();
    const uint32_t w = frame_.width, h = frame_.height;
    const PixelRect window = resolve_crop(options, w, h);
    WindowAccumulation accumulation(ctx, window,
                                    {PATH_SUM_BEAUTY, PATH_SUM_CHANNELS - PATH_SUM_BEAUTY},
                                    options.band_pixels);
    auto bindings = scene_.buffers().bindings();
    bindings[BINDING_FRAME] = &frame_buffer_;
    bindings.push_back(&accumulation.image(0));
    bindings.push_back(&accumulation.image(1));
    pipeline_->bind(bindings);

    RenderStats local;
    local.window = window;
    run_gpu_passes(ctx, within_loop_limit(ctx, scene_.flat(), options), w, h, accumulation, [&](VkCommandBuffer cmd,
                                                         const PixelRect& band, uint32_t begin,
                                                         uint32_t count) {
        record_tiles(cmd, *pipeline_, band, PATHTRACE_GROUP_X, PATHTRACE_GROUP_Y,
                     shader::PassParams{0, 0, begin, count, accum_window(band)});
    }, local);

    const bool steps = !scene_.flat().sdf_objects.empty();
    ExactFilm sums = window.pixel_count() == 0
                         ? make_film(steps ? FilmKind::path_steps : FilmKind::path,
                                     window.width, window.height)
                         : path_film(accumulation.take_sums(0), accumulation.take_sums(1),
                                     window.width, window.height, steps);
    DevelopedFilm developed = develop(sums);
    if (aovs) *aovs = std::move(developed.layers);
    if (film) *film = std::move(sums);
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    return std::move(developed.beauty);
}

uint64_t dispatch_budget_for(const vk::Context& ctx) {
    // Path samples per dispatch. A discrete GPU runs a million short paths in a few
    // milliseconds and wants more per submission to amortize it; CPU devices (lavapipe)
    // and integrated GPUs keep the default, which bounds a pass to well under a second.
    const VkPhysicalDeviceType type = ctx.properties().deviceType;
    uint64_t budget = kDefaultDispatchBudget;
    if (type == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) budget = kDefaultDispatchBudget * 4;
    return budget;
}

} // namespace lantern::gpu
