// Axis-aligned bounding boxes (the BVH builder's, the scene's bounds).
#pragma once

#include <glm/glm.hpp>

#include <limits>

namespace lantern {

struct Aabb {
    glm::vec3 min{std::numeric_limits<float>::infinity()};
    glm::vec3 max{-std::numeric_limits<float>::infinity()};

    void grow(glm::vec3 p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void grow(const Aabb& b) {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 extent() const { return max - min; }
    float half_area() const {
        if (empty()) return 0.0f;
        glm::vec3 e = extent();
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
    bool contains(const Aabb& b) const {
        return glm::all(glm::lessThanEqual(min, b.min)) && glm::all(glm::lessThanEqual(b.max, max));
    }
};

} // namespace lantern
