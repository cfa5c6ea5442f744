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
#include <vector>

namespace lantern::gpu {

struct KernelSpec {
    const char* source;     // path in the shaders/ tree, e.g. "kernels/pathtrace.comp"
    const uint32_t* spirv;  // its build-time SPIR-V (lantern_spv_<name>)
    size_t spirv_bytes;
    uint32_t binding_count;
    uint32_t push_bytes;
    const char* name;
};

inline const char* kSceneFeaturesInclude = "generated/scene_features.glsl";

// The generated files a scene's kernels compile with (none: the build-time SPIR-V serves);
// without `with_sdf`, its features only (the ray-batch kernels leave SDF objects as boxes).
std::vector<vk::ShaderFile> scene_kernel_files(const FlatScene& flat, bool with_sdf = true);

// DeviceError when the generated code does not compile.
std::unique_ptr<vk::ComputePipeline> make_scene_kernel(vk::Context& ctx, const FlatScene& flat,
                                                       const KernelSpec& spec);
// The same with the generated files given.
std::unique_ptr<vk::ComputePipeline> make_scene_kernel(vk::Context& ctx,
                                                       const std::vector<vk::ShaderFile>& files,
                                                       const KernelSpec& spec);

} // namespace lantern::gpu
