#include "gpu/path_tracer.h"

#include "core/error.h"
#include "io/first_hit_aovs.h"
#include "shared/bindings.h"
#include "gpu/accumulation_image.h"
#include "gpu/scene_kernel.h"
#include "vk/timer.h"

#include "shaders/pathtrace.spv.h"

#include <algorithm>
#include <chrono>
#include <string>

namespace lantern::gpu {

static_assert(kTileSize % PATHTRACE_GROUP_X == 0 && kTileSize % PATHTRACE_GROUP_Y == 0,
              "tiles are whole work groups");

PathTracer::PathTracer(vk::Context& ctx, const Scene& scene)
    : ctx_(ctx), flat_(flatten_scene(scene)) {
    buffers_ = std::make_unique<SceneBuffers>(ctx, scene, flat_);
    pipeline_ = make_scene_kernel(ctx, flat_,
                                  {"kernels/pathtrace.comp", lantern_spv_pathtrace,
                                   sizeof(lantern_spv_pathtrace), PATHTRACE_BINDING_COUNT,
                                   sizeof(shader::PassParams), "pathtrace"});
}

PathTracer::~PathTracer() = default;

Image PathTracer::render(const RenderOptions& options, RenderStats* stats,
                         std::vector<ImageLayer>* aovs) {
    auto t0 = std::chrono::steady_clock::now();
    const shader::FrameParams& frame = buffers_->frame();
    const uint32_t w = frame.width, h = frame.height;
    const PixelRect window = resolve_crop(options, w, h);
    vk::Buffer accum = make_accumulation(ctx_, w, h, 1, "the accumulation image");
    vk::Buffer aov = make_accumulation(ctx_, w, h, 2, "the AOV accumulation");
    auto bindings = buffers_->bindings();
    bindings.push_back(&accum);
    bindings.push_back(&aov);
    pipeline_->bind(bindings);

    const uint32_t x_end = window.x + window.width, y_end = window.y + window.height;
    uint32_t dispatches_per_pass = 0;
    for (uint32_t ty = window.y; ty < y_end; ty += kTileSize)
        for (uint32_t tx = window.x; tx < x_end; tx += kTileSize) dispatches_per_pass++;

    vk::GpuTimer timer(ctx_);
    RenderStats local;
    local.window = window;
    run_passes(options, w, h, [&](uint32_t begin, uint32_t count, uint32_t index) {
        try {
            ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
                timer.record_begin(cmd);
                for (uint32_t ty = window.y; ty < y_end; ty += kTileSize)
                    for (uint32_t tx = window.x; tx < x_end; tx += kTileSize) {
                        shader::PassParams pass{tx, ty, begin, count};
                        uint32_t tw = std::min(kTileSize, x_end - tx);
                        uint32_t th = std::min(kTileSize, y_end - ty);
                        pipeline_->record_dispatch(
                            cmd, (tw + PATHTRACE_GROUP_X - 1) / PATHTRACE_GROUP_X,
                            (th + PATHTRACE_GROUP_Y - 1) / PATHTRACE_GROUP_Y, 1, &pass);
                    }
                timer.record_end(cmd);
            });
        } catch (const DeviceError& e) {
            // Say what was running: the sizes are what a user can change to get past it.
            throw DeviceError(std::string(e.what()) + "; during pass " + std::to_string(index + 1) +
                              " (samples " + std::to_string(begin) + " to " +
                              std::to_string(begin + count - 1) + " of " +
                              std::to_string(window.width) + "x" + std::to_string(window.height) +
                              " pixels, " + std::to_string(dispatches_per_pass) +
                              " dispatches of up to " + std::to_string(kTileSize) + "x" +
                              std::to_string(kTileSize) + " pixels x " + std::to_string(count) +
                              " samples; --samples-per-pass lowers the work per dispatch)");
        }
        local.device_ms += timer.elapsed_ms();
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
            *aovs = first_hit_aov_layers(crop_sums, crop_aovs, !flat_.sdf_objects.empty());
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
