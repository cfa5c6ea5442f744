// The ambient-occlusion settings with their automatic values filled in: lengths that the
// scene leaves at 0 become a fraction of the scene's size, so that the same defaults work
// for scenes in millimetres and in metres.
#pragma once

#include "render/flat_scene.h"
#include "shared/data/ao_data.h"

namespace lantern {

// radius 0 → a tenth of the diagonal of the primitives' bounding box (1 for an empty
// scene); max_distance 0 → the radius.
AoSettings resolve_ao_settings(const AoSettings& ao, const FlatScene& flat);

// The AO kernels' push constants for resolved settings (tile and samples left at 0).
shader::AoPassParams ao_pass_params(const AoSettings& settings);

} // namespace lantern
