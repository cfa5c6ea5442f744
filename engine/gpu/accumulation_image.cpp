#include "gpu/accumulation_image.h"

#include "shared/math/exact_sum.h"

#include <algorithm>

namespace lantern::gpu {

shader::AccumWindow accum_window(const PixelRect& band) {
    return shader::AccumWindow{band.x, band.y, band.width, band.height};
}

std::vector<PixelRect> bands_of(const PixelRect& window, uint64_t max_pixels) {
    if (window.pixel_count() == 0) return {window};
    const uint32_t rows = uint32_t(std::clamp<uint64_t>(max_pixels / window.width, 1,
                                                        window.height));
    std::vector<PixelRect> bands;
    for (uint32_t y = 0; y < window.height; y += rows)
        bands.push_back({window.x, window.y + y, window.width, std::min(rows, window.height - y)});
    return bands;
}

uint64_t device_band_pixels(const vk::Context& ctx,
                            const std::vector<uint32_t>& channels_per_pixel) {
    const uint64_t range = ctx.properties().limits.maxStorageBufferRange;
    VkDeviceSize heap = 0;
    const VkPhysicalDeviceMemoryProperties& mem = ctx.memory_properties();
    for (uint32_t i = 0; i < mem.memoryHeapCount; ++i)
        if (mem.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
            heap = std::max(heap, mem.memoryHeaps[i].size);
    uint64_t total_bytes = 0, pixels = UINT64_MAX;
    for (uint32_t n : channels_per_pixel) {
        const uint64_t bytes = uint64_t(n) * sizeof(glm::i64vec2);
        pixels = std::min(pixels, range / bytes);
        total_bytes += bytes;
    }
    if (heap > 0 && total_bytes > 0) pixels = std::min<uint64_t>(pixels, heap / 4 / total_bytes);
    return std::max<uint64_t>(pixels, 1);
}

WindowAccumulation::WindowAccumulation(vk::Context& ctx, const PixelRect& window,
                                       std::vector<uint32_t> channels_per_pixel,
                                       uint64_t max_band_pixels)
    : ctx_(ctx), window_(window), channels_(std::move(channels_per_pixel)) {
    uint64_t limit = device_band_pixels(ctx, channels_);
    if (max_band_pixels > 0) limit = std::min(limit, max_band_pixels);
    bands_ = bands_of(window, limit);
    uint64_t band_pixels = 0;
    for (const PixelRect& b : bands_) band_pixels = std::max(band_pixels, b.pixel_count());
    static const char* const kNames[] = {"the accumulation image", "the AOV accumulation"};
    for (size_t i = 0; i < channels_.size(); ++i) {
        images_.emplace_back(ctx, VkDeviceSize(band_pixels) * channels_[i] * sizeof(glm::i64vec2),
                             kNames[std::min<size_t>(i, 1)]);
        images_.back().fill_zero();
        if (banded()) host_.emplace_back(window.pixel_count() * channels_[i], glm::i64vec2(0));
    }
}

void WindowAccumulation::begin_band(size_t) {
    if (!banded()) return;
    for (vk::Buffer& b : images_) b.fill_zero();
}

void WindowAccumulation::end_band(size_t band) {
    if (!banded()) return;
    const PixelRect& b = bands_[band];
    const size_t first_row = b.y - window_.y;
    for (size_t i = 0; i < images_.size(); ++i) {
        const size_t n = b.pixel_count() * channels_[i];
        std::vector<glm::i64vec2> pass = images_[i].download_vector<glm::i64vec2>(n);
        glm::i64vec2* dst = host_[i].data() + first_row * window_.width * channels_[i];
        for (size_t k = 0; k < n; ++k) dst[k] = shader::exact_add(dst[k], pass[k]);
    }
}

std::vector<glm::i64vec2> WindowAccumulation::sums(size_t i) const {
    if (banded()) return host_[i];
    return images_[i].download_vector<glm::i64vec2>(window_.pixel_count() * channels_[i]);
}

std::vector<glm::i64vec2> WindowAccumulation::take_sums(size_t i) {
    if (banded()) return std::move(host_[i]);
    return sums(i);
}

ExactFilm radiance_film(WindowAccumulation& accumulation, size_t i) {
    ExactFilm film;
    film.kind = FilmKind::radiance;
    film.width = accumulation.window().width;
    film.height = accumulation.window().height;
    if (film.pixel_count() > 0) film.sums = accumulation.take_sums(i);
    return film;
}

} // namespace lantern::gpu
