#include "gpu/accumulation_image.h"

#include "film/accumulation.h"

namespace lantern::gpu {

vk::Buffer make_accumulation(vk::Context& ctx, uint32_t width, uint32_t height,
                             uint32_t vec4s_per_pixel, const char* what) {
    vk::Buffer buffer(ctx, VkDeviceSize(width) * height * vec4s_per_pixel * sizeof(glm::vec4),
                      what);
    buffer.fill_zero();
    return buffer;
}

std::vector<glm::vec4> download_window_rows(const vk::Buffer& accum, uint32_t frame_width,
                                            const PixelRect& window, uint32_t vec4s_per_pixel) {
    std::vector<glm::vec4> rows(size_t(frame_width) * window.height * vec4s_per_pixel);
    if (!rows.empty())
        accum.download(rows.data(), rows.size() * sizeof(glm::vec4),
                       VkDeviceSize(window.y) * frame_width * vec4s_per_pixel *
                           sizeof(glm::vec4));
    return rows;
}

Image window_mean(const std::vector<glm::vec4>& rows, uint32_t frame_width,
                  const PixelRect& window) {
    if (window.pixel_count() == 0) return make_image(window.width, window.height);
    return image_from_sums(rows.data() + window.x, frame_width, window.width, window.height);
}

Image window_mean(const vk::Buffer& accum, uint32_t frame_width, const PixelRect& window) {
    return window_mean(download_window_rows(accum, frame_width, window), frame_width, window);
}

} // namespace lantern::gpu
