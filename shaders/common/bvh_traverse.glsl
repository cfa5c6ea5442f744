// The traversal of the layout the kernel binds (BVH_LAYOUT, shared/bvh_node.h): provides
// trace_closest and trace_occluded over the scene bindings of kernels/scene_bindings.glsl.
#include "shared/bvh_node.h"
#if BVH_LAYOUT == BVH_LAYOUT_BVH8Q
#include "common/bvh8q_traverse.glsl"
#else
#include "common/bvh2_traverse.glsl"
#endif
