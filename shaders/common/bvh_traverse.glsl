// The traversal of the layout the kernel binds (BVH_LAYOUT, shared/bvh_node.h): provides
// trace_closest and trace_occluded over the scene bindings of kernels/scene_bindings.glsl.
// The scene's SDF functions (engine/sdf; the shipped file has none) come first: the
// traversals march SDF objects with shared/sphere_trace.h.
#include "shared/bvh_node.h"
#include "generated/sdf_scene.glsl"
#if SDF_OBJECT_COUNT > 0
#include "shared/sdf_hit.h"
#include "shared/sphere_trace.h"
#endif
#if BVH_LAYOUT == BVH_LAYOUT_BVH8Q
#include "common/bvh8q_traverse.glsl"
#else
#include "common/bvh2_traverse.glsl"
#endif
