// The Embree reference twin of gpu::PhotonMapper: the same photon tracing
// (shaders/shared/photon_trace.h) with the same random numbers, the same hashed grid (a
// stable counting sort on the CPU) and the same gather (shared/photon_gather.h), compiled
// as C++ with Embree answering the ray queries, on all cores.
#pragma once

#include "core/render.h"
#include "cpu/embree_scene.h"
#include "io/image.h"
#include "scene/photon_setup.h"

#include <memory>

namespace lantern::cpu {

// A photon map sorted into the hashed grid of shared/photon_grid.h: cells[e] .. cells[e+1]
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
    explicit PhotonMapper(const Scene& scene);
    ~PhotonMapper();
    Image render(const RenderOptions& options, RenderStats* stats = nullptr,
                 PhotonStats* photon_stats = nullptr);
    // The photons of pass `pass`, in photon order (tests).
    PhotonMaps trace(uint32_t pass) const;
    // Traces pass `pass` and builds both grids for `radius`; no camera pass (benchmarks).
    void trace_and_build(uint32_t pass, float radius, PhotonStats& stats) const;
    float initial_radius() const { return radius0_; }

  private:
    FlatScene flat_;
    shader::FrameParams frame_;
    PhotonSettings settings_;
    uint32_t max_bounces_ = 8;
    glm::vec4 bounds_{0.0f};
    float radius0_ = 0.0f;
    std::vector<shader::GpuPhotonLight> lights_;
    std::unique_ptr<EmbreeScene> embree_;
};

} // namespace lantern::cpu
