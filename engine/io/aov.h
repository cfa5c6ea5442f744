// The extra layers (AOVs) an integrator can hand back with its beauty image, under the
// channel names EXR viewers and compositors expect: A; albedo.R/G/B; N.X/Y/Z; Z; ao; steps.
#pragma once

#include "io/image.h"

#include <cstddef>
#include <string>
#include <vector>

namespace lantern {

enum class Aov {
    alpha,  // "A": coverage, 0 where the camera ray escapes
    albedo, // "albedo.R/G/B": reflectance at the first hit
    normal, // "N.X/Y/Z": world-space shading normal at the first hit
    depth,  // "Z": distance along the camera ray to the first hit
    ao,     // "ao": ambient occlusion in [0, 1]
    steps,  // "steps": traversal or sphere-tracing steps, a cost heat map
};

// A zero-filled layer of `kind` for `pixels` pixels, with its conventional names.
ImageLayer make_aov_layer(Aov kind, size_t pixels);

// The layer under its conventional EXR names. Integrators may call their layers by what
// they hold ("normal", "depth", "alpha", "ao", "steps", "albedo", in any case, with the
// channels in the conventional order); those are renamed. A layer that already uses a
// conventional name, or any other name, is returned as it is.
ImageLayer conventional_layer(ImageLayer layer);

// conventional_layer for every layer.
std::vector<ImageLayer> conventional_layers(std::vector<ImageLayer> layers);

} // namespace lantern
