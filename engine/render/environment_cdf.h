// Builds the importance-sampling tables of an equirectangular environment map (layout in
// shaders/shared/integrators/environment.h) into FlatScene::env_cdf.
#pragma once

#include "render/flat_scene.h"

namespace lantern {

void build_environment_cdf(FlatScene& flat, uint32_t texture_id);

} // namespace lantern
