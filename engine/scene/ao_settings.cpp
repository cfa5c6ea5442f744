#include "scene/ao_settings.h"

#include "shared/constants.h"

#include <algorithm>

namespace lantern {

AoSettings resolve_ao_settings(const AoSettings& ao, const FlatScene& flat) {
    AoSettings r = ao;
    if (r.radius <= 0.0f) {
        glm::vec3 lo(shader::FLOAT_MAX), hi(-shader::FLOAT_MAX);
        for (const shader::GpuPrimitive& p : flat.primitives) {
            if (shader::prim_kind(p) == shader::PRIM_SDF) { // p0, p1: its box
                lo = glm::min(lo, glm::vec3(p.p0));
                hi = glm::max(hi, glm::vec3(p.p1));
            } else if (shader::prim_kind(p) == shader::PRIM_SPHERE) {
                lo = glm::min(lo, glm::vec3(p.p0) - p.p1.x);
                hi = glm::max(hi, glm::vec3(p.p0) + p.p1.x);
            } else {
                for (const glm::vec4& v : {p.p0, p.p1, p.p2}) {
                    lo = glm::min(lo, glm::vec3(v));
                    hi = glm::max(hi, glm::vec3(v));
                }
            }
        }
        float diagonal = flat.primitives.empty() ? 0.0f : glm::length(hi - lo);
        r.radius = diagonal > 0.0f ? 0.1f * diagonal : 1.0f;
    }
    if (r.max_distance <= 0.0f) r.max_distance = r.radius;
    return r;
}

} // namespace lantern
