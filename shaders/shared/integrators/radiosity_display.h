// Displaying a radiosity solution by primary rays: the notes' Gouraud shading (vertex
// radiances interpolated across each patch), or a final gather that uses the solution as a
// diffuse cache: the visible point's emission plus its albedo times the solution's radiance
// where one cosine-weighted gather ray lands (one bounce of path tracing into the cache, so
// shading detail smaller than a patch shows, at the price of noise).
//
// Included INSIDE a kernel context, which must provide FrameParams frame; the arrays
// materials[], element_shading[] (GpuElementShading) and vertex_radiance[] (vec4: rgb
// radiance of each shading vertex); trace_closest; and what shared/integrators/patch_lookup.h needs
// (included before). No include guard.

INLINE vec3 shading_vertex(uint v) { return vec3(vertex_radiance[v]); }

INLINE vec3 shading_midpoint(uint v, vec3 end0, vec3 end1) {
    return v == INVALID_ID ? 0.5f * (end0 + end1) : shading_vertex(v);
}

// Linear interpolation over the element's four sub-triangles (the same split as the patch
// tree's), through its corner and midpoint radiances; b = barycentrics in the element.
INLINE vec3 gouraud_radiance(uint element, vec3 b) {
    GpuElementShading s = element_shading[element];
    vec3 l0 = shading_vertex(s.corner0);
    vec3 l1 = shading_vertex(s.corner1);
    vec3 l2 = shading_vertex(s.corner2);
    vec3 m01 = shading_midpoint(s.mid01, l0, l1);
    vec3 m12 = shading_midpoint(s.mid12, l1, l2);
    vec3 m20 = shading_midpoint(s.mid20, l2, l0);
    if (b.x >= 0.5f) return (2.0f * b.x - 1.0f) * l0 + 2.0f * b.y * m01 + 2.0f * b.z * m20;
    if (b.y >= 0.5f) return 2.0f * b.x * m01 + (2.0f * b.y - 1.0f) * l1 + 2.0f * b.z * m12;
    if (b.z >= 0.5f) return 2.0f * b.x * m20 + 2.0f * b.y * m12 + (2.0f * b.z - 1.0f) * l2;
    return (1.0f - 2.0f * b.x) * m12 + (1.0f - 2.0f * b.y) * m20 + (1.0f - 2.0f * b.z) * m01;
}

// What the solution shows where a ray along `dir` hit: the element's Gouraud radiance, or
// the surface's emission where it is not an element.
INLINE vec3 solution_radiance(vec3 origin, vec3 dir, float t, uint prim_index, float u, float v) {
    vec3 b;
    uint e = element_at_hit(prim_index, u, v, dir, b);
    if (e != INVALID_ID) return gouraud_radiance(e, b);
    GpuPrimitive prim = traced_primitive(prim_index);
    SurfacePoint s = surface_point(prim, origin, dir, t, u, v);
    return emitted_radiance(materials[prim_material(prim)], s.normal, -dir);
}

INLINE vec3 radiosity_radiance(vec3 origin, vec3 dir, SampleKey key, uint mode) {
    float t;
    uint prim_index;
    float u;
    float v;
    if (!trace_closest(origin, dir, FLOAT_MAX, t, prim_index, u, v)) return vec3(frame.background);
    if (mode != DISPLAY_FINAL_GATHER) return solution_radiance(origin, dir, t, prim_index, u, v);
    GpuPrimitive prim = traced_primitive(prim_index);
    GpuMaterial material = materials[prim_material(prim)];
    SurfacePoint s = surface_point(prim, origin, dir, t, u, v);
    vec3 n = dot(s.normal, dir) < 0.0f ? s.normal : -s.normal;
    vec3 p = offset_origin(s.position, n);
    vec3 l = emitted_radiance(material, s.normal, -dir);
    // Cosine sampling makes the Lambertian weight f cos / pdf equal to the albedo.
    vec3 gather = normalize(to_world(sample_cosine_hemisphere(sample_2d(key, 0u, DIM_BSDF_U)), n));
    vec3 incoming = vec3(frame.background);
    if (trace_closest(p, gather, FLOAT_MAX, t, prim_index, u, v))
        incoming = solution_radiance(p, gather, t, prim_index, u, v);
    return l + vec3(material.base_color) * incoming;
}

// The exact sums (shared/math/exact_sum.h) of R, G and B over samples [sample_begin,
// sample_begin + sample_count) of pixel (x, y), jittered inside the pixel like the path
// tracer's.
INLINE void radiosity_pixel_sums(uint x, uint y, uint sample_begin, uint sample_count, uint mode,
                                 OUT(i64vec2) r, OUT(i64vec2) g, OUT(i64vec2) b) {
    r = i64vec2(0, 0);
    g = i64vec2(0, 0);
    b = i64vec2(0, 0);
    for (uint s = sample_begin; s < sample_begin + sample_count; ++s) {
        vec3 origin;
        vec3 dir;
        SampleKey key = pixel_sample_ray(frame, x, y, s, origin, dir);
        vec3 c = finite_or_black(radiosity_radiance(origin, dir, key, mode));
        exact_accumulate(r, c.x);
        exact_accumulate(g, c.y);
        exact_accumulate(b, c.z);
    }
}
