// GPU BVH node formats, one per BvhLayout (engine/bvh/gpu_layout.h).
//
// bvh2: a binary node holding both children's boxes, so a visit tests two boxes with one
// 64-byte fetch and descends into the nearer child.
//
// bvh8q: an 8-wide node with child boxes quantised to 8 bits per plane against a
// power-of-two grid (in the spirit of Ylitie, Karras and Laine, "Efficient incoherent ray
// traversal on GPUs through compressed wide BVHs", HPG 2017): 80 bytes for eight boxes.
// Children are placed in slots by direction, so that visiting the slots in an order that
// depends only on the ray's octant is roughly near to far without sorting.
#ifndef LANTERN_SHARED_BVH_NODE_H
#define LANTERN_SHARED_BVH_NODE_H
#include "shared/math/constants.h"

// Layout tags, as in the C++ enum BvhLayout. BVH_DEFAULT_LAYOUT is the one SceneBuffers
// uploads by default and every scene kernel traverses through common/bvh_traverse.glsl;
// a kernel may pick another by defining BVH_LAYOUT before including the scene bindings.
#define BVH_LAYOUT_BVH2 0
#define BVH_LAYOUT_BVH8Q 1
#define BVH_DEFAULT_LAYOUT BVH_LAYOUT_BVH8Q
#ifndef BVH_LAYOUT
#define BVH_LAYOUT BVH_DEFAULT_LAYOUT
#endif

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

// 80 bytes. Child slot s (0..7) has the box origin + scale * [q_lo, q_hi] per axis, where
// scale = 2^(e - 127) (the bits of a float with exponent e) and q are its bytes below.
//   origin_exp.xyz: the grid origin; origin_exp.w: uint bits e.x | e.y << 8 | e.z << 16 |
//                   imask << 24, imask bit s set when slot s is an inner node.
//   index.x: first child node (the inner children are stored consecutively, in slot order);
//   index.y: first primitive of the node's leaves (stored consecutively, in slot order);
//   index.z, index.w: meta bytes of slots 0..3 and 4..7:
//       0: empty slot;
//       inner child: 0x20 | (24 + s);
//       leaf of n (1..3) primitives: unary n in the top three bits (0x20, 0x60 or 0xe0)
//       | offset of its first primitive from index.y (0..23).
//   So a slot's bits in a 32-bit hit mask are (meta >> 5) << (meta & 31): primitives in
//   bits 0..23, inner children in bits 24..31.
//   q_lo_x, q_lo_y, q_lo_z, q_hi_x, q_hi_y, q_hi_z: two words each (slots 0..3, 4..7), one
//   byte per slot, little end first.
struct GpuWideNode {
    vec4 origin_exp;
    uvec4 index;
    uvec4 q_lo_xy; // x, y: q_lo_x; z, w: q_lo_y
    uvec4 q_lo_z_hi_x; // x, y: q_lo_z; z, w: q_hi_x
    uvec4 q_hi_yz; // x, y: q_hi_y; z, w: q_hi_z
};
STATIC_ASSERT_SIZE(GpuWideNode, 80);

const uint WIDE_ARITY = 8u;
const uint WIDE_MAX_LEAF_PRIMS = 3u;
const uint WIDE_INNER_BIT = 24u; // hit-mask bit of slot 0 when inner

// Deep enough for any tree our builder makes (it caps the depth below this).
const uint BVH_STACK_SIZE = 64u;

SHARED_END
#endif
