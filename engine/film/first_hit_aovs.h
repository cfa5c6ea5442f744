// The path tracers' AOV layers (first-hit albedo, shading normal, depth) from the per-pixel
// sums both backends accumulate: radiance_sums[i].w is pixel i's sample count; aov_sums
// holds two vec4 per pixel: (albedo sum, camera-ray sphere-tracing steps sum), then (normal
// sum, depth sum). The steps layer is there when the scene has SDF objects.
#pragma once

#include "io/image.h"

#include <glm/vec4.hpp>

#include <vector>

namespace lantern {

std::vector<ImageLayer> first_hit_aov_layers(const std::vector<glm::vec4>& radiance_sums,
                                             const std::vector<glm::vec4>& aov_sums,
                                             bool sdf_steps = false);

} // namespace lantern
