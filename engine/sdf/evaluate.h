// The CPU evaluator of SDF trees: interprets an SdfObject's nodes with the same shared
// functions (shaders/shared/sdf_*.h) that the generated GLSL calls, in the same order, so
// the two backends compute the same field.
#pragma once

#include "scene/sdf_tree.h"

#include <cstdint>

namespace lantern::sdf {

// The signed distance of the object's tree at p (world space) and the material of the node
// whose surface is nearest (through the combinations' picks).
float field(const SdfObject& object, glm::vec3 p, uint32_t* material = nullptr);

// What the march steps by: the field divided by the object's Lipschitz factor.
inline float safe_distance(const SdfObject& object, glm::vec3 p) {
    return field(object, p) / object.lipschitz;
}

} // namespace lantern::sdf
