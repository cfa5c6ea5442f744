#include "gpu/passes.h"

#include "core/error.h"
#include "vk/timer.h"

namespace lantern::gpu {

namespace {

// run_passes where pass `index` is `submit(begin, count, timer)`, and a DeviceError in it
// names the pass.
void run_timed_passes(vk::Context& ctx, const RenderOptions& options, uint32_t frame_width,
                      uint32_t frame_height, const PixelRect& window,
                      const std::function<void(uint32_t, uint32_t, vk::GpuTimer&)>& submit,
                      RenderStats& stats, const std::string& what_lowers_it) {
    const size_t dispatches = tiles_of(window).size();
    vk::GpuTimer timer(ctx);
    run_passes(options, frame_width, frame_height,
               [&](uint32_t begin, uint32_t count, uint32_t index) {
        try {
            submit(begin, count, timer);
        } catch (const DeviceError& e) {
            // Say what was running: the sizes are what a user can change to get past it.
            throw DeviceError(std::string(e.what()) + "; during pass " + std::to_string(index + 1) +
                              " (samples " + std::to_string(begin) + " to " +
                              std::to_string(begin + count - 1) + " of " +
                              std::to_string(window.width) + "x" + std::to_string(window.height) +
                              " pixels, " + std::to_string(dispatches) + " dispatches of up to " +
                              std::to_string(kTileSize) + "x" + std::to_string(kTileSize) +
                              " pixels x " + std::to_string(count) + " samples; " +
                              what_lowers_it + ")");
        }
    }, stats);
}

} // namespace

RenderOptions within_loop_limit(const vk::Context& ctx, const FlatScene& flat, RenderOptions options) {
    if (ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU && flat.csg_count > 0 &&
        options.samples_per_pass == 0)
        options.samples_per_pass = 1;
    return options;
}

void run_gpu_passes(vk::Context& ctx, const RenderOptions& options, uint32_t frame_width,
                    uint32_t frame_height, const PixelRect& window,
                    const std::function<void(VkCommandBuffer, uint32_t, uint32_t)>& record,
                    RenderStats& stats, const std::string& what_lowers_it) {
    run_timed_passes(ctx, options, frame_width, frame_height, window,
                     [&](uint32_t begin, uint32_t count, vk::GpuTimer& timer) {
        ctx.submit_and_wait([&](VkCommandBuffer cmd) {
            timer.record_begin(cmd);
            record(cmd, begin, count);
            timer.record_end(cmd);
        });
        stats.device_ms += timer.elapsed_ms();
    }, stats, what_lowers_it);
}

void run_gpu_passes(vk::Context& ctx, const RenderOptions& options, uint32_t frame_width,
                    uint32_t frame_height, WindowAccumulation& accumulation,
                    const std::function<void(VkCommandBuffer, const PixelRect&, uint32_t,
                                             uint32_t)>& record,
                    RenderStats& stats, const std::string& what_lowers_it) {
    run_gpu_passes(ctx, options, frame_width, frame_height, accumulation,
                   [&](const PixelRect& band, uint32_t begin, uint32_t count, const Submit& submit) {
        submit([&](VkCommandBuffer cmd) { record(cmd, band, begin, count); });
    }, stats, what_lowers_it);
}

void run_gpu_passes(vk::Context& ctx, const RenderOptions& options, uint32_t frame_width,
                    uint32_t frame_height, WindowAccumulation& accumulation,
                    const std::function<void(const PixelRect&, uint32_t, uint32_t,
                                             const Submit&)>& run,
                    RenderStats& stats, const std::string& what_lowers_it) {
    stats.bands = uint32_t(accumulation.bands().size());
    run_timed_passes(ctx, options, frame_width, frame_height, accumulation.window(),
                     [&](uint32_t begin, uint32_t count, vk::GpuTimer& timer) {
        const Submit submit = [&](const std::function<void(VkCommandBuffer)>& record) {
            ctx.submit_and_wait([&](VkCommandBuffer cmd) {
                timer.record_begin(cmd);
                record(cmd);
                timer.record_end(cmd);
            });
            stats.device_ms += timer.elapsed_ms();
        };
        for (size_t b = 0; b < accumulation.bands().size(); ++b) {
            accumulation.begin_band(b);
            run(accumulation.bands()[b], begin, count, submit);
            accumulation.end_band(b);
        }
    }, stats, what_lowers_it);
}

} // namespace lantern::gpu
