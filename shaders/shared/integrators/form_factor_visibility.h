// Element-to-element form factors with visibility V(i, j) from rays, the estimators of the
// form-factor kernel and of the Embree reference:
//
//   contour:     F_ij ~ 1/N sum_k F(x_k -> j) V(x_k, y_k): the notes' kernel integrated over
//                j exactly (Lambert), over i by N stratified points x_k; one visibility ray
//                per point, to a stratified point y_k of the part of j above x's horizon. No
//                singularity for patches that touch, so neighbours along a room's edges
//                come out right.
//   monte_carlo: F_ij ~ A_j/N sum_k cos cos / (pi r^2) V(x_k, y_k): the notes' formula sampled
//                over both areas.
//
// Each entry F_ij is estimated from i's points (so a row sums to what i's hemisphere sees;
// reciprocity A_i F_ij = A_j F_ji holds to the estimates' accuracy, which the tests check).
//
// Included INSIDE a kernel context, which must provide: an array elements[] (GpuElement),
// and bool trace_occluded(vec3 o, vec3 d, float t_max). No include guard.

// Point k of N on element e, stratified over every power-of-two prefix (the pixel jitter's
// scrambled Sobol points, keyed by the element instead of a pixel).
INLINE vec3 element_sample(GpuElement e, uint element, uint k, uint seed) {
    SampleKey key;
    key.pixel = element;
    key.sample_index = k;
    key.seed = seed;
    key.pad = 0u;
    return triangle_point(vec3(e.p0), vec3(e.p1), vec3(e.p2), pixel_jitter(key));
}

// Whether the segment between two patch points is clear, each end lifted off its surface on
// the side it faces.
INLINE bool element_visible(vec3 x, vec3 nx, vec3 y, vec3 ny) {
    vec3 o = offset_origin(x, nx);
    vec3 target = offset_origin(y, ny);
    vec3 d = target - o;
    float dist = length(d);
    if (!(dist > 0.0f)) return true;
    return !trace_occluded(o, d / dist, dist * (1.0f - 1e-4f));
}

INLINE float form_factor_estimate(uint i, uint j, uint samples, uint method, uint seed) {
    if (i == j) return 0.0f;
    GpuElement ei = elements[i];
    GpuElement ej = elements[j];
    vec3 ni = vec3(ei.normal);
    vec3 nj = vec3(ej.normal);
    vec3 i0 = vec3(ei.p0);
    vec3 i1 = vec3(ei.p1);
    vec3 i2 = vec3(ei.p2);
    vec3 j0 = vec3(ej.p0);
    vec3 j1 = vec3(ej.p1);
    vec3 j2 = vec3(ej.p2);
    if (!triangle_in_front(i0, ni, j0, j1, j2) || !triangle_in_front(j0, nj, i0, i1, i2))
        return 0.0f;
    // The points on j are scrambled per pair so that rays from one x_k do not all aim alike.
    uint pair_seed = hash_combine(seed, i);
    float sum = 0.0f;
    for (uint k = 0u; k < samples; ++k) {
        vec3 x = element_sample(ei, i, k, seed);
        // Only points in front of j see its side (where i straddles j's plane).
        if (dot(nj, x - j0) <= 0.0f) continue;
        SampleKey key;
        key.pixel = j;
        key.sample_index = k;
        key.seed = pair_seed;
        key.pad = 0u;
        vec2 u = pixel_jitter(key);
        float f;
        vec3 y;
        if (method == FORM_FACTOR_MONTE_CARLO) {
            y = triangle_point(j0, j1, j2, u);
            f = form_factor_kernel(x, ni, y, nj) * ej.p0.w;
        } else {
            // Aim the visibility ray at the part of j above x's horizon, the part F counts.
            vec3 q0;
            vec3 q1;
            vec3 q2;
            vec3 q3;
            uint count = clip_triangle_above(x, ni, j0, j1, j2, q0, q1, q2, q3);
            f = form_factor_point_polygon(x, ni, q0, q1, q2, q3, count);
            y = polygon_point(q0, q1, q2, q3, count, u);
        }
        if (f > 0.0f && element_visible(x, ni, y, nj)) sum += f;
    }
    return sum / float(samples);
}

// What the form-factor kernel writes for row id i, column j in mode FF_*.
INLINE float form_factor_output(uint i, uint j, uint samples, uint method, uint seed, uint mode) {
    if (mode == FF_COLUMNS) return form_factor_estimate(j, i, samples, method, seed);
    return form_factor_estimate(i, j, samples, method, seed);
}
