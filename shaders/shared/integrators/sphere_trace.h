// Sphere tracing of SDF objects (the notes' ray marching: step by the distance, which no
// surface can be nearer than), with the pieces that go with it: gradient normals, the
// notes' soft shadows (and the improved penumbra estimate), the notes' SDF ambient
// occlusion, and a count of steps for the step-count view.
//
// Included INSIDE a context, which provides before the include:
//   float sdf_object_distance(uint object, vec3 p); // the object's field divided by its
//                                                   // Lipschitz factor: a safe step
//   uint sdf_object_material(uint object, vec3 p);  // material of the nearest node
//   uint sdf_object_normals(uint object);           // SDF_NORMALS_*
//   float sdf_scene_distance(vec3 p);               // min over every object
//   uint sdf_steps_taken;                            // a counter the march adds to
// GLSL gets them from the generated scene file (engine/sdf/codegen.cpp), C++ from
// sdf::Marcher (engine/sdf/marcher.h).
// Uses shared/data/sdf_hit.h and shared/data/scene_data.h. No include guard: each context includes it.

// A hit is |d| < max(SDF_EPS_REL · t, SDF_EPS_ABS · (1 + |origin|∞)): relative to the
// distance travelled (a pixel's footprint grows with it), with a floor set by float
// precision at the ray's coordinates.
const float SDF_EPS_REL = 1e-4f;
const float SDF_EPS_ABS = 1e-5f;
const uint SDF_MAX_STEPS = 256u;
const uint SDF_NORMALS_TETRAHEDRON = 0u;
const uint SDF_NORMALS_CENTRAL = 1u;

INLINE float sdf_epsilon(float t, float scale) {
    return max(SDF_EPS_REL * t, SDF_EPS_ABS * scale);
}

// The part of the ray inside the box [lo, hi], within [0, t_max].
INLINE bool sdf_box_interval(vec3 lo, vec3 hi, vec3 origin, vec3 dir, float t_max, OUT(float) t0,
                             OUT(float) t1) {
    vec3 inv =
        vec3(1.0f / (dir.x != 0.0f ? dir.x : 1e-30f), 1.0f / (dir.y != 0.0f ? dir.y : 1e-30f),
             1.0f / (dir.z != 0.0f ? dir.z : 1e-30f));
    vec3 a = (lo - origin) * inv;
    vec3 b = (hi - origin) * inv;
    vec3 tn = min(a, b);
    vec3 tf = max(a, b);
    t0 = max(max(tn.x, tn.y), max(tn.z, 0.0f));
    t1 = min(min(tf.x, tf.y), min(tf.z, t_max));
    return t0 <= t1;
}

// Marches object `object` along origin + t·dir over [t0, t1]. The march follows the field
// on the side of the surface it starts on (so refracted rays find their way out), and a
// ray that starts on the surface (a secondary ray, t0 = 0) first has to leave it before a
// hit counts. Gives up after SDF_MAX_STEPS (the notes' step limit: a miss).
INLINE bool sdf_march(uint object, vec3 origin, vec3 dir, float t0, float t1, OUT(float) t_hit) {
    float scale = 1.0f + max(max(abs(origin.x), abs(origin.y)), abs(origin.z));
    float t = t0;
    float d0 = sdf_object_distance(object, origin + t * dir);
    float side = d0 < 0.0f ? -1.0f : 1.0f;
    float f = side * d0;
    bool leaving = t0 <= 0.0f && f < sdf_epsilon(t, scale);
    t_hit = t1;
    // A ray from outside the box that enters it inside the solid meets the box's cut.
    if (t0 > 0.0f && d0 <= 0.0f) {
        t_hit = t0;
        return true;
    }
    for (uint step = 0u; step < SDF_MAX_STEPS; ++step) {
        sdf_steps_taken += 1u;
        float eps = sdf_epsilon(t, scale);
        if (leaving) {
            leaving = f < eps;
        } else if (f < eps) {
            t_hit = t;
            return true;
        }
        t += max(f, leaving ? eps : 0.0f);
        if (t > t1) return false;
        f = side * sdf_object_distance(object, origin + t * dir);
    }
    return false;
}

// The field's gradient, by central differences (six samples) or the tetrahedron trick
// (four samples at the corners k_i of a tetrahedron: Σ k_i f(p + h k_i) = 4h ∇f to first
// order, as Σ k_i k_iᵀ = 4I).
INLINE vec3 sdf_gradient(uint object, vec3 p, float h) {
    if (sdf_object_normals(object) == SDF_NORMALS_CENTRAL) {
        vec3 g = vec3(sdf_object_distance(object, p + vec3(h, 0.0f, 0.0f)) -
                          sdf_object_distance(object, p - vec3(h, 0.0f, 0.0f)),
                      sdf_object_distance(object, p + vec3(0.0f, h, 0.0f)) -
                          sdf_object_distance(object, p - vec3(0.0f, h, 0.0f)),
                      sdf_object_distance(object, p + vec3(0.0f, 0.0f, h)) -
                          sdf_object_distance(object, p - vec3(0.0f, 0.0f, h)));
        return g / (2.0f * h);
    }
    vec3 k0 = vec3(1.0f, -1.0f, -1.0f);
    vec3 k1 = vec3(-1.0f, -1.0f, 1.0f);
    vec3 k2 = vec3(-1.0f, 1.0f, -1.0f);
    vec3 k3 = vec3(1.0f, 1.0f, 1.0f);
    vec3 g = k0 * sdf_object_distance(object, p + h * k0) +
             k1 * sdf_object_distance(object, p + h * k1) +
             k2 * sdf_object_distance(object, p + h * k2) +
             k3 * sdf_object_distance(object, p + h * k3);
    return g / (4.0f * h);
}

// Unit outward normal: the normalised gradient.
INLINE vec3 sdf_normal(uint object, vec3 p, float h) {
    vec3 g = sdf_gradient(object, p, h);
    float len = length(g);
    return len > 0.0f ? g / len : vec3(0.0f, 1.0f, 0.0f);
}

// The traversal's test of a PRIM_SDF primitive (p0, p1: its box; p2.x: object index
// bits): march inside the box; on a hit, u and v carry the normal and the material
// (shared/data/sdf_hit.h).
INLINE bool sdf_intersect_primitive(GpuPrimitive prim, vec3 origin, vec3 dir, float t_max,
                                    OUT(float) t, OUT(float) u, OUT(float) v) {
    float t0;
    float t1;
    if (!sdf_box_interval(vec3(prim.p0), vec3(prim.p1), origin, dir, t_max, t0, t1)) return false;
    uint object = floatBitsToUint(prim.p2.x);
    float th;
    if (!sdf_march(object, origin, dir, t0, t1, th)) return false;
    if (!(th < t_max)) return false;
    vec3 p = origin + th * dir;
    float scale = 1.0f + max(max(abs(p.x), abs(p.y)), abs(p.z));
    float h = max(SDF_EPS_REL * th, 1e-4f * scale);
    vec3 g = sdf_gradient(object, p, h);
    float len = length(g);
    vec3 n = len > 0.0f ? g / len : vec3(0.0f, 1.0f, 0.0f);
    // The march stops up to its epsilon short of the surface: farther than a secondary
    // ray's origin offset (shared/math/surface.h), so a ray refracted from there would start
    // outside and hit the same surface again. One Newton step along the ray onto the zero
    // set fixes that, where the ray meets the surface at a cosine of 0.1 or more (grazing
    // hits keep the march's point).
    float slope = dot(g, dir);
    if (abs(slope) >= 0.1f * len) {
        float dt = -sdf_object_distance(object, p) / slope;
        if (dt > 0.0f && dt < 10.0f * h) {
            th += dt;
            p = origin + th * dir;
        }
    }
    if (!(th < t_max)) return false;
    t = th;
    u = sdf_encode_normal(n);
    v = float(sdf_object_material(object, p));
    return true;
}

// The notes' soft shadow towards a light at distance `dist` along wi: the smallest
// k · d / t met on the way (0 on a hit). `improved` uses the improved penumbra estimate:
// the nearest approach between two samples is triangulated from their two distances
// (spheres of radii d_prev and d around them), which removes the banding of the plain one.
// A march from a surface first leaves it, as in sdf_march.
INLINE float sdf_soft_shadow(vec3 origin, vec3 wi, float dist, float k, bool improved) {
    float scale = 1.0f + max(max(abs(origin.x), abs(origin.y)), abs(origin.z));
    float t = 0.0f;
    float result = 1.0f;
    float prev = FLOAT_MAX;
    bool leaving = true;
    for (uint step = 0u; step < SDF_MAX_STEPS; ++step) {
        if (!(t < dist) || result < 1e-3f) break;
        sdf_steps_taken += 1u;
        float d = abs(sdf_scene_distance(origin + t * wi));
        float eps = sdf_epsilon(t, scale);
        if (leaving) {
            leaving = d < eps;
        } else if (d < eps) {
            return 0.0f;
        } else if (t > 0.0f) {
            float estimate = k * d / t;
            // (Where the distance more than doubled in one step, as when leaving a surface,
            // the two spheres do not meet and the plain estimate stands.)
            float y = d * d / (2.0f * prev);
            if (improved && prev < FLOAT_MAX && y < d) {
                float h = sqrt(max(d * d - y * y, 0.0f));
                estimate = k * h / max(t - y, 1e-6f);
            }
            result = min(result, estimate);
        }
        if (!leaving) prev = d;
        t += max(d, eps);
    }
    return clamp(result, 0.0f, 1.0f);
}

// The notes' SDF ambient occlusion: march along the normal up to `reach`, keeping the
// smallest d / t (how much nearer the nearest surface is than it would be on open ground).
INLINE float sdf_ambient_occlusion(vec3 p, vec3 n, float reach) {
    float a = 1.0f;
    float t = 0.1f * reach;
    for (uint step = 0u; step < 32u; ++step) {
        if (t > reach) break;
        sdf_steps_taken += 1u;
        float d = abs(sdf_scene_distance(p + t * n));
        a = min(a, d / t);
        t += max(d, 0.1f * reach);
    }
    return clamp(a, 0.0f, 1.0f);
}
