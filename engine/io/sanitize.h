// NaN and Inf must never reach an output file: one bad sample would poison every filter,
// diff and mean computed from it. The renderer calls this before writing and reports the
// count, since a non-zero count points at a bug worth knowing about.
#pragma once

#include <cstddef>
#include <vector>

namespace lantern {

// Replaces every NaN, +Inf and -Inf in `data` by 0; returns how many it replaced.
size_t sanitize_nonfinite(std::vector<float>& data);

// How many values in `data` are NaN or ±Inf, without changing anything.
size_t count_nonfinite(const std::vector<float>& data);

} // namespace lantern
