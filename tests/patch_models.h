// Bezier patch models for the tessellation tests (tests/geometry, tests/gpu).
#pragma once

#include "scene/scene.h"

#include <glm/geometric.hpp>

namespace lantern::test {

// A closed surface of six bicubic patches: the faces of the cube [-1, 1]³, each a 4 × 4 grid
// of control points pushed onto the unit sphere, then stretched by `scale` so that the faces
// need different segment counts. Each face's (u, v) axes a, b have a × b outward, and the
// control points of a shared edge are computed from the same exact coordinates, so they are
// bitwise equal in both faces.
inline BezierPatchSet rounded_box(glm::vec3 scale) {
    BezierPatchSet set;
    set.name = "rounded box";
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {1.0f, -1.0f}) {
            const glm::vec3 n = sign * axes[axis];
            const glm::vec3 a = axes[(axis + 1) % 3];
            const glm::vec3 b = sign * axes[(axis + 2) % 3];
            // Symmetric about 0 exactly, so that a coordinate negated by one face's axes is
            // the other face's bit for bit.
            const float grid[4] = {-1.0f, -1.0f / 3.0f, 1.0f / 3.0f, 1.0f};
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 4; ++i) {
                    glm::vec3 c = n + grid[i] * a + grid[j] * b;
                    set.control_points.push_back(scale * glm::normalize(c));
                }
        }
    return set;
}

} // namespace lantern::test
