// The pipeline of a kernel that traces the scene: its build-time SPIR-V for a scene without
// SDF objects or alpha-tested triangles, else the same kernel source compiled at load time
// with the scene's SDF functions in place of shaders/generated/sdf_scene.glsl and its
// features in place of shaders/generated/scene_features.glsl (vk::compile_kernel, cached by
// hash). Every kernel that includes common/bvh_traverse.glsl sees them this way.
#pragma once

#include "render/flat_scene.h"
#include "vk/pipeline.h"
#include "vk/shader_compiler.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lantern::gpu {

struct KernelSpec {
    const char* source;     // path in the shaders/ tree, e.g. "kernels/pathtrace.comp"
    const uint32_t* spirv;  // its build-time SPIR-V (lantern_spv_<name>)
    size_t spirv_bytes;
    uint32_t binding_count;
    uint32_t push_bytes;
    const char* name;
    bool optimize = false; // SPIRV-Tools' passes on the load-time SPIR-V (vk::compile_kernel)
};

inline const char* kSceneFeaturesInclude = "generated/scene_features.glsl";

// What a scene's kernels are compiled for (shaders/shared/data/scene_features.h). The
// defaults are the shipped generated/scene_features.glsl's: what the build-time SPIR-V has.
struct SceneFeatures {
    bool alpha_tested = false;
    bool instanced = false;
    bool layered_materials = false;
    bool csg = false; // some CSG shape: the traversals trace them (shared/integrators/csg.h)
    uint32_t material_types = 0xffffffffu; // bit 1 << MATERIAL_*
    uint32_t texture_kinds = 0xffffffffu;  // bit 1 << TEXTURE_*
    bool spheres = true;
    bool punctual_lights = true;
    bool environment_map = true;
    uint32_t integrator = 255; // an INTEGRATOR_*, or 255 for any
    bool operator==(const SceneFeatures& o) const {
        return alpha_tested == o.alpha_tested && instanced == o.instanced &&
               layered_materials == o.layered_materials && csg == o.csg &&
               material_types == o.material_types &&
               texture_kinds == o.texture_kinds && spheres == o.spheres &&
               punctual_lights == o.punctual_lights && environment_map == o.environment_map &&
               integrator == o.integrator;
    }
};
constexpr uint32_t kAnyIntegrator = 255;

// The features a scene uses; `integrator` that of the kernel (kAnyIntegrator: all).
SceneFeatures scene_features(const FlatScene& flat, uint32_t integrator = kAnyIntegrator);
std::string scene_features_glsl(const SceneFeatures& features);

// LANTERN_GENERIC_KERNELS=1: kernels keep every material type, texture kind, light and
// integrator (the features a scene must have still set), to measure what specialising gains.
bool generic_kernels();
// The same for the kernels made from now on (the bench times both kinds).
void set_generic_kernels(bool generic);

// The generated files a scene's kernels compile with (none: the build-time SPIR-V serves);
// without `with_sdf`, its features only (the ray-batch kernels leave SDF objects as boxes).
// `material_types`, when given, replaces the scene's (the wavefront's kernels of one bin),
// generic kernels or not.
std::vector<vk::ShaderFile> scene_kernel_files(const FlatScene& flat, bool with_sdf = true,
                                               uint32_t integrator = kAnyIntegrator,
                                               std::optional<uint32_t> material_types = {});

// DeviceError when the generated code does not compile.
std::unique_ptr<vk::ComputePipeline> make_scene_kernel(vk::Context& ctx, const FlatScene& flat,
                                                       const KernelSpec& spec,
                                                       uint32_t integrator = kAnyIntegrator);
// The same with the generated files given.
std::unique_ptr<vk::ComputePipeline> make_scene_kernel(vk::Context& ctx,
                                                       const std::vector<vk::ShaderFile>& files,
                                                       const KernelSpec& spec);

} // namespace lantern::gpu
