// The Embree reference twin of gpu::PhotonMapper: the same photon tracing
// (shaders/shared/integrators/photon_trace.h) with the same random numbers, the same hashed grid (a
// stable counting sort on the CPU) and the same gather (shared/integrators/photon_gather.h), compiled
// as C++ with Embree answering the ray queries, on all cores.
#pragma once

#include "core/render.h"
#include "io/exact_film.h"
#include "cpu/prepared_scene.h"
#include "io/image.h"
#include "render/photon_setup.h"

#include <memory>

namespace lantern::cpu {

// A photon map sorted into the hashed grid of shared/data/photon_grid.h: cells[e] .. cells[e+1]
// are the positions in `index` of entry e's photons.
struct PhotonGrid {
    uint32_t table_size = 0;
    float cell_size = 0.0f;
    std::vector<uint32_t> cells; // table_size + 1 offsets
    std::vector<uint32_t> index; // photon indices in entry order (stable)
};

PhotonGrid build_photon_grid(const std::vector<shader::GpuPhoton>& photons, float cell_size);

class PhotonMapper {
  public:
    // InputError on bad photon settings (check_photon_settings).
    explicit PhotonMapper(const PreparedScene& scene); // keeps a reference
    ~PhotonMapper();
    // `film`, when given, receives the exact sums the image was made from (io/exact_film.h).
    Image render(const RenderOptions& options, RenderStats* stats = nullptr,
                 PhotonStats* photon_stats = nullptr, ExactFilm* film = nullptr);
    // The photons of pass `pass`, in photon order (tests).
    PhotonMaps trace(uint32_t pass) const;
    // Traces pass `pass` and builds both grids for `radius`; no camera pass (benchmarks).
    void trace_and_build(uint32_t pass, float radius, PhotonStats& stats) const;
    float initial_radius() const { return setup_.radius0; }

  private:
    const PreparedScene& scene_;
    const shader::FrameParams& frame_;
    PhotonSetup setup_;
    const PhotonSettings& settings_ = setup_.settings;
};

} // namespace lantern::cpu
