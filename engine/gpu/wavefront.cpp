#include "gpu/wavefront.h"

#include "core/error.h"
#include "gpu/passes.h"
#include "gpu/scene_kernel.h"
#include "shared/data/bindings.h"
#include "shared/data/wavefront.h"

#include "shaders/wavefront_args.spv.h"
#include "shaders/wavefront_extend.spv.h"
#include "shaders/wavefront_generate.spv.h"
#include "shaders/wavefront_shade.spv.h"
#include "shaders/wavefront_shadow.spv.h"

#include <algorithm>
#include <exception>
#include <future>
#include <string>

namespace lantern::gpu {

namespace {

constexpr uint32_t kPush = sizeof(shader::WavefrontParams);

// The shading kernels are passed through SPIRV-Tools' optimiser (vk::compile_kernel): what
// glslang leaves of the other material types costs lavapipe seconds per kernel to remove.
std::unique_ptr<vk::ComputePipeline> make_stage(const PreparedScene& scene, const char* source,
                                                const uint32_t* spirv, size_t bytes,
                                                const char* name, uint32_t material_types,
                                                bool optimize) {
    return make_scene_kernel(
        scene.ctx(),
        scene_kernel_files(scene.flat(), true, shader::INTEGRATOR_PATH, material_types),
        {source, spirv, bytes, WAVEFRONT_BINDING_COUNT, kPush, name, optimize});
}

} // namespace

uint32_t wavefront_batch_limit(const vk::Context& ctx) {
    // lavapipe runs 8 lanes per core: a few thousand paths keep it busy, and a smaller batch
    // stays in its caches. A GPU wants enough paths to fill it after most have ended.
    return ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ? (1u << 16) : (1u << 20);
}

Wavefront::Wavefront(const PreparedScene& scene, const vk::Buffer& frame)
    : scene_(scene), frame_(frame),
      // A vertex's next-event rays: one per punctual light, one for an emitter or the
      // environment (shared/integrators/path_integrator.h direct_light_sample).
      shadow_rays_(scene.frame().point_light_count + 1) {
    if (!scene.ctx().int64_atomics())
        throw DeviceError("the Vulkan device " + scene.ctx().info().name +
                          " lacks shaderBufferInt64Atomics, which the wavefront kernels need "
                          "to add samples; --kernel mega renders without it");
    // The stages that shade nothing are compiled without any material type. lavapipe
    // compiles a pipeline on the thread that creates it: the kernels are created side by
    // side, one thread each (the JIT is most of a small render's time).
    auto stage = [&scene](const char* source, const uint32_t* spirv, size_t bytes,
                          const char* name, uint32_t types, bool optimize = false) {
        return std::async(std::launch::async, [=, &scene] {
            return make_stage(scene, source, spirv, bytes, name, types, optimize);
        });
    };
    auto generate = stage("kernels/wavefront_generate.comp", lantern_spv_wavefront_generate,
                          sizeof(lantern_spv_wavefront_generate), "wavefront_generate", 0u);
    auto extend = stage("kernels/wavefront_extend.comp", lantern_spv_wavefront_extend,
                        sizeof(lantern_spv_wavefront_extend), "wavefront_extend", 0u);
    auto shadow = stage("kernels/wavefront_shadow.comp", lantern_spv_wavefront_shadow,
                        sizeof(lantern_spv_wavefront_shadow), "wavefront_shadow", 0u);
    std::vector<std::future<std::unique_ptr<vk::ComputePipeline>>> shade;
    uint32_t types = scene_features(scene.flat()).material_types;
    for (uint32_t b = 0; b < shader::WAVEFRONT_BINS; ++b) {
        if (!(types & (1u << b))) continue;
        bins_.push_back(b);
        shade.push_back(stage("kernels/wavefront_shade.comp", lantern_spv_wavefront_shade,
                              sizeof(lantern_spv_wavefront_shade), "wavefront_shade", 1u << b,
                              true));
    }
    args_ = std::make_unique<vk::ComputePipeline>(
        scene.ctx(), lantern_spv_wavefront_args, sizeof(lantern_spv_wavefront_args),
        WAVEFRONT_BINDING_COUNT, kPush, "wavefront_args");
    // (get() waits for every thread before the first error is rethrown.)
    std::exception_ptr failed;
    auto take = [&failed](auto& job) {
        try {
            return job.get();
        } catch (...) {
            if (!failed) failed = std::current_exception();
            return std::unique_ptr<vk::ComputePipeline>();
        }
    };
    generate_ = take(generate);
    extend_ = take(extend);
    shadow_ = take(shadow);
    for (auto& job : shade) shade_.push_back(take(job));
    if (failed) std::rethrow_exception(failed);
}

Wavefront::~Wavefront() = default;

uint64_t Wavefront::state_bytes() const {
    return rays_.size() + state_.size() + hits_.size() + queues_.size() + counts_.size() +
           shadows_.size();
}

void Wavefront::prepare(uint64_t paths, uint32_t limit, const vk::Buffer& accum,
                        const vk::Buffer& aov) {
    vk::Context& ctx = scene_.ctx();
    if (limit == 0) limit = wavefront_batch_limit(ctx);
    uint64_t want = std::min<uint64_t>(std::max<uint64_t>(paths, 1), limit);
    if (want > allocated_) {
        allocated_ = uint32_t(
            (want + shader::WAVEFRONT_GROUP - 1) / shader::WAVEFRONT_GROUP * shader::WAVEFRONT_GROUP);
        const uint64_t slots = allocated_;
        rays_ = vk::Buffer(ctx, slots * shader::WF_RAY_VEC4S * 16, "the wavefront's rays");
        state_ = vk::Buffer(ctx, slots * shader::WF_STATE_VEC4S * 16, "the wavefront's path states");
        hits_ = vk::Buffer(ctx, slots * shader::WF_HIT_VEC4S * 16, "the wavefront's hits");
        queues_ = vk::Buffer(ctx, slots * shader::WF_QUEUE_WORDS_PER_SLOT * 4,
                             "the wavefront's queues");
        counts_ = vk::Buffer(ctx, shader::WF_COUNTER_WORDS * 4, "the wavefront's counters");
        counts_.fill_zero();
        shadows_ = vk::Buffer(
            ctx, slots * (1 + shader::WF_SHADOW_RAY_VEC4S * uint64_t(shadow_rays_)) * 16,
            "the wavefront's shadow rays");
    }
    // The queues are laid out by capacity: any capacity up to the allocation will do.
    capacity_ = uint32_t(want);
    auto bindings = scene_.buffers().bindings();
    bindings[BINDING_FRAME] = &frame_;
    bindings.push_back(&accum);
    bindings.push_back(&aov);
    for (const vk::Buffer* b : {&rays_, &state_, &hits_, &queues_, &counts_, &shadows_})
        bindings.push_back(b);
    generate_->bind(bindings);
    extend_->bind(bindings);
    shadow_->bind(bindings);
    args_->bind(bindings);
    for (auto& s : shade_) s->bind(bindings);
}

void Wavefront::record(VkCommandBuffer cmd, const PixelRect& band, uint32_t begin,
                       uint32_t count) const {
    if (capacity_ == 0) throw std::logic_error("Wavefront::record before prepare");
    // The kernels number a run's paths in 32 bits: a pass of more paths runs as several
    // runs of fewer samples.
    const uint64_t pixels = std::max<uint64_t>(band.pixel_count(), 1);
    const uint32_t per_run = uint32_t(std::clamp<uint64_t>((uint64_t(1) << 31) / pixels, 1, count));
    for (uint32_t s = 0; s < count; s += per_run)
        record_run(cmd, band, begin + s, std::min(per_run, count - s));
}

void Wavefront::record_run(VkCommandBuffer cmd, const PixelRect& band, uint32_t begin,
                           uint32_t count) const {
    const uint64_t total = band.pixel_count() * count;
    const uint32_t max_depth = scene_.frame().max_depth;
    shader::WavefrontParams p{};
    p.capacity = capacity_;
    p.shadow_rays = shadow_rays_;
    p.sample_begin = begin;
    p.accum = {band.x, band.y, band.width, band.height};
    for (uint64_t first = 0; first < total; first += capacity_) {
        p.first = uint32_t(first);
        p.count = uint32_t(std::min<uint64_t>(capacity_, total - first));
        p.bounce = 0;
        p.queue = 0;
        generate_->record_dispatch(cmd, group_count(p.count, shader::WAVEFRONT_GROUP), 1, 1, &p);
        for (uint32_t bounce = 0; bounce <= max_depth; ++bounce) {
            p.bounce = bounce;
            p.queue = bounce & 1u;
            p.mode = shader::WF_MODE_BEFORE_EXTEND;
            args_->record_dispatch(cmd, 1, 1, 1, &p);
            extend_->record_dispatch_indirect(cmd, counts_, shader::WF_ARGS * 4, &p);
            p.mode = shader::WF_MODE_BEFORE_SHADE;
            args_->record_dispatch(cmd, 1, 1, 1, &p);
            for (size_t k = 0; k < bins_.size(); ++k) {
                p.mode = bins_[k];
                shade_[k]->record_dispatch_indirect(cmd, counts_,
                                                    (shader::WF_ARGS_BIN + 3 * bins_[k]) * 4, &p);
            }
            // (The last vertex makes no shadow rays: it only takes the emission it finds.)
            if (bounce == max_depth) continue;
            p.mode = shader::WF_MODE_BEFORE_SHADOW;
            args_->record_dispatch(cmd, 1, 1, 1, &p);
            shadow_->record_dispatch_indirect(cmd, counts_, shader::WF_ARGS_SHADOW * 4, &p);
        }
    }
}

} // namespace lantern::gpu
