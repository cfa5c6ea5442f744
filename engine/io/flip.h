// A perceptual image difference after FLIP (Andersson et al., "FLIP: A Difference Evaluator
// for Alternating Images", 2020): the error a viewer sees when flipping between two images
// on a monitor. Both images are tone mapped to display values first (LDR-FLIP), filtered by
// contrast-sensitivity functions of the eye in an opponent colour space, compared as
// Hunt-adjusted CIELab colours (HyAB distance), and the result is raised where edges or
// points differ. Per pixel 0 means indistinguishable and 1 the largest difference.
//
// This is our implementation of the published method ("FLIP-like"): it follows the paper's
// pipeline and constants, but is not NVIDIA's reference code and its values can differ from
// it slightly (edge handling, filter radii).
#pragma once

#include "io/image.h"
#include "io/png.h"

#include <vector>

namespace lantern {

struct FlipOptions {
    // Pixels per degree of visual angle: 67 is a 0.7 m wide 4K monitor seen from 0.7 m.
    double pixels_per_degree = 67.0;
    PngOptions display; // how linear values become display values (exposure, tone map)
};

struct FlipResult {
    std::vector<float> error; // per pixel, row-major, in [0, 1]
    double mean = 0.0;
    double max = 0.0;
};

// `test` against `reference`; both must have the same size (std::invalid_argument).
FlipResult flip_error(const Image& test, const Image& reference, const FlipOptions& options = {});

// An error map as 8-bit sRGB bytes (3 per pixel), dark for 0 through purple and orange to
// pale yellow for 1, for `lantern diff --heatmap`.
std::vector<uint8_t> error_heatmap(const std::vector<float>& error);

} // namespace lantern
