// An ambient-occlusion image of a whole frame, as the AO drivers (engine/gpu/ao,
// engine/cpu/ao) hand it back, and what is made of it: the error between two of them and
// the render output (a grey beauty and the EXR's "ao" layer).
#pragma once

#include "core/render.h"
#include "io/image.h"

#include <cstdint>
#include <vector>

namespace lantern {

struct AoFrame {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> ao;   // per pixel, row-major, in [0, 1]; 1 where the camera ray escapes
    std::vector<uint8_t> hit; // 1 where the pixel's camera ray met a surface
};

// Mean of the AO over the pixels that saw a surface (1 when none did).
double ao_mean(const AoFrame& f);

// Mean |a − b| over the pixels where both saw a surface (0 when there are none); the frames
// must be of one size (std::invalid_argument otherwise).
double ao_mean_abs_error(const AoFrame& a, const AoFrame& b);

// The rectangle `window` of the frame as a grey beauty image and an "ao" layer.
void ao_render_output(const AoFrame& f, PixelRect window, Image& beauty,
                      std::vector<ImageLayer>& layers);

} // namespace lantern
