// The accumulation images of the kernels that add samples per pixel: exact sums
// (shared/math/exact_sum.h), one i64vec2 a channel (radiance R, G, B and the sample count;
// the path tracer's AOV sums). They hold the window rendered, not the frame: a crop or a
// tile allocates only its own pixels.
//
// A window whose images do not fit the device (one image beyond maxStorageBufferRange, or
// all of them beyond a quarter of the largest device-local heap) is split into bands of
// whole rows, and the device keeps one band's images. Each pass then renders the bands in
// turn: the band's images are zeroed, the kernels add the pass's samples, and the host adds
// what they hold to its copy of the window. The sums are integers, so a banded window's
// sums equal, bit for bit, those of a window kept whole on the device.
// So any resolution renders on any device (lavapipe's storage buffers stop at 128 MiB, a
// 3840×2160 frame's AOV image is 1 GiB).
#pragma once

#include "core/render.h"
#include "io/exact_film.h"
#include "io/image.h"
#include "shared/data/accum_window.h"
#include "shared/data/path_sums.h"
#include "vk/buffer.h"

#include <glm/vec4.hpp>

#include <vector>

namespace lantern::gpu {

class WindowAccumulation {
  public:
    // One image per entry of `channels_per_pixel` (exact sums a pixel). `max_band_pixels` caps
    // the pixels of a band below what the device allows (0: the device's limits alone).
    WindowAccumulation(vk::Context& ctx, const PixelRect& window,
                       std::vector<uint32_t> channels_per_pixel, uint64_t max_band_pixels = 0);

    const PixelRect& window() const { return window_; }
    const std::vector<PixelRect>& bands() const { return bands_; }
    bool banded() const { return bands_.size() > 1; }
    // The device image `i`, holding the pixels of the current band.
    const vk::Buffer& image(size_t i) const { return images_[i]; }

    // Around each submission that adds samples to `band`: zero the device images before,
    // and add them to the host's window after (both only when banded).
    void begin_band(size_t band);
    void end_band(size_t band);

    // Image `i`'s sums over the window, row by row, window.width pixels a row and
    // channels_per_pixel[i] sums a pixel.
    std::vector<glm::i64vec2> sums(size_t i) const;
    // The same, once, at the end: a banded window hands over its host copy (no second one).
    std::vector<glm::i64vec2> take_sums(size_t i);

  private:
    vk::Context& ctx_;
    PixelRect window_;
    std::vector<uint32_t> channels_;
    std::vector<PixelRect> bands_;
    std::vector<vk::Buffer> images_;
    std::vector<std::vector<glm::i64vec2>> host_; // banded only
};

// The push-constant form of a band.
shader::AccumWindow accum_window(const PixelRect& band);

// The rows of `window` split into bands of at most `max_pixels` pixels (at least one row
// each); one band when it fits.
std::vector<PixelRect> bands_of(const PixelRect& window, uint64_t max_pixels);

// The most pixels a band of images of `channels_per_pixel` may have on this device.
uint64_t device_band_pixels(const vk::Context& ctx,
                            const std::vector<uint32_t>& channels_per_pixel);

// The radiance film (io/exact_film.h) of a window's accumulation image `i`.
// (Takes the sums: call it once, at the end.)
ExactFilm radiance_film(WindowAccumulation& accumulation, size_t i = 0);

} // namespace lantern::gpu
