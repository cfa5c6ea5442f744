#include "render_ao.h"

#include "cpu/ao.h"
#include "gpu/ao.h"

namespace lantern::cli {

RenderOutput render_ao(const Scene& scene, Backend backend, vk::Context* ctx,
                       const RenderOptions& options) {
    RenderOutput out;
    AoFrame frame;
    if (backend == Backend::gpu) {
        gpu::AmbientOcclusion ao(*ctx, scene);
        frame = ao.rtao(options, &out.stats);
    } else {
        cpu::AmbientOcclusion ao(scene);
        frame = ao.rtao(options, &out.stats);
    }
    ao_render_output(frame, out.stats.window, out.beauty, out.layers);
    return out;
}

// One pass: SSAO is a function of the G-buffer, so more samples per pixel would repeat it.
RenderOutput render_ssao(const Scene& scene, Backend backend, vk::Context* ctx,
                         const RenderOptions& options) {
    RenderOutput out;
    AoFrame frame;
    if (backend == Backend::gpu) {
        gpu::AmbientOcclusion ao(*ctx, scene);
        frame = ao.ssao(&out.stats);
    } else {
        cpu::AmbientOcclusion ao(scene);
        frame = ao.ssao(&out.stats);
    }
    out.stats.window = resolve_crop(options, frame.width, frame.height);
    ao_render_output(frame, out.stats.window, out.beauty, out.layers);
    return out;
}

} // namespace lantern::cli
