// Combining renders of the same frame made by separate runs. Samples are indexed (DESIGN
// decision 2), so runs that cover different sample ranges — `--seed-offset` — are pieces of
// one longer run. Runs that stored their exact sums (`render --sums`, io/exact_film.h) add
// up to that run's film, and so to its images bit for bit; others are weighted by their
// sample counts, which reproduces that run up to float rounding.
#pragma once

#include "io/exr.h"

#include <string>
#include <vector>

namespace lantern {

struct NamedExr {
    std::string path; // for messages
    ExrFile file;
};

// The renders of the same frame as one: when every input has a film of one kind, the images
// developed from the sum of the films (and that sum as the result's film); otherwise the
// sample-count-weighted mean of beauty and every layer, sum_i spp_i * image_i / sum_i spp_i,
// with a warning when some inputs had films. The result's "lantern:spp" is the sum; its
// "lantern:sample_offset" is the first sample when the runs' ranges join into one, and is
// dropped otherwise (as is "lantern:seed" when the seeds differ); "lantern:nonfinite" adds
// up. Throws InputError naming the file for fewer than two inputs, a missing or
// non-positive "lantern:spp", or a different size, placement or set of layers. Overlapping
// sample ranges of the same seed (the same samples twice) or different scenes or
// integrators are allowed but described in `warnings`.
ExrFile merge_renders(const std::vector<NamedExr>& inputs, std::vector<std::string>& warnings);

} // namespace lantern
