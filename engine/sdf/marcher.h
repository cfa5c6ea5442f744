// The C++ context of shared/integrators/sphere_trace.h: the functions that the generated GLSL defines
// per scene, answered by the CPU evaluator (sdf::field) over the scene's SDF objects. The
// Embree reference marches its SDF user geometry with it, so both backends run the same
// march, normals and soft-shadow code.
#pragma once

#include "scene/sdf_tree.h"
#include "sdf/evaluate.h"
#include "shared/math/constants.h"
#include "shared/data/scene_data.h"
#include "shared/math/sdf_bezier.h"
#include "shared/data/sdf_hit.h"

namespace lantern::sdf {

using namespace lantern::shader;

struct Marcher {
    const SdfObject* objects = nullptr;
    uint32_t object_count = 0;
    uint32_t sdf_steps_taken = 0;

    float sdf_object_distance(uint object, vec3 p) const {
        return safe_distance(objects[object], p);
    }
    uint sdf_object_material(uint object, vec3 p) const {
        uint32_t m = 0;
        field(objects[object], p, &m);
        return m;
    }
    uint sdf_object_normals(uint object) const { return uint(objects[object].normals); }
    // As the generated sdf_scene_distance: each object clipped to its box.
    float sdf_scene_distance(vec3 p) const {
        float d = FLOAT_MAX;
        for (uint32_t i = 0; i < object_count; ++i)
            d = min(d, max(sdf_object_distance(i, p),
                           sdf_box_distance(p, objects[i].bounds_min, objects[i].bounds_max)));
        return d;
    }

#include "shared/integrators/sphere_trace.h"
};

} // namespace lantern::sdf
