// The frame-sized accumulation images of the kernels that add samples per pixel (rgb = sum
// of radiance, w = number of samples): allocation, and the read-back of a crop window. The
// kernels address them by frame pixel, so they span the whole frame even for a crop; only
// the window's rows are read back.
#pragma once

#include "core/render.h"
#include "io/image.h"
#include "vk/buffer.h"

#include <glm/vec4.hpp>

#include <vector>

namespace lantern::gpu {

// A zeroed buffer of `vec4s_per_pixel` vec4s for every pixel of a width × height frame.
vk::Buffer make_accumulation(vk::Context& ctx, uint32_t width, uint32_t height,
                             uint32_t vec4s_per_pixel, const char* what);

// The whole frame rows that `window` covers (frame_width × window.height pixels).
std::vector<glm::vec4> download_window_rows(const vk::Buffer& accum, uint32_t frame_width,
                                            const PixelRect& window,
                                            uint32_t vec4s_per_pixel = 1);

// The window's mean image (black pixels where no sample landed).
Image window_mean(const std::vector<glm::vec4>& rows, uint32_t frame_width,
                  const PixelRect& window);
Image window_mean(const vk::Buffer& accum, uint32_t frame_width, const PixelRect& window);

} // namespace lantern::gpu
