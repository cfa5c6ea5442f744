#include "gpu/prepared_scene.h"

namespace lantern::gpu {

PreparedScene::PreparedScene(vk::Context& ctx, const Scene& scene, BvhLayout layout)
    : ctx_(ctx), scene_(scene), flat_(flatten_scene(scene)) {
    buffers_ = std::make_unique<SceneBuffers>(ctx, scene, flat_, layout);
}

} // namespace lantern::gpu
