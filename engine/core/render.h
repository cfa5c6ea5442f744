// What every renderer (GPU driver or Embree reference) is asked and reports, and the pass
// loop they share so that both split a render into the same passes in the same order.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace lantern {

// Called after each pass with the samples per pixel done so far and the total asked for.
using ProgressFn = std::function<void(uint32_t done, uint32_t total)>;

// A rectangle of the frame in pixels (x right, y down from the top-left corner).
struct PixelRect {
    uint32_t x = 0;
    uint32_t y = 0;
    uint32_t width = 0;
    uint32_t height = 0;

    uint64_t pixel_count() const { return uint64_t(width) * height; }
    bool operator==(const PixelRect& o) const {
        return x == o.x && y == o.y && width == o.width && height == o.height;
    }
};

// Work is split into passes of bounded size (DESIGN decision 5): tiles of at most
// kTileSize² pixels, and as many samples per pixel per pass as keep one dispatch within
// about `dispatch_budget` path samples.
constexpr uint32_t kTileSize = 512;
constexpr uint64_t kDefaultDispatchBudget = uint64_t(1) << 20;

// The GPU path tracer's kernels (--kernel): the megakernel (kernels/pathtrace.comp: a whole
// path per invocation) or the wavefront (engine/gpu/wavefront.h: one stage per kernel, over
// queues); automatic takes the faster on the device (docs/performance.md). Only the path
// integrator has a wavefront form; the Embree backend ignores it.
enum class PathKernel { automatic, mega, wavefront };

// "mega", "wavefront", "auto"; InputError naming `what` otherwise.
PathKernel parse_path_kernel(const std::string& name, const std::string& what = "--kernel");
const char* path_kernel_name(PathKernel kernel);

struct RenderOptions {
    uint32_t spp = 16;
    PathKernel path_kernel = PathKernel::automatic;
    uint32_t sample_offset = 0; // first sample index (runs merge exactly)
    // The part of the frame to render; a zero width or height means the whole frame. The
    // image returned is crop-sized and its pixels equal those of a full render exactly.
    PixelRect crop;
    // Samples per pixel per pass; 0 derives it from `dispatch_budget` and the frame size.
    uint32_t samples_per_pass = 0;
    uint64_t dispatch_budget = kDefaultDispatchBudget;
    // Stop before the pass that would end after this many seconds (0: no limit). At least
    // one pass always runs. Without samples_per_pass, passes then start at one sample and
    // grow to a fraction of the time left (up to the planned size), so the stop is close.
    double time_limit_s = 0.0;
    // The most pixels a GPU integrator keeps on the device at once (0: as many as the
    // device allows); a window beyond it renders in bands (engine/gpu/accumulation_image.h)
    // to the same pixels.
    uint64_t band_pixels = 0;
    // The most paths the wavefront keeps in flight (0: the device's default); a pass runs
    // its paths in batches of this many.
    uint32_t wavefront_paths = 0;
    // The process renders this once and ends (the CLI's render): PathKernel::automatic then
    // weighs the kernels' creation too, which the process pays for this one render
    // (gpu::default_path_kernel).
    bool one_render = false;
    ProgressFn progress;                       // may be empty
    const std::atomic<bool>* cancel = nullptr; // stop after the current pass when set
};

struct RenderStats {
    uint32_t samples_per_pixel = 0; // samples actually rendered (fewer if stopped early)
    double seconds = 0.0;           // wall clock, including transfers
    double device_ms = 0.0;         // GPU timestamps summed over passes (0 on the CPU)
    uint32_t passes = 0;
    uint32_t samples_per_pass = 0; // as planned (the last pass may have fewer)
    uint32_t bands = 1;            // bands of rows the window was split into on the device
    PixelRect window;              // the rectangle of the frame that was rendered
    bool cancelled = false;        // stopped by `cancel`
    bool timed_out = false;        // stopped by `time_limit_s`
    const char* kernel = nullptr;  // the GPU path tracer's form ("megakernel", "wavefront")
};

// Samples per pixel per pass for a width×height frame: budget / min(tile, frame) pixels,
// clamped to [1, spp]. It depends on the whole frame even for a crop, so that a crop's
// pixels sum their samples in the same groups as a full render's.
uint32_t samples_per_pass(uint32_t width, uint32_t height, uint32_t spp,
                          uint64_t budget = kDefaultDispatchBudget);

// options.crop checked against the frame (InputError when it reaches outside), or the
// whole frame when it is empty.
PixelRect resolve_crop(const RenderOptions& options, uint32_t frame_width, uint32_t frame_height);

// The tiles of `window` that one pass dispatches: rectangles of at most kTileSize² pixels,
// row by row from the window's top-left corner.
std::vector<PixelRect> tiles_of(const PixelRect& window);

// The pass loop both backends run: calls `pass(sample_begin, sample_count, pass_index)`
// until options.spp samples are done, `cancel` is set or the time limit would be passed;
// reports progress after each pass. Fills samples_per_pixel, passes, samples_per_pass,
// cancelled and timed_out of `stats` (not seconds, device_ms or window).
void run_passes(const RenderOptions& options, uint32_t frame_width, uint32_t frame_height,
                const std::function<void(uint32_t begin, uint32_t count, uint32_t index)>& pass,
                RenderStats& stats);

} // namespace lantern
