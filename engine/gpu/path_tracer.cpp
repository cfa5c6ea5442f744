#include "gpu/path_tracer.h"

#include "core/error.h"
#include "shared/data/bindings.h"
#include "gpu/accumulation_image.h"
#include "gpu/passes.h"
#include "gpu/scene_kernel.h"

#include "shaders/pathtrace.spv.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>

namespace lantern::gpu {

static_assert(kTileSize % PATHTRACE_GROUP_X == 0 && kTileSize % PATHTRACE_GROUP_Y == 0,
              "tiles are whole work groups");

PathTracer::PathTracer(const PreparedScene& scene, uint32_t mode)
    : scene_(scene), mode_(mode), frame_(scene.frame()) {
    frame_.integrator = mode;
    frame_buffer_ = vk::make_buffer(scene.ctx(), std::vector<shader::FrameParams>{frame_},
                                    "the frame");
    // The kernels are compiled on first use: a render asks for one of the two.
}

PathTracer::~PathTracer() = default;

PathKernel default_path_kernel(const vk::Context& ctx, const FlatScene& flat,
                               uint64_t one_render_samples, bool sdf_rule) {
    // LANTERN_PATH_KERNEL=mega|wavefront: what `auto` means (to run a test suite on either).
    if (const char* v = std::getenv("LANTERN_PATH_KERNEL"); v && *v)
        return parse_path_kernel(v, "LANTERN_PATH_KERNEL");
    // Measured on lavapipe (docs/performance.md, "Wavefront path tracing"): the megakernel
    // is up to 2.3x faster where paths run the same code, the wavefront 1.3-1.4x faster
    // where the megakernel's loop carries code most lanes do not need (sphere tracing of SDF
    // objects; the materials showcase's six material types; two types were 0.9x). Real GPUs
    // were not measured: the megakernel there.
    if (ctx.properties().deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU) return PathKernel::mega;
    // The Whitted integrator's stages (docs/performance.md, "Whitted as stages") measured
    // 1.2x the megakernel's rate on the showcase but 0.8-1.4x on the SDF scenes, and the
    // photon tracer's ("Photon tracing as stages") 1.2x on the showcase and 0.8-1.0x with
    // one or two types: the material types' rule holds for them, the SDF objects' does not.
    if (__builtin_popcount(scene_features(flat).material_types) >= kWavefrontMaterialTypes ||
        (sdf_rule && !flat.sdf_objects.empty()))
        return PathKernel::wavefront;
    // A process that renders once pays lavapipe's creation of the megakernel's pipeline
    // (2-6 s warm: it keeps nothing in a pipeline cache) against the wavefront's 0.03-0.3 s.
    // Measured whole-process on the Cornell box 256² (docs/performance.md, "One-off
    // renders"): at 1 M samples the wavefront takes 2.2-2.5 s, the megakernel 5.5-6.1 s; at
    // 4.2 M both 9.0-9.3 s. Where the two kernels' rates differ more (the bench's scenes), the
    // crossing comes later; for Whitted on the SDF scenes (megakernel creation 7-10 s) the
    // rates put it beyond 50 M samples.
    if (one_render_samples > 0 && one_render_samples < kWavefrontOneRenderSamples)
        return PathKernel::wavefront;
    return PathKernel::mega;
}

bool PathTracer::use_wavefront(const RenderOptions& options) {
    PathKernel kernel = options.path_kernel;
    if (kernel == PathKernel::automatic) {
        const PixelRect window = resolve_crop(options, frame_.width, frame_.height);
        kernel = default_path_kernel(scene_.ctx(), scene_.flat(),
                                     options.one_render ? window.pixel_count() * options.spp : 0,
                                     mode_ == shader::INTEGRATOR_PATH);
    }
    const bool wavefront = kernel == PathKernel::wavefront;
    if (wavefront && !wavefront_)
        wavefront_ = std::make_unique<Wavefront>(scene_, frame_buffer_, mode_);
    if (!wavefront && !pipeline_)
        pipeline_ = make_scene_kernel(scene_.ctx(), scene_.flat(),
                                      {"kernels/pathtrace.comp", lantern_spv_pathtrace,
                                       sizeof(lantern_spv_pathtrace), PATHTRACE_BINDING_COUNT,
                                       sizeof(shader::PassParams), "pathtrace"},
                                      mode_);
    return wavefront;
}

Image PathTracer::render(const RenderOptions& options, RenderStats* stats,
                         std::vector<ImageLayer>* aovs, ExactFilm* film) {
    // The kernels are compiled on first use, before the clock starts (as the megakernel was
    // compiled with the tracer before there was a choice).
    const bool wavefront = use_wavefront(options);
    auto t0 = std::chrono::steady_clock::now();
    vk::Context& ctx = scene_.ctx();
    const uint32_t w = frame_.width, h = frame_.height;
    const PixelRect window = resolve_crop(options, w, h);
    WindowAccumulation accumulation(ctx, window,
                                    {PATH_SUM_BEAUTY, PATH_SUM_CHANNELS - PATH_SUM_BEAUTY},
                                    options.band_pixels);
    RenderStats local;
    local.window = window;
    local.kernel = wavefront ? "wavefront" : "megakernel";
    if (wavefront) {
        // Paths per pass: the largest band's pixels times the planned samples per pass.
        uint64_t band_pixels = 0;
        for (const PixelRect& band : accumulation.bands())
            band_pixels = std::max(band_pixels, band.pixel_count());
        const uint32_t spp_pass = options.samples_per_pass
                                      ? options.samples_per_pass
                                      : samples_per_pass(w, h, options.spp, options.dispatch_budget);
        wavefront_->prepare(band_pixels * std::min(spp_pass, std::max(options.spp, 1u)),
                            options.wavefront_paths, accumulation.image(0), accumulation.image(1));
        run_gpu_passes(ctx, options, w, h, accumulation,
                       [&](const PixelRect& band, uint32_t begin, uint32_t count,
                           const Submit& submit) { wavefront_->run(band, begin, count, submit); },
                       local);
    } else {
        auto bindings = scene_.buffers().bindings();
        bindings[BINDING_FRAME] = &frame_buffer_;
        bindings.push_back(&accumulation.image(0));
        bindings.push_back(&accumulation.image(1));
        pipeline_->bind(bindings);
        run_gpu_passes(ctx, within_loop_limit(ctx, scene_.flat(), options), w, h, accumulation,
                       [&](VkCommandBuffer cmd, const PixelRect& band, uint32_t begin,
                           uint32_t count) {
            record_tiles(cmd, *pipeline_, band, PATHTRACE_GROUP_X, PATHTRACE_GROUP_Y,
                         shader::PassParams{0, 0, begin, count, accum_window(band)});
        }, local);
    }

    const bool steps = !scene_.flat().sdf_objects.empty();
    ExactFilm sums = window.pixel_count() == 0
                         ? make_film(steps ? FilmKind::path_steps : FilmKind::path,
                                     window.width, window.height)
                         : path_film(accumulation.take_sums(0), accumulation.take_sums(1),
                                     window.width, window.height, steps);
    DevelopedFilm developed = develop(sums);
    if (aovs) *aovs = std::move(developed.layers);
    if (film) *film = std::move(sums);
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    return std::move(developed.beauty);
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
