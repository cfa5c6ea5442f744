// The traversal of the layout the kernel binds (BVH_LAYOUT, shared/data/bvh_node.h): provides
// trace_closest and trace_occluded over the scene bindings of kernels/scene_bindings.glsl.
// The scene's SDF functions (engine/sdf; the shipped file has none) come first: the
// traversals march SDF objects with shared/integrators/sphere_trace.h.
// The scene's features (shaders/generated/scene_features.glsl: none in the shipped file)
// decide what the traversal tests: with alpha-tested triangles, their alpha (texture_eval.h);
// with CSG shapes, their trees (shared/integrators/csg.h);
// with instances, the BVHs of their meshes below the scene's (shared/integrators/instance.h).
#include "shared/data/bvh_node.h"
#include "generated/sdf_scene.glsl"
#include "generated/scene_features.glsl"
#if SCENE_ALPHA_TESTED || SCENE_INSTANCED
#include "shared/integrators/texture_eval.h"
#endif
#if SDF_OBJECT_COUNT > 0 || SCENE_CSG
#include "shared/data/sdf_hit.h"
#endif
#if SDF_OBJECT_COUNT > 0
#include "shared/integrators/sphere_trace.h"
#endif
#if SCENE_CSG
#include "shared/geometry/implicit_field.h"
#include "shared/integrators/csg.h"
#endif
#if BVH_LAYOUT == BVH_LAYOUT_BVH8Q
#include "common/bvh8q_traverse.glsl"
#else
#include "common/bvh2_traverse.glsl"
#endif

#if SDF_OBJECT_COUNT > 0
// What the integrators' SDF features need besides the march (shared/integrators/path_integrator.h).
#define SDF_CONTEXT 1
// Shadow rays that only triangles and spheres stop (the SDF soft shadow handles the rest).
bool trace_occluded_surfaces(vec3 origin, vec3 dir, float t_max) {
    sdf_skip_objects = true;
    bool hit = trace_occluded(origin, dir, t_max);
    sdf_skip_objects = false;
    return hit;
}
void sdf_steps_reset() { sdf_steps_taken = 0u; }
uint sdf_steps_read() { return sdf_steps_taken; }
#endif
