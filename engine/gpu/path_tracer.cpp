#include "gpu/path_tracer.h"

#include "core/error.h"
#include "film/first_hit_aovs.h"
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
                                   sizeof(shader::PassParams), "pathtrace"});
}

PathTracer::~PathTracer() = default;

Image PathTracer::render(const RenderOptions& options, RenderStats* stats,
                         std::vector<ImageLayer>* aovs) {
    auto t0 = std::chrono::steady_clock::now();
    vk::Context& ctx = scene_.ctx();
    const uint32_t w = frame_.width, h = frame_.height;
    const PixelRect window = resolve_crop(options, w, h);
    WindowAccumulation accumulation(ctx, window, {1, 2}, options.band_pixels);
    auto bindings = scene_.buffers().bindings();
    bindings[BINDING_FRAME] = &frame_buffer_;
    bindings.push_back(&accumulation.image(0));
    bindings.push_back(&accumulation.image(1));
    pipeline_->bind(bindings);

    RenderStats local;
    local.window = window;
    run_gpu_passes(ctx, options, w, h, accumulation, [&](VkCommandBuffer cmd,
                                                         const PixelRect& band, uint32_t begin,
                                                         uint32_t count) {
        record_tiles(cmd, *pipeline_, band, PATHTRACE_GROUP_X, PATHTRACE_GROUP_Y,
                     shader::PassParams{0, 0, begin, count, accum_window(band)});
    }, local);

    const std::vector<glm::vec4> sums = accumulation.sums(0);
    Image image = window_mean(sums, window);
    if (aovs && window.pixel_count() > 0)
        *aovs = first_hit_aov_layers(sums, accumulation.sums(1),
                                     !scene_.flat().sdf_objects.empty());
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    return image;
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
