// The ray queries the integrators call, over the layout's bvh_trace (included at the end of
// common/bvh2_traverse.glsl and common/bvh8q_traverse.glsl): trace_closest and trace_occluded,
// and trace_surface, the closest hit as the primitive to shade.

INLINE bool trace_closest(vec3 origin, vec3 dir, float t_max, OUT(float) t, OUT(uint) prim_index,
                          OUT(float) u, OUT(float) v) {
    uint instance;
    return bvh_trace(origin, dir, t_max, false, t, prim_index, u, v, instance);
}

INLINE bool trace_occluded(vec3 origin, vec3 dir, float t_max) {
    float t;
    uint prim_index;
    float u;
    float v;
    uint instance;
    return bvh_trace(origin, dir, t_max, true, t, prim_index, u, v, instance);
}

// The closest hit's primitive in world space: an instance's triangle placed by its instance
// (shared/integrators/instance.h), any other primitive as stored.
INLINE bool trace_surface(vec3 origin, vec3 dir, float t_max, OUT(float) t, OUT(GpuPrimitive) prim,
                          OUT(float) u, OUT(float) v) {
    uint prim_index;
    uint instance;
    if (!bvh_trace(origin, dir, t_max, false, t, prim_index, u, v, instance)) return false;
    prim = primitives[prim_index];
#if SCENE_INSTANCED
    if (instance != INVALID_ID) prim = instance_world_primitive(prim, instance);
#endif
    return true;
}
