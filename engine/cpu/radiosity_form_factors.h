// The Embree reference's radiosity form factors: the estimators of
// shaders/shared/integrators/form_factor_visibility.h and shaders/shared/integrators/hemicube.h compiled as C++,
// with Embree casting the visibility rays, on all cores. Same sample points as the GPU
// kernels, so the two agree up to floating-point differences between the traversals.
#pragma once

#include "cpu/embree_scene.h"
#include "radiosity/radiosity.h"

namespace lantern::cpu {

class RadiosityFormFactors : public radiosity::FormFactorBackend {
  public:
    // Keeps references to `embree` and `flat` (the scene `embree` was built from).
    RadiosityFormFactors(const EmbreeScene& embree, const FlatScene& flat,
                         const RadiositySettings& settings, uint32_t seed);

    void set_mesh(const radiosity::PatchMesh& mesh) override;
    void query(const std::vector<uint32_t>& ids, Query query, std::vector<float>& out) override;
    uint32_t preferred_batch() const override { return 64; }

  private:
    const EmbreeScene& embree_;
    const FlatScene& flat_;
    RadiositySettings settings_;
    uint32_t seed_;
    std::vector<shader::GpuElement> elements_;
    std::vector<shader::GpuPatchNode> nodes_;
    std::vector<uint32_t> roots_;
};

} // namespace lantern::cpu
