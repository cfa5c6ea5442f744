// Putting a frame together from parts rendered separately (`lantern render --crop/--tile`):
// each part is an EXR whose data window sits inside the display window of the whole frame.
#pragma once

#include "io/merge.h"

#include <string>
#include <vector>

namespace lantern {

// The whole frame from parts of it. Every part must have the same frame (display window)
// and channels; parts must not overlap, and together they must cover the frame unless
// `allow_gaps` (gaps are then black). The result's metadata is the first part's, with
// "lantern:spp" the smallest count among the parts (a warning says when they differ) and
// "lantern:nonfinite" the sum. Throws InputError naming the offending file.
ExrFile assemble_parts(const std::vector<NamedExr>& parts, bool allow_gaps,
                       std::vector<std::string>& warnings);

} // namespace lantern
