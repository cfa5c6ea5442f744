// The tile and pass loop of every GPU integrator, on engine/core/render's plan: a pass is
// one submission that dispatches a kernel over the tiles of the window (at most kTileSize²
// pixels each), timed by GPU timestamps; a failed pass is reported with what it was doing.
#pragma once

#include "core/render.h"
#include "gpu/accumulation_image.h"
#include "render/flat_scene.h"
#include "vk/pipeline.h"

#include <functional>
#include <string>

namespace lantern::gpu {

inline uint32_t group_count(uint32_t n, uint32_t group_size) {
    return (n + group_size - 1) / group_size;
}

// Records `pipeline` over the tiles of `window` with work groups of group_x × group_y
// pixels; `params` are the push constants, whose first two fields (tile_x, tile_y) are set
// per tile.
template <class Params>
void record_tiles(VkCommandBuffer cmd, const vk::ComputePipeline& pipeline, const PixelRect& window,
                  uint32_t group_x, uint32_t group_y, Params params) {
    for (const PixelRect& tile : tiles_of(window)) {
        params.tile_x = tile.x;
        params.tile_y = tile.y;
        pipeline.record_dispatch(cmd, group_count(tile.width, group_x),
                                 group_count(tile.height, group_y), 1, &params);
    }
}

// Mesa's llvmpipe (lavapipe; Mesa 22.3 in Debian 12) keeps one loop counter per shader
// invocation batch for all its loops together and ends every loop once 65,535 iterations
// have run (gallivm's loop limiter), silently: a pass of many samples truncates the later
// samples' loops. Kernels over scenes whose primitive tests loop per ray (CSG trees, implicit
// surfaces traced directly: flat.csg_count) therefore render one sample per pass on a CPU
// device, unless `options` asks for a number of samples per pass itself.
RenderOptions within_loop_limit(const vk::Context& ctx, const FlatScene& flat, RenderOptions options);

// run_passes for the GPU: each pass is one submission of what `record(cmd, sample_begin,
// sample_count)` records, timed (stats.device_ms sums the passes). A DeviceError in a pass
// is rethrown naming the pass, its samples, the window and `what_lowers_it`.
void run_gpu_passes(vk::Context& ctx, const RenderOptions& options, uint32_t frame_width,
                    uint32_t frame_height, const PixelRect& window,
                    const std::function<void(VkCommandBuffer, uint32_t, uint32_t)>& record,
                    RenderStats& stats,
                    const std::string& what_lowers_it = "--samples-per-pass lowers the work per "
                                                        "dispatch");

// The same for kernels that add to a WindowAccumulation: each pass is one submission per
// band of it (one when the window fits the device), of what `record(cmd, band,
// sample_begin, sample_count)` records over that band.
void run_gpu_passes(vk::Context& ctx, const RenderOptions& options, uint32_t frame_width,
                    uint32_t frame_height, WindowAccumulation& accumulation,
                    const std::function<void(VkCommandBuffer, const PixelRect&, uint32_t,
                                             uint32_t)>& record,
                    RenderStats& stats,
                    const std::string& what_lowers_it = "--samples-per-pass lowers the work per "
                                                        "dispatch");
// Submits what a function records into one command buffer, timed, and waits for it.
using Submit = std::function<void(const std::function<void(VkCommandBuffer)>&)>;
// The same where a band's pass may take several submissions (a stage loop whose length the
// device decides: the wavefront's Whitted ray trees): `run(band, sample_begin,
// sample_count, submit)` calls `submit` for each.
void run_gpu_passes(vk::Context& ctx, const RenderOptions& options, uint32_t frame_width,
                    uint32_t frame_height, WindowAccumulation& accumulation,
                    const std::function<void(const PixelRect&, uint32_t, uint32_t,
                                             const Submit&)>& run,
                    RenderStats& stats,
                    const std::string& what_lowers_it = "--samples-per-pass lowers the work per "
                                                        "dispatch");

} // namespace lantern::gpu
