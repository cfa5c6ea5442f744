// The pipeline of a kernel that traces the scene: its build-time SPIR-V for a scene without
// SDF objects, else the same kernel source compiled at load time with the scene's SDF
// functions in place of shaders/generated/sdf_scene.glsl (vk::compile_kernel, cached by
// hash). Every kernel that includes common/bvh_traverse.glsl sees SDF objects this way.
#pragma once

#include "render/flat_scene.h"
#include "vk/pipeline.h"

#include <cstddef>
#include <cstdint>
#include <memory>

namespace lantern::gpu {

struct KernelSpec {
    const char* source;     // path in the shaders/ tree, e.g. "kernels/pathtrace.comp"
    const uint32_t* spirv;  // its build-time SPIR-V (lantern_spv_<name>)
    size_t spirv_bytes;
    uint32_t binding_count;
    uint32_t push_bytes;
    const char* name;
};

// DeviceError when the generated code does not compile.
std::unique_ptr<vk::ComputePipeline> make_scene_kernel(vk::Context& ctx, const FlatScene& flat,
                                                       const KernelSpec& spec);

} // namespace lantern::gpu
