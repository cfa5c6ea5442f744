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
    vk::Buffer accum = make_accumulation(ctx, w, h, 1, "the accumulation image");
    vk::Buffer aov = make_accumulation(ctx, w, h, 2, "the AOV accumulation");
    auto bindings = scene_.buffers().bindings();
    bindings[BINDING_FRAME] = &frame_buffer_;
    bindings.push_back(&accum);
    bindings.push_back(&aov);
    pipeline_->bind(bindings);

    RenderStats local;
    local.window = window;
    run_gpu_passes(ctx, options, w, h, window, [&](VkCommandBuffer cmd, uint32_t begin,
                                                   uint32_t count) {
        record_tiles(cmd, *pipeline_, window, PATHTRACE_GROUP_X, PATHTRACE_GROUP_Y,
                     shader::PassParams{0, 0, begin, count});
    }, local);

    const std::vector<glm::vec4> sums = download_window_rows(accum, w, window);
    Image image = window_mean(sums, w, window);
    if (window.pixel_count() > 0) {
        if (aovs) {
            const std::vector<glm::vec4> rows = download_window_rows(aov, w, window, 2);
            std::vector<glm::vec4> crop_sums, crop_aovs;
            for (uint32_t y = 0; y < window.height; ++y)
                for (uint32_t x = 0; x < window.width; ++x) {
                    size_t i = size_t(y) * w + window.x + x;
                    crop_sums.push_back(sums[i]);
                    crop_aovs.push_back(rows[2 * i]);
                    crop_aovs.push_back(rows[2 * i + 1]);
                }
            *aovs = first_hit_aov_layers(crop_sums, crop_aovs, !scene_.flat().sdf_objects.empty());
        }
    }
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
