#include "gpu/radiosity.h"

#include "gpu/accumulation_image.h"
#include "gpu/passes.h"
#include "gpu/scene_kernel.h"
#include "shared/data/radiosity_bindings.h"

#include "shaders/radiosity_display.spv.h"

#include <algorithm>
#include <chrono>

namespace lantern::gpu {

static_assert(kTileSize % RAD_DISPLAY_GROUP_X == 0 && kTileSize % RAD_DISPLAY_GROUP_Y == 0,
              "tiles are whole work groups");

Radiosity::Radiosity(const PreparedScene& scene) : scene_(scene), ctx_(scene.ctx()) {
    form_factors_ = std::make_unique<RadiosityFormFactors>(
        ctx_, scene.buffers(), scene.scene().radiosity, scene.scene().film.seed);
    display_ = make_scene_kernel(
        ctx_, scene.buffers().kernel_files(),
        KernelSpec{"kernels/radiosity_display.comp", lantern_spv_radiosity_display,
                   sizeof(lantern_spv_radiosity_display), RAD_DISPLAY_BINDING_COUNT,
                   sizeof(shader::RadiosityDisplayParams), "radiosity_display"});
}

Radiosity::~Radiosity() = default;

const radiosity::RadiositySolution& Radiosity::solve() {
    if (!solution_) solution_ = radiosity::solve_radiosity(scene_.scene(), scene_.flat(), *form_factors_);
    return *solution_;
}

Image Radiosity::render(const RenderOptions& options, RenderStats* stats, ExactFilm* film) {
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

    const shader::FrameParams& frame = scene_.frame();
    const uint32_t w = frame.width, h = frame.height;
    const PixelRect window = resolve_crop(options, w, h);
    WindowAccumulation accumulation(ctx_, window, {PATH_SUM_BEAUTY}, options.band_pixels);
    auto bindings = scene_.buffers().bindings();
    for (const vk::Buffer* b : std::initializer_list<const vk::Buffer*>{
             &unused, &unused, &unused, &nodes, &roots, &shading, &vertices,
             &accumulation.image(0)})
        bindings.push_back(b);
    display_->bind(bindings);

    const uint32_t mode =
        scene_.scene().radiosity.final_gather ? shader::DISPLAY_FINAL_GATHER : shader::DISPLAY_GOURAUD;
    RenderStats local;
    local.window = window;
    run_gpu_passes(ctx_, options, w, h, accumulation, [&](VkCommandBuffer cmd,
                                                          const PixelRect& band, uint32_t begin,
                                                          uint32_t count) {
        record_tiles(cmd, *display_, band, RAD_DISPLAY_GROUP_X, RAD_DISPLAY_GROUP_Y,
                     shader::RadiosityDisplayParams{0, 0, begin, count, mode, 0, 0, 0,
                                                    accum_window(band)});
    }, local);

    ExactFilm sums = radiance_film(accumulation);
    Image image = develop(sums).beauty;
    if (film) *film = std::move(sums);
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    return image;
}

} // namespace lantern::gpu
