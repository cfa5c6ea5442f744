// Host driver of the photon-mapping kernels: per image pass, photon_trace (batches of
// bounded size; or, with --kernel wavefront, the same tracing as stages over queues:
// photon_stage_emit, photon_stage_extend, photon_stage_scatter per material type) fills the
// global and caustic maps, photon_count / photon_scan /
// photon_scan_add / photon_scatter / photon_sort build each map's hashed grid (entries in
// photon-id order, so renders are byte-identical run to run), and photon_gather adds one
// camera sample per pixel (tiles) with that pass's shrinking radius (progressive photon
// mapping, docs/photon-mapping.md).
#pragma once

#include "core/render.h"
#include "io/exact_film.h"
#include "gpu/accumulation_image.h"
#include "gpu/prepared_scene.h"
#include "io/image.h"
#include "render/photon_setup.h"
#include "vk/pipeline.h"

#include <memory>

namespace lantern::gpu {

class PhotonMapper {
  public:
    // InputError on bad photon settings (check_photon_settings).
    explicit PhotonMapper(const PreparedScene& scene); // keeps a reference
    ~PhotonMapper();
    // options.spp passes, each with a fresh photon map of scene.photon.photons photons and
    // one camera sample per pixel; photon pass i is sample index i.
    // `film`, when given, receives the exact sums the image was made from (io/exact_film.h).
    Image render(const RenderOptions& options, RenderStats* stats = nullptr,
                 PhotonStats* photon_stats = nullptr, ExactFilm* film = nullptr);
    // The photons of pass `pass`, as the kernel stored them (tests); `staged`: by the
    // photon stages.
    PhotonMaps trace(uint32_t pass, bool staged = false);
    // Traces pass `pass` (by the photon stages when `staged`) and builds both grids for
    // `radius`; no camera pass (benchmarks).
    void trace_and_build(uint32_t pass, float radius, PhotonStats& stats, bool staged = false);
    float initial_radius() const { return setup_.radius0; }

  private:
    struct DeviceMap;
    struct Stages;
    void trace_pass(uint32_t pass, PhotonStats& stats);
    // One submission's photon batches [first, last) of pass `pass`: photon_trace, or the
    // photon stages when staged_ (kernels/photon_stage_*.comp).
    void record_trace(VkCommandBuffer cmd, uint32_t pass, uint32_t first, uint32_t last) const;
    Stages& stages();
    void build_map(DeviceMap& map, uint32_t count, float cell_size, VkCommandBuffer cmd);
    void build_maps(float radius, PhotonStats& stats);
    void gather(WindowAccumulation& accumulation, uint32_t sample, float radius,
                PhotonStats& stats);

    const PreparedScene& scene_;
    vk::Context& ctx_;
    PhotonSetup setup_;
    const PhotonSettings& settings_ = setup_.settings;
    vk::Buffer lights_, counters_;
    std::unique_ptr<DeviceMap> maps_[2];
    uint32_t stored_[2] = {0, 0};
    std::unique_ptr<vk::ComputePipeline> trace_, count_, scan_, scan_add_, scatter_, sort_, gather_;
    std::unique_ptr<Stages> stages_; // created on first use
    bool staged_ = false;            // trace by the stages (RenderOptions::path_kernel)
};

} // namespace lantern::gpu
