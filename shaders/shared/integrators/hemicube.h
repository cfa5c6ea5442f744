// The notes' hemicube, rendered by ray casting: the element seen through pixel `pixel` of a
// hemicube at the centre of element `shooter`, or INVALID_ID (nothing, or a side that is
// not an element). Adding each pixel's delta form factor (shared/math/form_factor.h) to the
// element it sees gives the row F(shooter -> j), as the item buffer of a rasterised
// hemicube would; the sums are made on the host.
//
// Included INSIDE a kernel context, which must provide elements[] (GpuElement),
// bool trace_closest(vec3 o, vec3 d, float t_max, OUT(float) t, OUT(uint) prim_index,
// OUT(float) u, OUT(float) v), and what shared/integrators/patch_lookup.h needs (included before).
// No include guard.

INLINE uint hemicube_pixel_element(uint shooter, uint pixel, uint resolution) {
    GpuElement e = elements[shooter];
    vec3 n = vec3(e.normal);
    vec3 centre = (vec3(e.p0) + vec3(e.p1) + vec3(e.p2)) / 3.0f;
    vec3 local;
    float delta_ff;
    hemicube_pixel(pixel, resolution, local, delta_ff);
    vec3 dir = normalize(to_world(local, n));
    float t;
    uint prim_index;
    float u;
    float v;
    if (!trace_closest(offset_origin(centre, n), dir, FLOAT_MAX, t, prim_index, u, v))
        return INVALID_ID;
    vec3 b;
    return element_at_hit(prim_index, u, v, dir, b);
}
