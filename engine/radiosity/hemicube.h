// Turning hemicube item buffers into form-factor rows: each pixel adds its delta form factor
// (shared/math/form_factor.h) to the element it sees. Both backends trace the item buffers (the
// element behind every pixel) and share this sum.
#pragma once

#include "shared/data/radiosity_data.h"

#include <cstdint>
#include <vector>

namespace lantern::radiosity {

// Delta form factors of the 3 res² pixels of a hemicube of `resolution`.
std::vector<float> hemicube_delta_form_factors(uint32_t resolution);

// ids[r * pixels + p]: the element (or kInvalid) seen through pixel p from row r's shooter.
// Writes the rows' form factors to out[r * n + j].
void hemicube_rows(const std::vector<uint32_t>& ids, uint32_t row_count, uint32_t resolution,
                   uint32_t n, std::vector<float>& out);

// Turns rows F(ids[r] -> j) into columns F(j -> ids[r]) in place by reciprocity,
// F_ji = F_ij A_i / A_j (areas in elements[].p0.w).
void rows_to_columns(const std::vector<uint32_t>& ids,
                     const std::vector<shader::GpuElement>& elements, std::vector<float>& out);

} // namespace lantern::radiosity
