// Image statistics for the test suite and `lantern diff`: how far a render is from a
// reference, in numbers that thresholds can be set on.
#pragma once

#include "io/image.h"

#include <glm/vec3.hpp>

#include <cstddef>

namespace lantern {

// All averages run over every pixel and all three channels. With n = 3·pixels:
//   rmse          = sqrt(Σ (a−b)² / n)
//   relative_mse  = Σ (a−b)² / (b² + 1e-2) / n   — b is the reference; the 1e-2 keeps
//                   dark pixels from dominating (and from dividing by zero)
//   max_abs_error = max |a−b|
//   mean_a/mean_b = Σ a / n, Σ b / n
// Non-finite values propagate (a NaN anywhere makes the errors NaN), so a threshold
// test on a broken image fails instead of passing. Zero-pixel images give all zeros.
struct ImageDiff {
    double rmse = 0.0;
    double relative_mse = 0.0;
    double max_abs_error = 0.0;
    double mean_a = 0.0;
    double mean_b = 0.0;
    size_t pixels = 0;
};

// `b` is the reference. Throws std::invalid_argument when the sizes differ or a buffer
// does not match its size.
ImageDiff compare_images(const Image& a, const Image& b);

// Per-channel mean, accumulated in double; zero for an empty image.
glm::dvec3 mean_rgb(const Image& image);

} // namespace lantern
