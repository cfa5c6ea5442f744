#include "gpu/scene_kernel.h"

#include "core/error.h"
#include "sdf/codegen.h"
#include "vk/shader_compiler.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace lantern::gpu {

std::string scene_features_glsl(const FlatScene& flat) {
    auto flag = [](bool on) { return std::string(on ? "1" : "0"); };
    return "// The features of this scene (engine/gpu/scene_kernel.cpp).\n"
           "#ifndef LANTERN_SCENE_FEATURES\n"
           "#define LANTERN_SCENE_FEATURES\n"
           "#define SCENE_ALPHA_TESTED " + flag(flat.alpha_tested) + "\n"
           "#define SCENE_INSTANCED " + flag(!flat.instances.empty()) + "\n"
           "#define SCENE_LAYERED_MATERIALS " + flag(flat.layered_materials) + "\n"
           "#endif\n";
}

std::vector<vk::ShaderFile> scene_kernel_files(const FlatScene& flat, bool with_sdf) {
    std::vector<vk::ShaderFile> files;
    if (with_sdf && !flat.sdf_objects.empty())
        files.push_back({sdf::kGeneratedInclude, sdf::scene_glsl(flat.sdf_objects)});
    if (flat.alpha_tested || !flat.instances.empty() || flat.layered_materials)
        files.push_back({kSceneFeaturesInclude, scene_features_glsl(flat)});
    return files;
}

std::unique_ptr<vk::ComputePipeline> make_scene_kernel(vk::Context& ctx, const FlatScene& flat,
                                                       const KernelSpec& spec) {
    return make_scene_kernel(ctx, scene_kernel_files(flat), spec);
}

std::unique_ptr<vk::ComputePipeline> make_scene_kernel(vk::Context& ctx,
                                                       const std::vector<vk::ShaderFile>& files,
                                                       const KernelSpec& spec) {
    if (files.empty())
        return std::make_unique<vk::ComputePipeline>(ctx, spec.spirv, spec.spirv_bytes,
                                                     spec.binding_count, spec.push_bytes,
                                                     spec.name);
    std::vector<uint32_t> spirv;
    try {
        spirv = vk::compile_kernel(spec.source, files);
    } catch (const std::runtime_error& e) {
        throw DeviceError(std::string("the scene's kernel ") + spec.name +
                          " does not compile: " + e.what());
    }
    return std::make_unique<vk::ComputePipeline>(ctx, spirv.data(),
                                                 spirv.size() * sizeof(uint32_t),
                                                 spec.binding_count, spec.push_bytes, spec.name);
}

} // namespace lantern::gpu
