// NURBS surfaces (the notes' Appendix C): S(u, v) = Σ_i Σ_j N_i,p(u) N_j,q(v) w_ij P_ij /
// Σ_i Σ_j N_i,p(u) N_j,q(v) w_ij, with the B-spline basis N of the notes' Cox–de Boor
// recursion, N_i,1 = [t_i <= t < t_i+1] and N_i,k = (t - t_i) / (t_i+k-1 - t_i) N_i,k-1 +
// (t_i+k - t) / (t_i+k - t_i+1) N_i+1,k-1 (here in degrees, p = k - 1, with 0-based
// indices). The recursion is evaluated as its triangle: at a parameter inside span s
// (t_s <= t < t_s+1) only N_s-p..N_s are non-zero, and each degree's p + 1 values come
// from the previous degree's p, with 0/0 terms never formed.
//
// Included into a context (no include guard) that provides
//   float nurbs_knot(uint i)      the i-th knot of the knot array
//   vec4 nurbs_control(uint i)    control point i as (w x, w y, w z, w)
// and a NurbsShape (shared/geometry/nurbs_data.h) naming where its knots and points are:
// in GLSL kernels/nurbs_tessellate.comp (storage buffers), in C++ the struct in
// engine/geometry/nurbs_tessellation.cpp (vectors). Both then evaluate the same surface.

// The span s in [p, n - 1] whose knot interval holds t (t clamped to the domain
// [t_p, t_n]); at t = t_n, the last non-empty span, so that the domain's end is evaluated.
uint nurbs_span(uint n, uint p, uint knots, float t) {
    if (t >= nurbs_knot(knots + n)) {
        uint s = n - 1u;
        while (s > p && !(nurbs_knot(knots + s) < nurbs_knot(knots + s + 1u))) --s;
        return s;
    }
    if (t <= nurbs_knot(knots + p)) {
        uint s = p;
        while (s < n - 1u && !(nurbs_knot(knots + s) < nurbs_knot(knots + s + 1u))) ++s;
        return s;
    }
    uint lo = p;
    uint hi = n;
    while (hi - lo > 1u) { // knot[lo] <= t < knot[hi]
        uint mid = (lo + hi) / 2u;
        if (t < nurbs_knot(knots + mid))
            hi = mid;
        else
            lo = mid;
    }
    return lo;
}

// The p + 1 basis functions N_s-p..N_s of degree p at t (span s), and their derivatives.
void nurbs_basis(uint s, float t, uint p, uint knots, OUT_ARRAY(float) basis[NURBS_MAX_ORDER],
                 OUT_ARRAY(float) derivative[NURBS_MAX_ORDER]) {
    float left[NURBS_MAX_ORDER];
    float right[NURBS_MAX_ORDER];
    float lower[NURBS_MAX_ORDER]; // degree p - 1, for the derivative
    for (uint r = 0u; r < NURBS_MAX_ORDER; ++r) {
        basis[r] = 0.0f;
        derivative[r] = 0.0f;
        lower[r] = 0.0f;
        left[r] = 0.0f;
        right[r] = 0.0f;
    }
    basis[0] = 1.0f;
    for (uint j = 1u; j <= p; ++j) {
        if (j == p)
            for (uint r = 0u; r < p; ++r)
                lower[r] = basis[r];
        left[j] = t - nurbs_knot(knots + s + 1u - j);
        right[j] = nurbs_knot(knots + s + j) - t;
        float saved = 0.0f;
        for (uint r = 0u; r < j; ++r) {
            // N_(s-j+1+r),j-1 shared between its two degree-j neighbours.
            float denominator = right[r + 1u] + left[j - r];
            float share = denominator > 0.0f ? basis[r] / denominator : 0.0f;
            basis[r] = saved + right[r + 1u] * share;
            saved = left[j - r] * share;
        }
        basis[j] = saved;
    }
    // N'_i,p = p (N_i,p-1 / (t_i+p - t_i) - N_i+1,p-1 / (t_i+p+1 - t_i+1)), i = s - p + r;
    // the degree p - 1 values are N_s-p+1+r', r' = 0..p-1.
    if (p == 0u) return;
    for (uint r = 0u; r <= p; ++r) {
        uint i = s - p + r;
        float d = 0.0f;
        if (r >= 1u) {
            float span_a = nurbs_knot(knots + i + p) - nurbs_knot(knots + i);
            if (span_a > 0.0f) d += lower[r - 1u] / span_a;
        }
        if (r < p) {
            float span_b = nurbs_knot(knots + i + p + 1u) - nurbs_knot(knots + i + 1u);
            if (span_b > 0.0f) d -= lower[r] / span_b;
        }
        derivative[r] = float(p) * d;
    }
}

// S(u, v) and its partial derivatives (quotient rule over the homogeneous sums).
vec3 nurbs_point(NurbsShape shape, float u, float v, OUT(vec3) du, OUT(vec3) dv) {
    uint su = nurbs_span(shape.count_u, shape.degree_u, shape.knots_u, u);
    uint sv = nurbs_span(shape.count_v, shape.degree_v, shape.knots_v, v);
    float bu[NURBS_MAX_ORDER];
    float dbu[NURBS_MAX_ORDER];
    float bv[NURBS_MAX_ORDER];
    float dbv[NURBS_MAX_ORDER];
    nurbs_basis(su, u, shape.degree_u, shape.knots_u, bu, dbu);
    nurbs_basis(sv, v, shape.degree_v, shape.knots_v, bv, dbv);
    vec4 a = vec4(0.0f);
    vec4 au = vec4(0.0f);
    vec4 av = vec4(0.0f);
    for (uint j = 0u; j <= shape.degree_v; ++j) {
        uint row = shape.control + (sv - shape.degree_v + j) * shape.count_u;
        for (uint i = 0u; i <= shape.degree_u; ++i) {
            vec4 c = nurbs_control(row + su - shape.degree_u + i);
            a += (bu[i] * bv[j]) * c;
            au += (dbu[i] * bv[j]) * c;
            av += (bu[i] * dbv[j]) * c;
        }
    }
    vec3 s = vec3(a) / a.w;
    du = (vec3(au) - au.w * s) / a.w;
    dv = (vec3(av) - av.w * s) / a.w;
    return s;
}

// The unit normal dS/du × dS/dv at (u, v); where it vanishes (a pole: a row of control
// points collapsed to one) it is taken a little way towards the middle of the domain.
vec3 nurbs_normal(NurbsShape shape, float u, float v) {
    float u_mid = 0.5f * (nurbs_knot(shape.knots_u + shape.degree_u) +
                          nurbs_knot(shape.knots_u + shape.count_u));
    float v_mid = 0.5f * (nurbs_knot(shape.knots_v + shape.degree_v) +
                          nurbs_knot(shape.knots_v + shape.count_v));
    vec3 du;
    vec3 dv;
    for (uint attempt = 0u; attempt < 3u; ++attempt) {
        nurbs_point(shape, u, v, du, dv);
        vec3 n = cross(du, dv);
        float scale = dot(du, du) + dot(dv, dv);
        if (scale > 0.0f && dot(n, n) > 1e-12f * scale * scale) return normalize(n);
        float step = 1e-3f * float(attempt + 1u) * float(attempt + 1u);
        u = mix(u, u_mid, step);
        v = mix(v, v_mid, step);
    }
    return vec3(0.0f, 0.0f, 1.0f);
}

// A tessellation vertex: the surface point, its normal and its (u, v).
GpuTessVertex nurbs_vertex(NurbsShape shape, float u, float v) {
    vec3 du;
    vec3 dv;
    vec3 p = nurbs_point(shape, u, v, du, dv);
    GpuTessVertex out_vertex;
    out_vertex.position_u = vec4(p, u);
    out_vertex.normal_v = vec4(nurbs_normal(shape, u, v), v);
    return out_vertex;
}
