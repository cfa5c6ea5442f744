// The G-buffer of the AO views: what the camera ray through each pixel's centre hits (the
// lens centre, so that the SSAO projection of shared/data/ao_data.h inverts it).
//
// Included INSIDE a kernel context AFTER shared/integrators/path_integrator.h (for shading_point and
// material_albedo); shared/data/ao_data.h included before the context. No include guard.

INLINE GpuGBufferTexel gbuffer_texel(uint x, uint y) {
    vec3 origin;
    vec3 dir;
    camera_ray(frame, vec2(float(x) + 0.5f, float(y) + 0.5f), vec2(0.5f), origin, dir);
    GpuGBufferTexel g;
    g.position_depth = vec4(0.0f);
    g.normal = vec4(0.0f, 0.0f, 0.0f, uintBitsToFloat(INVALID_ID));
    g.albedo = vec4(0.0f);
    float t;
    GpuPrimitive prim;
    float u;
    float v;
    if (!trace_surface(origin, dir, FLOAT_MAX, t, prim, u, v)) return g;
    SurfacePoint s = surface_point(prim, origin, dir, t, u, v);
    ShadingPoint sp = shading_point(prim, s);
    vec3 n = dot(sp.normal, dir) <= 0.0f ? sp.normal : -sp.normal;
    g.position_depth = vec4(sp.position, t);
    g.normal = vec4(n, uintBitsToFloat(prim_global_id(prim)));
    g.albedo = vec4(material_albedo(sp.material), 0.0f);
    return g;
}
