// Host driver of kernels/radiosity_form_factors.comp and kernels/radiosity_hemicube.comp:
// rows of form factors with visibility through our BVH, split into submissions of bounded
// work (about rays_per_submit visibility rays) and dispatches within the device's limits.
#pragma once

#include "gpu/scene_buffers.h"
#include "radiosity/radiosity.h"
#include "vk/pipeline.h"

#include <memory>

namespace lantern::gpu {

class RadiosityFormFactors : public radiosity::FormFactorBackend {
  public:
    // Keeps references to `ctx` and `buffers`.
    RadiosityFormFactors(vk::Context& ctx, const SceneBuffers& buffers,
                         const RadiositySettings& settings, uint32_t seed);
    ~RadiosityFormFactors() override;

    void set_mesh(const radiosity::PatchMesh& mesh) override;
    void query(const std::vector<uint32_t>& ids, Query query, std::vector<float>& out) override;
    uint32_t preferred_batch() const override;

    double device_ms() const { return device_ms_; } // kernel time summed over calls

    // Rays per submission: a fraction of a second on lavapipe (tests lower it to make many).
    uint64_t rays_per_submit = uint64_t(1) << 23;

  private:
    vk::Buffer& scratch(vk::Buffer& buffer, VkDeviceSize bytes, const char* label);

    vk::Context& ctx_;
    const SceneBuffers& buffers_;
    RadiositySettings settings_;
    uint32_t seed_;
    std::vector<shader::GpuElement> elements_host_; // for reciprocity (hemicube columns)
    double device_ms_ = 0.0;
    std::unique_ptr<vk::ComputePipeline> form_factor_pipeline_, hemicube_pipeline_;
    vk::Buffer elements_, patch_nodes_, patch_roots_, row_ids_, out_;
};

} // namespace lantern::gpu
