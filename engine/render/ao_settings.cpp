#include "render/ao_settings.h"

#include "render/primitive_bounds.h"

#include <algorithm>

namespace lantern {

AoSettings resolve_ao_settings(const AoSettings& ao, const FlatScene& flat) {
    AoSettings r = ao;
    if (r.radius <= 0.0f) {
        const Aabb box = world_bounds(flat);
        float diagonal = box.empty() ? 0.0f : glm::length(box.extent());
        r.radius = diagonal > 0.0f ? 0.1f * diagonal : 1.0f;
    }
    if (r.max_distance <= 0.0f) r.max_distance = r.radius;
    return r;
}

shader::AoPassParams ao_pass_params(const AoSettings& settings) {
    shader::AoPassParams p{};
    p.samples = settings.samples;
    p.blur = settings.blur;
    p.radius = settings.radius;
    p.bias = settings.bias * settings.radius;
    p.max_distance = settings.max_distance;
    return p;
}

} // namespace lantern
