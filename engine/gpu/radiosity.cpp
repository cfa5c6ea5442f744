#include "gpu/radiosity.h"

#include "gpu/accumulation_image.h"
#include "shared/radiosity_bindings.h"
#include "vk/timer.h"

#include "shaders/radiosity_display.spv.h"

#include <algorithm>
#include <chrono>

namespace lantern::gpu {

static_assert(kTileSize % RAD_DISPLAY_GROUP_X == 0 && kTileSize % RAD_DISPLAY_GROUP_Y == 0,
              "tiles are whole work groups");

Radiosity::Radiosity(vk::Context& ctx, const Scene& scene)
    : ctx_(ctx), scene_(scene), flat_(flatten_scene(scene)) {
    buffers_ = std::make_unique<SceneBuffers>(ctx, scene, flat_);
    form_factors_ =
        std::make_unique<RadiosityFormFactors>(ctx, *buffers_, scene.radiosity, scene.film.seed);
    display_ = std::make_unique<vk::ComputePipeline>(
        ctx, lantern_spv_radiosity_display, sizeof(lantern_spv_radiosity_display),
        RAD_DISPLAY_BINDING_COUNT, sizeof(shader::RadiosityDisplayParams), "radiosity_display");
}

Radiosity::~Radiosity() = default;

const radiosity::RadiositySolution& Radiosity::solve() {
    if (!solution_) solution_ = radiosity::solve_radiosity(scene_, flat_, *form_factors_);
    return *solution_;
}

Image Radiosity::render(const RenderOptions& options, RenderStats* stats) {
    auto t0 = std::chrono::steady_clock::now();
    const radiosity::RadiositySolution& sol = solve();
    vk::Buffer nodes =
        vk::make_buffer(ctx_, radiosity::gpu_patch_nodes(sol.mesh), "the patch trees");
    vk::Buffer roots = vk::make_buffer(ctx_, sol.mesh.root_node_of_prim, "the patch roots");
    vk::Buffer shading = vk::make_buffer(ctx_, sol.shading.elements, "the element shading");
    vk::Buffer vertices =
        vk::make_buffer(ctx_, sol.shading.vertex_radiance, "the vertex radiances");
    // Spare bindings of the form-factor kernels' slots, which the display does not read.
    vk::Buffer unused(ctx_, 16, "an unused binding");

    const shader::FrameParams& frame = buffers_->frame();
    const uint32_t w = frame.width, h = frame.height;
    const PixelRect window = resolve_crop(options, w, h);
    vk::Buffer accum = make_accumulation(ctx_, w, h, 1, "the accumulation image");
    auto bindings = buffers_->bindings();
    for (const vk::Buffer* b :
         {&unused, &unused, &unused, &nodes, &roots, &shading, &vertices, &accum})
        bindings.push_back(b);
    display_->bind(bindings);

    const uint32_t mode =
        scene_.radiosity.final_gather ? shader::DISPLAY_FINAL_GATHER : shader::DISPLAY_GOURAUD;
    const uint32_t x_end = window.x + window.width, y_end = window.y + window.height;
    vk::GpuTimer timer(ctx_);
    RenderStats local;
    local.window = window;
    run_passes(
        options, w, h,
        [&](uint32_t begin, uint32_t count, uint32_t) {
            ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
                timer.record_begin(cmd);
                for (uint32_t ty = window.y; ty < y_end; ty += kTileSize)
                    for (uint32_t tx = window.x; tx < x_end; tx += kTileSize) {
                        shader::RadiosityDisplayParams pass{tx, ty, begin, count, mode, 0, 0, 0};
                        uint32_t tw = std::min(kTileSize, x_end - tx);
                        uint32_t th = std::min(kTileSize, y_end - ty);
                        display_->record_dispatch(
                            cmd, (tw + RAD_DISPLAY_GROUP_X - 1) / RAD_DISPLAY_GROUP_X,
                            (th + RAD_DISPLAY_GROUP_Y - 1) / RAD_DISPLAY_GROUP_Y, 1, &pass);
                    }
                timer.record_end(cmd);
            });
            local.device_ms += timer.elapsed_ms();
        },
        local);

    Image image = window_mean(accum, w, window);
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    return image;
}

} // namespace lantern::gpu
