#include "gpu/scene_kernel.h"

#include "core/error.h"
#include "sdf/codegen.h"
#include "vk/shader_compiler.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace lantern::gpu {

std::unique_ptr<vk::ComputePipeline> make_scene_kernel(vk::Context& ctx, const FlatScene& flat,
                                                       const KernelSpec& spec) {
    if (flat.sdf_objects.empty())
        return std::make_unique<vk::ComputePipeline>(ctx, spec.spirv, spec.spirv_bytes,
                                                     spec.binding_count, spec.push_bytes,
                                                     spec.name);
    std::vector<uint32_t> spirv;
    try {
        spirv = vk::compile_kernel(spec.source,
                                   {{sdf::kGeneratedInclude, sdf::scene_glsl(flat.sdf_objects)}});
    } catch (const std::runtime_error& e) {
        throw DeviceError(std::string("the scene's SDF kernel ") + spec.name +
                          " does not compile: " + e.what());
    }
    return std::make_unique<vk::ComputePipeline>(ctx, spirv.data(),
                                                 spirv.size() * sizeof(uint32_t),
                                                 spec.binding_count, spec.push_bytes, spec.name);
}

} // namespace lantern::gpu
