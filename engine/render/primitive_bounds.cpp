#include "render/primitive_bounds.h"

namespace lantern {

Aabb primitive_bounds(const shader::GpuPrimitive& p) {
    Aabb box;
    switch (shader::prim_kind(p)) {
    case shader::PRIM_SDF: // p0, p1: its box
    case shader::PRIM_CSG:
        box.grow(glm::vec3(p.p0));
        box.grow(glm::vec3(p.p1));
        break;
    case shader::PRIM_INSTANCE: // p1, p2: its world box
        box.grow(glm::vec3(p.p1));
        box.grow(glm::vec3(p.p2));
        break;
    case shader::PRIM_SPHERE: // p0: centre, p1.x: radius
        box.grow(glm::vec3(p.p0) - glm::vec3(p.p1.x));
        box.grow(glm::vec3(p.p0) + glm::vec3(p.p1.x));
        break;
    default: // a triangle's corners
        box.grow(glm::vec3(p.p0));
        box.grow(glm::vec3(p.p1));
        box.grow(glm::vec3(p.p2));
        break;
    }
    return box;
}

std::vector<Aabb> primitive_bounds(const std::vector<shader::GpuPrimitive>& prims) {
    std::vector<Aabb> out;
    out.reserve(prims.size());
    for (const shader::GpuPrimitive& p : prims) out.push_back(primitive_bounds(p));
    return out;
}

Aabb scene_bounds(const std::vector<shader::GpuPrimitive>& prims) {
    Aabb box;
    for (const shader::GpuPrimitive& p : prims) box.grow(primitive_bounds(p));
    return box;
}

} // namespace lantern
