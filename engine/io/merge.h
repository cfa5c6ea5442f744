// Combining renders of the same frame made by separate runs. Samples are indexed (DESIGN
// decision 2), so runs that cover different sample ranges — `--seed-offset` — are pieces of
// one longer run: weighting each by its sample count reproduces that run up to rounding.
#pragma once

#include "io/exr.h"

#include <string>
#include <vector>

namespace lantern {

struct NamedExr {
    std::string path; // for messages
    ExrFile file;
};

// The sample-count-weighted mean of renders of the same frame: beauty and every layer,
// sum_i spp_i * image_i / sum_i spp_i. The result's "lantern:spp" is the sum; its
// "lantern:sample_offset" is the first sample when the runs' ranges join into one, and is
// dropped otherwise (as is "lantern:seed" when the seeds differ); "lantern:nonfinite" adds
// up. Throws InputError naming the file for fewer than two inputs, a missing or
// non-positive "lantern:spp", or a different size, placement or set of layers. Overlapping
// sample ranges of the same seed (the same samples twice) or different scenes or
// integrators are allowed but described in `warnings`.
ExrFile merge_renders(const std::vector<NamedExr>& inputs, std::vector<std::string>& warnings);

} // namespace lantern
