// What `lantern render` writes at the end of a run: the EXR record (beauty, AOV layers under
// their conventional names, provenance, placement in the frame) and the PNG preview, with
// every NaN and Inf replaced by 0 first and counted so that the run can report them.
#pragma once

#include "io/exr.h"
#include "io/image.h"
#include "io/metadata.h"
#include "io/png.h"

#include <cstddef>
#include <string>
#include <vector>

namespace lantern {

struct RenderFiles {
    std::string exr; // "" → no EXR
    std::string png; // "" → no PNG
    FramePlacement placement;
    PngOptions png_options;
    const ExactFilm* film = nullptr; // also written into the EXR when given (write_exr)
};

struct NonfiniteCounts {
    size_t beauty = 0; // values (not pixels) of R, G, B
    size_t layers = 0; // values of every other layer
    size_t total() const { return beauty + layers; }
};

// Sanitizes `beauty` and `layers` in place, renames the layers conventionally (aov.h),
// stores the count in `meta` as "lantern:nonfinite", then writes the EXR and the PNG, each
// atomically. Errors propagate as from write_exr and write_png.
NonfiniteCounts write_render_files(const RenderFiles& files, Image& beauty,
                                   std::vector<ImageLayer>& layers, ImageMetadata meta);

} // namespace lantern
