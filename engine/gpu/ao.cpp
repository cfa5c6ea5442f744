#include "gpu/ao.h"

#include "gpu/passes.h"
#include "gpu/scene_kernel.h"
#include "render/ao_settings.h"
#include "vk/timer.h"

#include "shaders/gbuffer.spv.h"
#include "shaders/rtao.spv.h"
#include "shaders/ssao.spv.h"
#include "shaders/ssao_blur.spv.h"

#include <algorithm>
#include <chrono>

namespace lantern::gpu {

static_assert(kTileSize % AO_GROUP_X == 0 && kTileSize % AO_GROUP_Y == 0,
              "tiles are whole work groups");

namespace {

std::unique_ptr<vk::ComputePipeline> make_pipeline(vk::Context& ctx, const uint32_t* spirv,
                                                   size_t bytes, const char* name) {
    return std::make_unique<vk::ComputePipeline>(ctx, spirv, bytes, AO_BINDING_COUNT,
                                                 sizeof(shader::AoPassParams), name);
}

} // namespace

AmbientOcclusion::AmbientOcclusion(const PreparedScene& scene)
    : scene_(scene), ctx_(scene.ctx()),
      settings_(resolve_ao_settings(scene.scene().ao, scene.flat())) {
    vk::Context& ctx = ctx_;
    const VkDeviceSize pixels = VkDeviceSize(scene.frame().width) * scene.frame().height;
    gbuffer_ = vk::Buffer(ctx, pixels * sizeof(shader::GpuGBufferTexel), "the AO G-buffer");
    ao_accum_ = vk::Buffer(ctx, pixels * sizeof(glm::vec4), "the ray-traced AO accumulation");
    ssao_raw_ = vk::Buffer(ctx, pixels * sizeof(float), "the SSAO before its blur");
    ssao_ = vk::Buffer(ctx, pixels * sizeof(float), "the blurred SSAO");
    // The two kernels that trace the scene see its SDF objects (gpu/scene_kernel.h).
    gbuffer_pipeline_ = make_scene_kernel(
        ctx, scene.flat(), {"kernels/gbuffer.comp", lantern_spv_gbuffer,
                            sizeof(lantern_spv_gbuffer), AO_BINDING_COUNT,
                            sizeof(shader::AoPassParams), "gbuffer"});
    ssao_pipeline_ = make_pipeline(ctx, lantern_spv_ssao, sizeof(lantern_spv_ssao), "ssao");
    blur_pipeline_ =
        make_pipeline(ctx, lantern_spv_ssao_blur, sizeof(lantern_spv_ssao_blur), "ssao_blur");
    rtao_pipeline_ = make_scene_kernel(
        ctx, scene.flat(), {"kernels/rtao.comp", lantern_spv_rtao, sizeof(lantern_spv_rtao),
                            AO_BINDING_COUNT, sizeof(shader::AoPassParams), "rtao"});
    auto bindings = scene.buffers().bindings();
    for (const vk::Buffer* b : {&gbuffer_, &ao_accum_, &ssao_raw_, &ssao_}) bindings.push_back(b);
    for (auto* p : {gbuffer_pipeline_.get(), ssao_pipeline_.get(), blur_pipeline_.get(),
                    rtao_pipeline_.get()})
        p->bind(bindings);
}

AmbientOcclusion::~AmbientOcclusion() = default;

void AmbientOcclusion::ensure_gbuffer() {
    if (gbuffer_ready_) return;
    const shader::FrameParams& f = scene_.frame();
    vk::GpuTimer timer(ctx_);
    ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
        timer.record_begin(cmd);
        record_tiles(cmd, *gbuffer_pipeline_, PixelRect{0, 0, f.width, f.height}, AO_GROUP_X,
                     AO_GROUP_Y, ao_pass_params(settings_));
        timer.record_end(cmd);
    });
    gbuffer_ms_ = timer.elapsed_ms();
    auto texels = gbuffer_.download_vector<shader::GpuGBufferTexel>(size_t(f.width) * f.height);
    hit_.resize(texels.size());
    for (size_t i = 0; i < texels.size(); ++i) hit_[i] = texels[i].position_depth.w > 0.0f;
    gbuffer_ready_ = true;
}

std::vector<shader::GpuGBufferTexel> AmbientOcclusion::gbuffer() {
    ensure_gbuffer();
    const shader::FrameParams& f = scene_.frame();
    return gbuffer_.download_vector<shader::GpuGBufferTexel>(size_t(f.width) * f.height);
}

AoFrame AmbientOcclusion::frame_from(const std::vector<float>& values) const {
    const shader::FrameParams& f = scene_.frame();
    AoFrame out;
    out.width = f.width;
    out.height = f.height;
    out.ao = values;
    out.hit = hit_;
    return out;
}

AoFrame AmbientOcclusion::ssao(RenderStats* stats) {
    auto t0 = std::chrono::steady_clock::now();
    ensure_gbuffer();
    const shader::FrameParams& f = scene_.frame();
    const PixelRect all{0, 0, f.width, f.height};
    vk::GpuTimer timer(ctx_);
    ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
        timer.record_begin(cmd);
        const shader::AoPassParams p = ao_pass_params(settings_);
        record_tiles(cmd, *ssao_pipeline_, all, AO_GROUP_X, AO_GROUP_Y, p);
        if (settings_.blur > 0) record_tiles(cmd, *blur_pipeline_, all, AO_GROUP_X, AO_GROUP_Y, p);
        timer.record_end(cmd);
    });
    const vk::Buffer& result = settings_.blur > 0 ? ssao_ : ssao_raw_;
    AoFrame out = frame_from(result.download_vector<float>(all.pixel_count()));
    if (stats) {
        *stats = RenderStats{};
        stats->samples_per_pixel = 1;
        stats->passes = 1;
        stats->samples_per_pass = 1;
        stats->window = all;
        stats->device_ms = timer.elapsed_ms();
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return out;
}

AoFrame AmbientOcclusion::rtao(const RenderOptions& options, RenderStats* stats) {
    auto t0 = std::chrono::steady_clock::now();
    ensure_gbuffer();
    const shader::FrameParams& f = scene_.frame();
    const PixelRect window = resolve_crop(options, f.width, f.height);
    ao_accum_.fill_zero();
    // A sample is settings.samples rays: the pass plan bounds rays per dispatch.
    RenderOptions plan = within_loop_limit(ctx_, scene_.flat(), options);
    plan.dispatch_budget = std::max<uint64_t>(1, options.dispatch_budget / settings_.samples);
    RenderStats local;
    local.window = window;
    run_gpu_passes(ctx_, plan, f.width, f.height, window, [&](VkCommandBuffer cmd, uint32_t begin,
                                                              uint32_t count) {
        shader::AoPassParams p = ao_pass_params(settings_);
        p.sample_begin = begin;
        p.sample_count = count;
        record_tiles(cmd, *rtao_pipeline_, window, AO_GROUP_X, AO_GROUP_Y, p);
    }, local, "--spp or integrator.ao_samples lowers the work per dispatch");
    auto sums = ao_accum_.download_vector<glm::vec4>(size_t(f.width) * f.height);
    std::vector<float> values(sums.size(), 1.0f);
    for (size_t i = 0; i < sums.size(); ++i)
        if (sums[i].y > 0.0f) values[i] = sums[i].x / sums[i].y;
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    return frame_from(values);
}

} // namespace lantern::gpu
