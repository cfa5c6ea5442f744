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
#include "shaders/wavefront_whitted_extend.spv.h"
#include "shaders/wavefront_whitted_shade.spv.h"

#include <algorithm>
#include <exception>
#include <future>
#include <string>

namespace lantern::gpu {

namespace {

constexpr uint32_t kPush = sizeof(shader::WavefrontParams);

// The shading kernels are passed through SPIRV-Tools' optimiser (vk::compile_kernel): what
// glslang leaves of the other material types costs lavapipe seconds per kernel to remove.
std::unique_ptr<vk::ComputePipeline> make_stage(const PreparedScene& scene, uint32_t integrator,
                                                const char* source, const uint32_t* spirv,
                                                size_t bytes, const char* name,
                                                uint32_t material_types, bool optimize) {
    return make_scene_kernel(scene.ctx(),
                             scene_kernel_files(scene.flat(), true, integrator, material_types),
                             {source, spirv, bytes, WAVEFRONT_BINDING_COUNT, kPush, name, optimize});
}

// Steps of the Whitted ray trees per submission: the host reads back after each submission
// whether any sample is still active. Most trees are a few rays deep.
constexpr uint32_t kWhittedStepsPerSubmit = 4;

} // namespace

uint32_t wavefront_batch_limit(const vk::Context& ctx) {
    // lavapipe runs 8 lanes per core: a few thousand paths keep it busy, and a smaller batch
    // stays in its caches. A GPU wants enough paths to fill it after most have ended.
    return ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ? (1u << 16) : (1u << 20);
}

Wavefront::Wavefront(const PreparedScene& scene, const vk::Buffer& frame, uint32_t integrator)
    : scene_(scene), frame_(frame), integrator_(integrator) {
    const bool whitted = integrator == shader::INTEGRATOR_WHITTED;
    if (integrator != shader::INTEGRATOR_PATH && !whitted &&
        integrator != shader::INTEGRATOR_SDF_STEPS)
        throw std::logic_error("Wavefront: an integrator without stages");
    if (whitted) {
        // The ray stack (shared/integrators/path_integrator.h whitted_stack_entries).
        slot_records_ = std::min(shader::WHITTED_STACK, std::max(scene.frame().max_depth, 1u));
        record_vec4s_ = shader::WF_WHITTED_RAY_VEC4S * slot_records_;
    } else {
        // A vertex's next-event rays: one per punctual light, one for an emitter or the
        // environment (shared/integrators/path_integrator.h direct_light_sample).
        slot_records_ = scene.frame().point_light_count + 1;
        record_vec4s_ = integrator == shader::INTEGRATOR_PATH
                            ? 1 + shader::WF_SHADOW_RAY_VEC4S * slot_records_
                            : 0;
    }
    if (!scene.ctx().int64_atomics())
        throw DeviceError("the Vulkan device " + scene.ctx().info().name +
                          " lacks shaderBufferInt64Atomics, which the wavefront kernels need "
                          "to add samples; --kernel mega renders without it");
    // The stages that shade nothing are compiled without any material type. lavapipe
    // compiles a pipeline on the thread that creates it: the kernels are created side by
    // side, one thread each (the JIT is most of a small render's time).
    using Job = std::future<std::unique_ptr<vk::ComputePipeline>>;
    auto stage = [&scene, integrator](const char* source, const uint32_t* spirv, size_t bytes,
                                      const char* name, uint32_t types, bool optimize = false) {
        return std::async(std::launch::async, [=, &scene] {
            return make_stage(scene, integrator, source, spirv, bytes, name, types, optimize);
        });
    };
    Job generate = stage("kernels/wavefront_generate.comp", lantern_spv_wavefront_generate,
                         sizeof(lantern_spv_wavefront_generate), "wavefront_generate", 0u);
    Job extend = whitted ? stage("kernels/wavefront_whitted_extend.comp",
                                 lantern_spv_wavefront_whitted_extend,
                                 sizeof(lantern_spv_wavefront_whitted_extend),
                                 "wavefront_whitted_extend", 0u)
                         : stage("kernels/wavefront_extend.comp", lantern_spv_wavefront_extend,
                                 sizeof(lantern_spv_wavefront_extend), "wavefront_extend", 0u);
    Job shadow;
    if (integrator == shader::INTEGRATOR_PATH)
        shadow = stage("kernels/wavefront_shadow.comp", lantern_spv_wavefront_shadow,
                       sizeof(lantern_spv_wavefront_shadow), "wavefront_shadow", 0u);
    std::vector<Job> shade;
    uint32_t types = scene_features(scene.flat()).material_types;
    for (uint32_t b = 0; b < shader::WAVEFRONT_BINS; ++b) {
        if (!(types & (1u << b)) || integrator == shader::INTEGRATOR_SDF_STEPS) continue;
        bins_.push_back(b);
        shade.push_back(whitted ? stage("kernels/wavefront_whitted_shade.comp",
                                        lantern_spv_wavefront_whitted_shade,
                                        sizeof(lantern_spv_wavefront_whitted_shade),
                                        "wavefront_whitted_shade", 1u << b, true)
                                : stage("kernels/wavefront_shade.comp", lantern_spv_wavefront_shade,
                                        sizeof(lantern_spv_wavefront_shade), "wavefront_shade",
                                        1u << b, true));
    }
    args_ = std::make_unique<vk::ComputePipeline>(
        scene.ctx(), lantern_spv_wavefront_args, sizeof(lantern_spv_wavefront_args),
        WAVEFRONT_BINDING_COUNT, kPush, "wavefront_args");
    // (get() waits for every thread before the first error is rethrown.)
    std::exception_ptr failed;
    auto take = [&failed](Job& job) {
        if (!job.valid()) return std::unique_ptr<vk::ComputePipeline>();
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
           records_.size();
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
        records_ = vk::Buffer(ctx, slots * record_vec4s_ * 16,
                              integrator_ == shader::INTEGRATOR_WHITTED
                                  ? "the wavefront's ray stacks"
                                  : "the wavefront's shadow rays");
    }
    // The queues are laid out by capacity: any capacity up to the allocation will do.
    capacity_ = uint32_t(want);
    auto bindings = scene_.buffers().bindings();
    bindings[BINDING_FRAME] = &frame_;
    bindings.push_back(&accum);
    bindings.push_back(&aov);
    for (const vk::Buffer* b : {&rays_, &state_, &hits_, &queues_, &counts_, &records_})
        bindings.push_back(b);
    generate_->bind(bindings);
    extend_->bind(bindings);
    if (shadow_) shadow_->bind(bindings);
    args_->bind(bindings);
    for (auto& s : shade_) s->bind(bindings);
}

void Wavefront::run(const PixelRect& band, uint32_t begin, uint32_t count,
                    const Submit& submit) const {
    if (capacity_ == 0) throw std::logic_error("Wavefront::run before prepare");
    // The kernels number a run's paths in 32 bits: a pass of more paths runs as several
    // runs of fewer samples.
    const uint64_t pixels = std::max<uint64_t>(band.pixel_count(), 1);
    const uint32_t per_run = uint32_t(std::clamp<uint64_t>((uint64_t(1) << 31) / pixels, 1, count));
    for (uint32_t s = 0; s < count; s += per_run) {
        const uint32_t n = std::min(per_run, count - s);
        if (integrator_ == shader::INTEGRATOR_WHITTED)
            run_whitted(band, begin + s, n, submit);
        else
            submit([&](VkCommandBuffer cmd) { record_run(cmd, band, begin + s, n); });
    }
}

namespace {

shader::WavefrontParams batch_params(uint32_t capacity, uint32_t slot_records,
                                     const PixelRect& band, uint32_t begin) {
    shader::WavefrontParams p{};
    p.capacity = capacity;
    p.slot_records = slot_records;
    p.sample_begin = begin;
    p.accum = {band.x, band.y, band.width, band.height};
    return p;
}

} // namespace

void Wavefront::record_step(VkCommandBuffer cmd, shader::WavefrontParams& p, uint32_t step) const {
    p.bounce = step;
    p.queue = step & 1u;
    p.mode = shader::WF_MODE_BEFORE_EXTEND;
    args_->record_dispatch(cmd, 1, 1, 1, &p);
    extend_->record_dispatch_indirect(cmd, counts_, shader::WF_ARGS * 4, &p);
    if (bins_.empty()) return;
    p.mode = shader::WF_MODE_BEFORE_SHADE;
    args_->record_dispatch(cmd, 1, 1, 1, &p);
    for (size_t k = 0; k < bins_.size(); ++k) {
        p.mode = bins_[k];
        shade_[k]->record_dispatch_indirect(cmd, counts_, (shader::WF_ARGS_BIN + 3 * bins_[k]) * 4,
                                            &p);
    }
}

void Wavefront::record_run(VkCommandBuffer cmd, const PixelRect& band, uint32_t begin,
                           uint32_t count) const {
    const uint64_t total = band.pixel_count() * count;
    // The sdf-steps view is the camera rays' extension alone.
    const uint32_t max_depth =
        integrator_ == shader::INTEGRATOR_SDF_STEPS ? 0 : scene_.frame().max_depth;
    shader::WavefrontParams p = batch_params(capacity_, slot_records_, band, begin);
    for (uint64_t first = 0; first < total; first += capacity_) {
        p.first = uint32_t(first);
        p.count = uint32_t(std::min<uint64_t>(capacity_, total - first));
        p.bounce = 0;
        p.queue = 0;
        generate_->record_dispatch(cmd, group_count(p.count, shader::WAVEFRONT_GROUP), 1, 1, &p);
        for (uint32_t bounce = 0; bounce <= max_depth; ++bounce) {
            record_step(cmd, p, bounce);
            // (The last vertex makes no shadow rays: it only takes the emission it finds.)
            if (bounce == max_depth || !shadow_) continue;
            p.mode = shader::WF_MODE_BEFORE_SHADOW;
            args_->record_dispatch(cmd, 1, 1, 1, &p);
            shadow_->record_dispatch_indirect(cmd, counts_, shader::WF_ARGS_SHADOW * 4, &p);
        }
    }
}

void Wavefront::run_whitted(const PixelRect& band, uint32_t begin, uint32_t count,
                            const Submit& submit) const {
    // A sample's ray tree has at most 2^max_depth - 1 rays, one a step: too many steps to
    // record blind, so the host submits a few at a time and reads back the next step's queue
    // length (the other stages' counts stay on the device).
    const uint64_t total = band.pixel_count() * count;
    shader::WavefrontParams p = batch_params(capacity_, slot_records_, band, begin);
    for (uint64_t first = 0; first < total; first += capacity_) {
        p.first = uint32_t(first);
        p.count = uint32_t(std::min<uint64_t>(capacity_, total - first));
        uint32_t step = 0;
        do {
            submit([&](VkCommandBuffer cmd) {
                if (step == 0) {
                    p.bounce = 0;
                    p.queue = 0;
                    generate_->record_dispatch(cmd, group_count(p.count, shader::WAVEFRONT_GROUP),
                                               1, 1, &p);
                }
                for (uint32_t k = 0; k < kWhittedStepsPerSubmit; ++k) record_step(cmd, p, step + k);
            });
            step += kWhittedStepsPerSubmit;
        } while (active_count(step & 1u) > 0);
    }
}

uint32_t Wavefront::active_count(uint32_t queue) const {
    uint32_t n = 0;
    counts_.download(&n, sizeof n, (shader::WF_COUNT_ACTIVE + queue) * sizeof n);
    return n;
}

} // namespace lantern::gpu
