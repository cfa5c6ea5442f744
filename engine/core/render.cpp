#include "core/render.h"

#include "core/error.h"

#include <algorithm>
#include <chrono>
#include <string>

namespace lantern {

PathKernel parse_path_kernel(const std::string& name, const std::string& what) {
    if (name == "mega") return PathKernel::mega;
    if (name == "wavefront") return PathKernel::wavefront;
    if (name == "auto") return PathKernel::automatic;
    throw InputError(what + " '" + name + "' is not a kernel: mega, wavefront or auto");
}

const char* path_kernel_name(PathKernel kernel) {
    switch (kernel) {
    case PathKernel::mega: return "mega";
    case PathKernel::wavefront: return "wavefront";
    default: return "auto";
    }
}

uint32_t samples_per_pass(uint32_t width, uint32_t height, uint32_t spp, uint64_t budget) {
    uint64_t tile_pixels = uint64_t(std::min(width, kTileSize)) * std::min(height, kTileSize);
    return uint32_t(
        std::clamp<uint64_t>(budget / std::max<uint64_t>(tile_pixels, 1), 1, std::max(spp, 1u)));
}

PixelRect resolve_crop(const RenderOptions& options, uint32_t frame_width, uint32_t frame_height) {
    const PixelRect& c = options.crop;
    if (c.width == 0 || c.height == 0) return PixelRect{0, 0, frame_width, frame_height};
    if (uint64_t(c.x) + c.width > frame_width || uint64_t(c.y) + c.height > frame_height)
        throw InputError("crop " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                         " at (" + std::to_string(c.x) + "," + std::to_string(c.y) +
                         ") reaches outside the " + std::to_string(frame_width) + "x" +
                         std::to_string(frame_height) + " frame");
    return c;
}

void run_passes(const RenderOptions& options, uint32_t frame_width, uint32_t frame_height,
                const std::function<void(uint32_t begin, uint32_t count, uint32_t index)>& pass,
                RenderStats& stats) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const uint32_t per_pass =
        options.samples_per_pass > 0
            ? std::min(options.samples_per_pass, std::max(options.spp, 1u))
            : samples_per_pass(frame_width, frame_height, options.spp, options.dispatch_budget);
    stats.samples_per_pass = per_pass;
    // A render stopped by time starts with one sample per pass and sizes later passes to a
    // fraction of the time left (never beyond the planned per-pass bound), so that it stops
    // close to its limit even where one planned pass would take longer than the limit.
    // Fixed passes otherwise: the same options then always give the same passes.
    const bool adaptive = options.time_limit_s > 0.0 && options.samples_per_pass == 0;
    uint32_t done = 0;
    uint32_t next = adaptive ? 1u : per_pass;
    double longest_per_sample = 0.0; // seconds per sample per pixel, worst pass so far
    while (done < options.spp) {
        if (options.cancel && options.cancel->load()) {
            stats.cancelled = true;
            break;
        }
        const uint32_t count = std::min(next, options.spp - done);
        const double elapsed = std::chrono::duration<double>(clock::now() - start).count();
        // Predicting with the slowest pass so far keeps a render from overrunning its time
        // by more than the variation between passes.
        if (options.time_limit_s > 0.0 && done > 0 &&
            elapsed + longest_per_sample * count > options.time_limit_s) {
            stats.timed_out = true;
            break;
        }
        const auto pass_start = clock::now();
        pass(options.sample_offset + done, count, stats.passes);
        const double seconds = std::chrono::duration<double>(clock::now() - pass_start).count();
        longest_per_sample = std::max(longest_per_sample, seconds / count);
        stats.passes++;
        done += count;
        stats.samples_per_pixel = done;
        if (options.progress) options.progress(done, options.spp);
        if (adaptive) {
            const double now = std::chrono::duration<double>(clock::now() - start).count();
            const double target = std::clamp((options.time_limit_s - now) / 8.0, 0.02, 1.0);
            const double fit = target / std::max(longest_per_sample, 1e-9);
            next = uint32_t(std::clamp(fit, 1.0, double(per_pass)));
        }
    }
}

std::vector<PixelRect> tiles_of(const PixelRect& window) {
    std::vector<PixelRect> tiles;
    const uint32_t x_end = window.x + window.width, y_end = window.y + window.height;
    for (uint32_t ty = window.y; ty < y_end; ty += kTileSize)
        for (uint32_t tx = window.x; tx < x_end; tx += kTileSize)
            tiles.push_back(PixelRect{tx, ty, std::min(kTileSize, x_end - tx),
                                      std::min(kTileSize, y_end - ty)});
    return tiles;
}

} // namespace lantern
