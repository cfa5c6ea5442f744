#include "cpu/prepared_scene.h"

namespace lantern::cpu {

PreparedScene::PreparedScene(const Scene& scene)
    : scene_(scene), flat_(flatten_scene(scene)), frame_(make_frame_params(scene, flat_)) {
    embree_ = std::make_unique<EmbreeScene>(flat_);
}

} // namespace lantern::cpu
