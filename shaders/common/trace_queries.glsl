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

// The closest hit as its primitive's index and instance (INVALID_ID: none), which
// hit_primitive turns into the primitive to shade (the wavefront keeps hits this way).
INLINE bool trace_hit(vec3 origin, vec3 dir, float t_max, OUT(float) t, OUT(uint) prim_index,
                      OUT(uint) instance, OUT(float) u, OUT(float) v) {
    return bvh_trace(origin, dir, t_max, false, t, prim_index, u, v, instance);
}

// A hit's primitive in world space: an instance's triangle placed by its instance
// (shared/integrators/instance.h), any other primitive as stored.
INLINE GpuPrimitive hit_primitive(uint prim_index, uint instance) {
    GpuPrimitive prim = traced_primitive(prim_index);
#if SCENE_INSTANCED
    if (instance != INVALID_ID) prim = instance_world_primitive(prim, instance);
#endif
    return prim;
}

// The closest hit's primitive in world space.
INLINE bool trace_surface(vec3 origin, vec3 dir, float t_max, OUT(float) t, OUT(GpuPrimitive) prim,
                          OUT(float) u, OUT(float) v) {
    uint prim_index;
    uint instance;
    if (!trace_hit(origin, dir, t_max, t, prim_index, instance, u, v)) return false;
    prim = hit_primitive(prim_index, instance);
    return true;
}
