// Instances of a mesh (Scene::instances): the affine maps between the world and an
// instanced mesh's own space, and an instance's triangle placed in the world for shading.
//
// An instance is a PRIM_INSTANCE primitive in the top level of a two-level BVH (layout in
// shared/data/scene_data.h). Its shading record, at its global id, holds the rows of the
// world-to-object matrix (3 x 4: the linear part in xyz, the translation in w) in n0_u0,
// n1_v0 and n2_u1, and in uv.x the index (uint bits) of a record with the rows of the
// object-to-world matrix. The traversals walk the mesh's BVH with the ray mapped into its
// space (the direction unnormalised, so that t is the same in both spaces); shading then
// sees the triangle in world space, its instance's global id + 1 in bits PRIM_INSTANCE_SHIFT..
// of p0.w, and maps the mesh's vertex normals by the transpose of world-to-object.
//
// Included INSIDE a kernel context, through shared/integrators/texture_eval.h (which
// includes it), so it may read shading[]. No include guard in C++.

INLINE vec3 affine_rows_point(GpuTriangleShading r, vec3 p) {
    return vec3(dot(vec3(r.n0_u0), p) + r.n0_u0.w, dot(vec3(r.n1_v0), p) + r.n1_v0.w,
                dot(vec3(r.n2_u1), p) + r.n2_u1.w);
}

INLINE vec3 affine_rows_vector(GpuTriangleShading r, vec3 d) {
    return vec3(dot(vec3(r.n0_u0), d), dot(vec3(r.n1_v0), d), dot(vec3(r.n2_u1), d));
}

// A world point or direction in the space of the mesh of instance `instance` (a global id).
INLINE vec3 instance_to_object(uint instance, vec3 p) {
    return affine_rows_point(shading[instance], p);
}
INLINE vec3 instance_vector_to_object(uint instance, vec3 d) {
    return affine_rows_vector(shading[instance], d);
}

// A normal of the mesh's space in the world (not normalised): the transpose of
// world-to-object applied to it.
INLINE vec3 instance_normal_to_world(uint instance, vec3 n) {
    GpuTriangleShading r = shading[instance];
    return n.x * vec3(r.n0_u0) + n.y * vec3(r.n1_v0) + n.z * vec3(r.n2_u1);
}

// The primitive `p` of instance `instance`'s mesh, placed in the world: its vertices mapped by
// object-to-world, the instance marked in p0.w.
INLINE GpuPrimitive instance_world_primitive(GpuPrimitive p, uint instance) {
    GpuTriangleShading o2w = shading[floatBitsToUint(shading[instance].uv.x)];
    uint bits = floatBitsToUint(p.p0.w) | ((instance + 1u) << PRIM_INSTANCE_SHIFT);
    GpuPrimitive w;
    w.p0 = vec4(affine_rows_point(o2w, vec3(p.p0)), uintBitsToFloat(bits));
    w.p1 = vec4(affine_rows_point(o2w, vec3(p.p1)), p.p1.w);
    w.p2 = vec4(affine_rows_point(o2w, vec3(p.p2)), p.p2.w);
    return w;
}
