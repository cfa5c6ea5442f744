#include "core/error.h"
#include "cpu/prepared_scene.h"
#include "gpu/prepared_scene.h"
#include "integrator/integrator.h"

#include <stdexcept>

namespace lantern {

const char* backend_name(Backend backend) { return backend == Backend::gpu ? "gpu" : "embree"; }

Backend parse_backend(const std::string& name, const std::string& what) {
    if (name == "gpu") return Backend::gpu;
    if (name == "embree") return Backend::embree;
    throw InputError(what + " '" + name + "': expected gpu or embree");
}

const std::vector<Backend>& all_backends() {
    static const std::vector<Backend> both = {Backend::gpu, Backend::embree};
    return both;
}

PreparedScene::PreparedScene(const Scene& scene, Backend backend, vk::Context* ctx)
    : scene_(&scene), backend_(backend) {
    if (backend == Backend::gpu && !ctx)
        throw std::logic_error("a GPU prepared scene needs a Vulkan context");
    if (has_surfaces_to_tessellate(scene)) {
        tessellated_ = std::make_unique<Scene>(scene);
        tessellate_scene(*tessellated_, backend, ctx);
        scene_ = tessellated_.get();
    }
    if (backend == Backend::gpu)
        gpu_ = std::make_unique<gpu::PreparedScene>(*ctx, *scene_);
    else
        cpu_ = std::make_unique<cpu::PreparedScene>(*scene_);
}

PreparedScene::~PreparedScene() = default;

const gpu::PreparedScene& PreparedScene::gpu() const {
    if (!gpu_) throw std::logic_error("the scene was prepared for Embree, not the GPU");
    return *gpu_;
}

const cpu::PreparedScene& PreparedScene::cpu() const {
    if (!cpu_) throw std::logic_error("the scene was prepared for the GPU, not Embree");
    return *cpu_;
}

} // namespace lantern
