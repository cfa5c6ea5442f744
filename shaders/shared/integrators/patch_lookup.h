// Which element a ray hit: from the hit primitive and its barycentrics down the primitive's
// subdivision tree (GpuPatchNode) to the leaf patch, then the side the ray came from.
//
// Included INSIDE a kernel context, which must provide traced_primitive(i) (the GpuPrimitive
// that trace_closest's index i names), the arrays patch_roots[] (uint: the root node of each global
// primitive id, INVALID_ID if it has no patches) and patch_nodes[] (GpuPatchNode). No
// include guard.

// Descends from `node` to the leaf holding barycentric point b = (w0, w1, w2) of the node's
// triangle; b becomes the point's barycentrics in the leaf. The children of a node with
// corners (v0, v1, v2) and edge midpoints m01, m12, m20 are (v0, m01, m20), (m01, v1, m12),
// (m20, m12, v2) and (m12, m20, m01), all wound like the parent.
INLINE uint patch_leaf_at(uint node, INOUT(vec3) b) {
    for (uint depth = 0u; depth < 32u; ++depth) {
        uint child = patch_nodes[node].child;
        if (child == INVALID_ID) break;
        if (b.x >= 0.5f) {
            b = vec3(2.0f * b.x - 1.0f, 2.0f * b.y, 2.0f * b.z);
            node = child;
        } else if (b.y >= 0.5f) {
            b = vec3(2.0f * b.x, 2.0f * b.y - 1.0f, 2.0f * b.z);
            node = child + 1u;
        } else if (b.z >= 0.5f) {
            b = vec3(2.0f * b.x, 2.0f * b.y, 2.0f * b.z - 1.0f);
            node = child + 2u;
        } else {
            b = vec3(1.0f - 2.0f * b.x, 1.0f - 2.0f * b.y, 1.0f - 2.0f * b.z);
            node = child + 3u;
        }
    }
    return node;
}

// The element a ray travelling along `dir` sees at hit (prim_index, u, v), or INVALID_ID
// (a sphere, or a side that is not an element); b receives the barycentrics in its patch.
INLINE uint element_at_hit(uint prim_index, float u, float v, vec3 dir, OUT(vec3) b) {
    b = vec3(1.0f - u - v, u, v);
    GpuPrimitive prim = traced_primitive(prim_index);
    if (prim_kind(prim) != PRIM_TRIANGLE) return INVALID_ID;
    uint root = patch_roots[prim_global_id(prim)];
    if (root == INVALID_ID) return INVALID_ID;
    uint leaf = patch_leaf_at(root, b);
    vec3 n = cross(vec3(prim.p1) - vec3(prim.p0), vec3(prim.p2) - vec3(prim.p0));
    // A ray against the winding normal hits the front side.
    return dot(n, dir) < 0.0f ? patch_nodes[leaf].element_front : patch_nodes[leaf].element_back;
}
