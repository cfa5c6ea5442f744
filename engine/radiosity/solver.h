// The notes' radiosity system L_i = Le_i + rho_i sum_j F_ij L_j (radiance units, RGB),
// solved three ways:
//   jacobi, gauss_seidel: iterate over the form-factor matrix kept as sparse rows (only the
//     nonzero F_ij: patches that face each other and are not fully hidden);
//   progressive: shoot from the patches with the most unshot power, computing only the
//     form factors to them, so the matrix is never stored (Cohen et al. 1988; the receivers'
//     side estimates them, as in Wallace et al. 1989), with the ambient estimate of the
//     power not shot yet for display.
// All stop when the residual (the change of a sweep, or the unshot power, over the emitted
// power) falls below the tolerance.
#pragma once

#include "radiosity/mesh.h"

#include <functional>
#include <vector>

namespace lantern::radiosity {

// Form factors F(rows[r] -> j) for every element j, written at out[r * n + j] (or, for a
// column function, F(j -> ids[c]) at out[c * n + j]).
using RowFn = std::function<void(const std::vector<uint32_t>& ids, std::vector<float>& out)>;

// Compressed sparse rows of the nonzero form factors.
struct SparseRows {
    std::vector<uint64_t> offsets{0}; // row i is [offsets[i], offsets[i + 1])
    std::vector<uint32_t> columns;
    std::vector<float> values;
    uint32_t row_count() const { return uint32_t(offsets.size() - 1); }
    size_t nonzeros() const { return values.size(); }
    double row_sum(uint32_t row) const;
};

// Every row of an n-element system, computed `batch` rows at a time.
SparseRows gather_rows(uint32_t n, uint32_t batch, const RowFn& rows);

struct SolveStats {
    uint32_t iterations = 0; // sweeps or shooting steps
    uint32_t shots = 0;      // progressive: rows shot
    double residual = 0.0;   // at the end, relative to the emitted power
    bool converged = false;
    double seconds = 0.0;             // solving, without computing form factors
    double form_factor_seconds = 0.0; // progressive: computing the shooters' rows
    uint64_t form_factors = 0;        // progressive: pairs computed
};

// Jacobi or Gauss-Seidel from `initial` (empty: from the emission). A nonzero `background`
// lights each element through the part of its hemisphere the rows leave uncovered.
std::vector<glm::vec3> solve_iterative(const std::vector<Element>& elements, const SparseRows& f,
                                       bool gauss_seidel, const RadiositySettings& settings,
                                       glm::vec3 background, std::vector<glm::vec3> initial,
                                       SolveStats& stats);

// Progressive refinement, shooting settings.shoot_batch patches per step; `columns` gives
// what every element gathers from the shooters (the same F_js the iterative solvers use,
// so all three solve one system). The result includes the ambient term for the power left
// unshot.
std::vector<glm::vec3> solve_progressive(const std::vector<Element>& elements, const RowFn& columns,
                                         const RadiositySettings& settings, SolveStats& stats);

} // namespace lantern::radiosity
