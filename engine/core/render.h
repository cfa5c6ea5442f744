// What every renderer (GPU driver or Embree reference) is asked and reports.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

namespace lantern {

// Called after each pass with the samples per pixel done so far and the total asked for.
using ProgressFn = std::function<void(uint32_t done, uint32_t total)>;

struct RenderOptions {
    uint32_t spp = 16;
    uint32_t sample_offset = 0;                 // first sample index (runs merge exactly)
    ProgressFn progress;                        // may be empty
    const std::atomic<bool>* cancel = nullptr; // stop after the current pass when set
};

struct RenderStats {
    uint32_t samples_per_pixel = 0; // samples actually rendered (fewer if cancelled)
    double seconds = 0.0;           // wall clock, including transfers
    double device_ms = 0.0;         // GPU timestamps summed over passes (0 on the CPU)
    uint32_t passes = 0;
};

// Work is split into passes of bounded size (DESIGN decision 5): tiles of at most
// kTileSize² pixels, and as many samples per pixel per pass as keep one dispatch within
// about `budget` path samples. Both backends use the same plan, so their per-pixel sums
// add up in the same order.
constexpr uint32_t kTileSize = 512;
constexpr uint64_t kDefaultDispatchBudget = uint64_t(1) << 20;
uint32_t samples_per_pass(uint32_t width, uint32_t height, uint32_t spp,
                          uint64_t budget = kDefaultDispatchBudget);

} // namespace lantern
