// Accumulation buffers (rgb = sum of radiance, w = number of samples) to mean images.
#pragma once

#include "io/image.h"

#include <glm/vec4.hpp>

#include <vector>

namespace lantern {

// The mean of each pixel of a width × height block of `sums` whose rows are `row_stride`
// pixels apart, starting at `first`; pixels with no sample are black.
Image image_from_sums(const glm::vec4* first, size_t row_stride, uint32_t width, uint32_t height);

} // namespace lantern
