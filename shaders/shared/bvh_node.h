// GPU BVH node formats. BVH2_CHILD_BOXES: a binary node holding both children's boxes, so
// a visit tests two boxes with one 64-byte fetch and descends into the nearer child.
#ifndef LANTERN_SHARED_BVH_NODE_H
#define LANTERN_SHARED_BVH_NODE_H
#include "shared/constants.h"

SHARED_BEGIN

// 64 bytes. For each child c in {left, right}: its box, an index and a count, all w's as
// uint bits. count == 0: the index is an inner node; count > 0: a leaf of `count`
// primitives starting at `index` in the primitive array. An empty child (only beside a
// root that is a leaf) has count 0 and index INVALID_ID.
struct GpuBvhNode {
    vec4 left_min;  // w: left index
    vec4 left_max;  // w: left count
    vec4 right_min; // w: right index
    vec4 right_max; // w: right count
};
STATIC_ASSERT_SIZE(GpuBvhNode, 64);

// Deep enough for any tree our builder makes (it caps the depth below this).
const uint BVH_STACK_SIZE = 64u;

SHARED_END
#endif
