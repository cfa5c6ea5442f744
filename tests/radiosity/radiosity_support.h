// Scenes and measurements for the radiosity tests (CPU and GPU suites): rooms and blocks
// built in code (beside radiosity/analytic.h's builders), and dense form-factor matrices.
#pragma once

#include "radiosity/analytic.h"
#include "radiosity/radiosity.h"
#include "render/flat_scene.h"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <numeric>
#include <vector>

namespace lantern::test {

using radiosity::add_disk;
using radiosity::add_material;
using radiosity::add_quad_facing;
using radiosity::element_meshes;
using radiosity::mesh_form_factor;

// A camera and film that the tests never look through unless they render.
inline Scene empty_scene() {
    Scene s;
    s.source = "test scene";
    s.integrator = "radiosity";
    s.film.width = s.film.height = 16;
    s.radiosity.adaptive = false;
    s.radiosity.samples = 16; // the tolerances below are set for this many
    return s;
}

// The faces of the axis-aligned box [lo, hi], facing in (a room) or out (a block); a block
// standing on a floor leaves out its bottom (it would coincide with the floor).
inline void add_box(Scene& s, glm::vec3 lo, glm::vec3 hi, bool facing_in, uint32_t material,
                    bool bottom = true) {
    for (int axis = 0; axis < 3; ++axis)
        for (int end = 0; end < 2; ++end) {
            if (!bottom && axis == 1 && end == 0) continue;
            int u = (axis + 1) % 3, v = (axis + 2) % 3;
            glm::vec3 q[4];
            for (int k = 0; k < 4; ++k) {
                glm::vec3 p;
                p[axis] = end ? hi[axis] : lo[axis];
                p[u] = (k == 1 || k == 2) ? hi[u] : lo[u];
                p[v] = (k >= 2) ? hi[v] : lo[v];
                q[k] = p;
            }
            glm::vec3 out(0.0f);
            out[axis] = end ? 1.0f : -1.0f;
            add_quad_facing(s, q[0], q[1], q[2], q[3], facing_in ? -out : out, material);
        }
}

// Every row of the mesh's form-factor matrix, dense (n x n).
inline std::vector<float> all_rows(radiosity::FormFactorBackend& backend, uint32_t n) {
    std::vector<uint32_t> ids(n);
    std::iota(ids.begin(), ids.end(), 0u);
    std::vector<float> out;
    backend.rows(ids, out);
    return out;
}

} // namespace lantern::test
