#include "gpu/scene_kernel.h"

#include "core/error.h"
#include "sdf/codegen.h"
#include "vk/shader_compiler.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace lantern::gpu {

SceneFeatures scene_features(const FlatScene& flat, uint32_t integrator) {
    SceneFeatures f;
    f.alpha_tested = flat.alpha_tested;
    f.instanced = !flat.instances.empty();
    f.layered_materials = flat.layered_materials;
    f.csg = flat.csg_count > 0;
    f.material_types = 0;
    for (const shader::GpuMaterial& m : flat.materials)
        f.material_types |= 1u << (shader::floatBitsToUint(m.base_color.w) & 31u);
    f.texture_kinds = 0;
    for (const shader::GpuTexture& t : flat.textures)
        f.texture_kinds |= 1u << (shader::floatBitsToUint(t.info.x) & 31u);
    f.spheres = flat.sphere_count > 0;
    f.punctual_lights = !flat.point_lights.empty();
    f.environment_map = !flat.env_cdf.empty();
    f.integrator = integrator;
    return f;
}

std::string scene_features_glsl(const SceneFeatures& f) {
    auto flag = [](bool on) { return std::string(on ? "1" : "0"); };
    auto mask = [](uint32_t m) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "0x%08xu", m);
        return std::string(buf);
    };
    return "// The features of this scene (engine/gpu/scene_kernel.cpp).\n"
           "#ifndef LANTERN_SCENE_FEATURES\n"
           "#define LANTERN_SCENE_FEATURES\n"
           "#define SCENE_ALPHA_TESTED " + flag(f.alpha_tested) + "\n"
           "#define SCENE_INSTANCED " + flag(f.instanced) + "\n"
           "#define SCENE_LAYERED_MATERIALS " + flag(f.layered_materials) + "\n"
           "#define SCENE_CSG " + flag(f.csg) + "\n"
           "#define SCENE_MATERIAL_TYPES " + mask(f.material_types) + "\n"
           "#define SCENE_TEXTURE_KINDS " + mask(f.texture_kinds) + "\n"
           "#define SCENE_SPHERES " + flag(f.spheres) + "\n"
           "#define SCENE_PUNCTUAL_LIGHTS " + flag(f.punctual_lights) + "\n"
           "#define SCENE_ENVIRONMENT_MAP " + flag(f.environment_map) + "\n"
           "#define SCENE_INTEGRATOR " + std::to_string(f.integrator) + "u\n"
           "#endif\n";
}

std::vector<vk::ShaderFile> scene_kernel_files(const FlatScene& flat, bool with_sdf, uint32_t integrator,
                                               std::optional<uint32_t> material_types) {
    std::vector<vk::ShaderFile> files;
    if (with_sdf && !flat.sdf_objects.empty())
        files.push_back({sdf::kGeneratedInclude, sdf::scene_glsl(flat.sdf_objects)});
    SceneFeatures f = scene_features(flat, integrator);
    if (generic_kernels()) {
        // Everything on but the three the shipped file leaves off when the scene lacks them.
        const SceneFeatures all;
        f.material_types = all.material_types;
        f.texture_kinds = all.texture_kinds;
        f.spheres = f.punctual_lights = f.environment_map = true;
        f.integrator = all.integrator;
    }
    if (material_types) f.material_types = *material_types;
    if (!(f == SceneFeatures{})) files.push_back({kSceneFeaturesInclude, scene_features_glsl(f)});
    return files;
}

namespace {
bool generic_from_environment() {
    const char* v = std::getenv("LANTERN_GENERIC_KERNELS");
    return v != nullptr && *v != '\0' && std::string(v) != "0";
}
bool generic_setting = generic_from_environment();
} // namespace

bool generic_kernels() { return generic_setting; }

void set_generic_kernels(bool generic) { generic_setting = generic; }

std::unique_ptr<vk::ComputePipeline> make_scene_kernel(vk::Context& ctx, const FlatScene& flat,
                                                       const KernelSpec& spec, uint32_t integrator) {
    return make_scene_kernel(ctx, scene_kernel_files(flat, true, integrator), spec);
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
        spirv = vk::compile_kernel(spec.source, files, spec.optimize);
    } catch (const std::runtime_error& e) {
        throw DeviceError(std::string("the scene's kernel ") + spec.name +
                          " does not compile: " + e.what());
    }
    return std::make_unique<vk::ComputePipeline>(ctx, spirv.data(),
                                                 spirv.size() * sizeof(uint32_t),
                                                 spec.binding_count, spec.push_bytes, spec.name);
}

} // namespace lantern::gpu
