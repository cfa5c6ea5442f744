#include "gpu/path_tracer.h"

#include "shared/bindings.h"
#include "vk/timer.h"

#include "shaders/pathtrace.spv.h"

#include <algorithm>
#include <chrono>

namespace lantern::gpu {

PathTracer::PathTracer(vk::Context& ctx, const Scene& scene)
    : ctx_(ctx), flat_(flatten_scene(scene)) {
    buffers_ = std::make_unique<SceneBuffers>(ctx, scene, flat_);
    pipeline_ = std::make_unique<vk::ComputePipeline>(ctx, lantern_spv_pathtrace,
                                                      sizeof(lantern_spv_pathtrace),
                                                      PATHTRACE_BINDING_COUNT,
                                                      sizeof(shader::PassParams), "pathtrace");
}

PathTracer::~PathTracer() = default;

Image PathTracer::render(const RenderOptions& options, RenderStats* stats) {
    auto t0 = std::chrono::steady_clock::now();
    const shader::FrameParams& frame = buffers_->frame();
    const uint32_t w = frame.width, h = frame.height;
    vk::Buffer accum(ctx_, VkDeviceSize(w) * h * sizeof(glm::vec4), "the accumulation image");
    accum.fill_zero();
    vk::Buffer aov(ctx_, VkDeviceSize(w) * h * 2 * sizeof(glm::vec4), "the AOV accumulation");
    aov.fill_zero();
    auto bindings = buffers_->bindings();
    bindings.push_back(&accum);
    bindings.push_back(&aov);
    pipeline_->bind(bindings);

    const uint32_t per_pass = samples_per_pass(w, h, options.spp, dispatch_budget);
    vk::GpuTimer timer(ctx_);
    RenderStats local;
    uint32_t done = 0;
    while (done < options.spp) {
        if (options.cancel && options.cancel->load()) break;
        uint32_t count = std::min(per_pass, options.spp - done);
        ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
            timer.record_begin(cmd);
            for (uint32_t ty = 0; ty < h; ty += kTileSize)
                for (uint32_t tx = 0; tx < w; tx += kTileSize) {
                    shader::PassParams pass{tx, ty, options.sample_offset + done, count};
                    uint32_t tw = std::min(kTileSize, w - tx);
                    uint32_t th = std::min(kTileSize, h - ty);
                    pipeline_->record_dispatch(cmd, (tw + PATHTRACE_GROUP_X - 1) / PATHTRACE_GROUP_X,
                                               (th + PATHTRACE_GROUP_Y - 1) / PATHTRACE_GROUP_Y, 1,
                                               &pass);
                }
            timer.record_end(cmd);
        });
        local.device_ms += timer.elapsed_ms();
        local.passes++;
        done += count;
        if (options.progress) options.progress(done, options.spp);
    }

    std::vector<glm::vec4> sums = accum.download_vector<glm::vec4>(size_t(w) * h);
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

} // namespace lantern::gpu
