// The whole radiosity method, backend-neutral: mesh the scene into patches, compute form
// factors through a backend (the GPU kernels or Embree), solve, refine where the solution
// changes fast (the notes' dynamic subdivision), solve again; then make the Gouraud shading
// data the display kernels read.
#pragma once

#include "radiosity/mesh.h"
#include "radiosity/solver.h"

#include <vector>

namespace lantern::radiosity {

// Form factors with visibility, by the method the settings name. Implemented by
// gpu::RadiosityFormFactors and cpu::RadiosityFormFactors.
class FormFactorBackend {
  public:
    enum class Query : uint32_t { rows, columns }; // the kernel's FF_ROWS, FF_COLUMNS

    virtual ~FormFactorBackend() = default;
    // Makes `mesh` the one the queries refer to (the backend uploads what its kernels read).
    virtual void set_mesh(const PatchMesh& mesh) = 0;
    // For each id i = ids[r] and every element j, at out[r * n + j]:
    //   rows:    F(i -> j);
    //   columns: F(j -> i), what each element gathers from i, each estimated from j as its
    //            row would be (the hemicube, which sees from the shooter only, turns the
    //            shooter's row around by reciprocity).
    virtual void query(const std::vector<uint32_t>& ids, Query query, std::vector<float>& out) = 0;
    // How many rows a call should ask for when all rows are wanted.
    virtual uint32_t preferred_batch() const = 0;

    void rows(const std::vector<uint32_t>& ids, std::vector<float>& out) {
        query(ids, Query::rows, out);
    }
    void columns(const std::vector<uint32_t>& ids, std::vector<float>& out) {
        query(ids, Query::columns, out);
    }
};

struct RadiosityStats {
    uint32_t rounds = 0;           // solves: 1 + adaptive rounds that split something
    uint32_t initial_elements = 0; // before adaptive subdivision
    uint32_t elements = 0;
    uint32_t leaves = 0;
    uint64_t form_factors = 0; // pairs computed, every round
    uint64_t nonzeros = 0;     // jacobi, gauss_seidel: stored entries of the last round
    double form_factor_seconds = 0.0;
    double solve_seconds = 0.0;
    double mesh_seconds = 0.0;
    uint32_t iterations = 0; // of the last solve
    double residual = 0.0;
    bool converged = false;
};

struct RadiositySolution {
    PatchMesh mesh;
    std::vector<glm::vec3> radiance; // per element, ambient included
    Shading shading;
    RadiosityStats stats;
};

RadiositySolution solve_radiosity(const Scene& scene, const FlatScene& flat,
                                  FormFactorBackend& backend);

// Solves once on `mesh` as it is (no refinement): what solve_radiosity runs per round.
std::vector<glm::vec3> solve_on_mesh(const PatchMesh& mesh, const Scene& scene,
                                     FormFactorBackend& backend, std::vector<glm::vec3> initial,
                                     RadiosityStats& stats);

// The leaves whose displayed radiance changes across them by more than
// settings.gradient_threshold times the mean radiance of the non-emitting elements.
std::vector<uint32_t> leaves_to_split(const PatchMesh& mesh, const Shading& shading,
                                      const std::vector<glm::vec3>& radiance,
                                      float gradient_threshold);

} // namespace lantern::radiosity
