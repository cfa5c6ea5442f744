// The integrators, written once: path tracing with next-event estimation and BSDF sampling
// combined by multiple importance sampling (power heuristic), Russian roulette and a
// maximum depth; and the notes' Whitted ray tracer (hard shadows from lights, mirror
// reflection and refraction, an ambient term). Both also record the first hit's albedo,
// shading normal and depth (AOVs).
//
// Included INSIDE a kernel context, which must provide before the include:
//   FrameParams frame; arrays materials[], emitters[], point_lights[],
//   textures[], texels[], shading[], env_cdf[];
//   bool trace_surface(vec3 o, vec3 d, float t_max, OUT(float) t, OUT(GpuPrimitive) prim,
//                      OUT(float) u, OUT(float) v) (the closest hit's primitive in world
//                      space: common/trace_queries.glsl);
//   bool trace_occluded(vec3 o, vec3 d, float t_max);
//   and, before this file, shared/integrators/texture_eval.h and shared/integrators/environment.h (also
//   context-included).
// In GLSL the context is the kernel file; in C++ it is a struct (engine/cpu), so these
// become member functions reading member arrays. No include guard: each context includes it.
// A context with SDF objects defines SDF_CONTEXT and provides shared/integrators/sphere_trace.h's
// functions, trace_occluded_surfaces (a shadow ray that SDF objects let through),
// sdf_steps_reset and sdf_steps_read (the steps the marches took since the reset): then the
// Whitted integrator has the notes' soft shadows and SDF ambient occlusion, the camera
// ray's step count is an AOV, and INTEGRATOR_SDF_STEPS is the step-count view.

#include "shared/integrators/ao.h" // the Whitted ambient's occlusion (context-included too)

// ---- surfaces ----

struct ShadingPoint {
    vec3 position;
    vec3 geo_normal; // unit, the primitive's front side
    vec3 normal;     // shading normal (interpolated, normal-mapped), on the front side
    GpuMaterial material; // textures applied
};

// The shading point of a hit that a ray along `dir` made with a ray cone `cone_width` wide
// there (world units; 0: textures unfiltered).
INLINE ShadingPoint shading_point_filtered(GpuPrimitive prim, SurfacePoint s, vec3 dir,
                                           float cone_width) {
    uint id = prim_global_id(prim);
    vec3 ns;
    TexCoords uvs;
    vec4 color;
    surface_attributes(prim, id, s.position, s.normal, s.bary.x, s.bary.y, ns, uvs.uvs, color);
    uvs.footprint = texcoord_footprint(prim, id, s.position, s.normal, dir, cone_width);
    // An SDF hit names its node's material in v (shared/data/sdf_hit.h).
    uint material = prim_hit_carries_surface(prim) ? uint(s.bary.y) : prim_material(prim);
    GpuMaterial raw = materials[material];
    ShadingPoint sp;
    sp.position = s.position;
    sp.geo_normal = s.normal;
    sp.material = resolve_material(raw, uvs, color, s.position);
#if LANTERN_LAYERED_MATERIALS
    // The base's normal map, then (with a coat) the coat's over the interpolated normal: one
    // call site in a loop, as resolve_material's layer textures.
    uint maps = sp.material.coat.x > 0.0f ? 2u : 1u;
#else
    uint maps = 1u;
#endif
    vec3 interpolated = ns;
    for (uint k = 0u; k < maps; ++k) {
        uint map = floatBitsToUint(raw.textures.z);
        float scale = raw.params2.w;
#if LANTERN_LAYERED_MATERIALS
        if (k == 1u) {
            map = coat_normal_texture(raw);
            scale = raw.coat.z;
        }
#endif
        vec3 mapped = apply_normal_texture(map, scale, interpolated, prim, id, uvs, s.position);
        if (dot(mapped, s.normal) < 0.0f) mapped = -mapped;
        if (k == 0u) sp.normal = mapped;
#if LANTERN_LAYERED_MATERIALS
        else sp.material.coat_normal = vec4(mapped.x, mapped.y, mapped.z, 1.0f);
#endif
    }
    return sp;
}

INLINE ShadingPoint shading_point(GpuPrimitive prim, SurfacePoint s) {
    return shading_point_filtered(prim, s, vec3(0.0f, 0.0f, 1.0f), 0.0f);
}

// Origin for a ray leaving p towards w: offset to the geometric side w goes to.
INLINE vec3 spawn_origin(ShadingPoint sp, vec3 w) {
    return offset_origin(sp.position, dot(sp.geo_normal, w) >= 0.0f ? sp.geo_normal : -sp.geo_normal);
}

// ---- lights ----

// Radiance (or irradiance for a directional light) arriving at p from punctual light l;
// wi is the unit direction towards it, dist its distance (FLOAT_MAX for directional).
INLINE vec3 punctual_incident(GpuPointLight l, vec3 p, OUT(vec3) wi, OUT(float) dist) {
    uint type = floatBitsToUint(l.position.w);
    if (type == LIGHT_DIRECTIONAL) {
        wi = -vec3(l.direction);
        dist = FLOAT_MAX;
        return vec3(l.intensity);
    }
    vec3 to_light = vec3(l.position) - p;
    float d2 = dot(to_light, to_light);
    dist = sqrt(d2);
    wi = to_light / dist;
    vec3 li = vec3(l.intensity) / d2;
    if (type == LIGHT_SPOT) {
        float c = dot(-wi, vec3(l.direction)); // the notes' L·S
        if (l.direction.w > -1.0f && c < l.direction.w) return vec3(0.0f);
        if (l.intensity.w > 0.0f) li *= pow(max(c, 0.0f), l.intensity.w);
    }
    return li;
}

// Visibility of a punctual light at distance dist along wi from o: a hard shadow, or, for
// the Whitted integrator with soft shadows on, the notes' soft shadow of the SDF objects
// (shared/integrators/sphere_trace.h) times the hard shadow of everything else.
INLINE float punctual_visibility(vec3 o, vec3 wi, float dist) {
#ifdef SDF_CONTEXT
    if (frame.integrator == INTEGRATOR_WHITTED && frame.sdf.x > 0.0f) {
        if (trace_occluded_surfaces(o, wi, dist)) return 0.0f;
        return sdf_soft_shadow(o, wi, dist, frame.sdf.x, frame.sdf.y > 0.5f);
    }
#endif
    return trace_occluded(o, wi, dist) ? 0.0f : 1.0f;
}

// Probability that next-event estimation picks the environment map (else the emitters).
INLINE float environment_selection_probability() {
    if (!environment_has_map()) return 0.0f;
    return frame.emitter_count > 0u ? 0.5f : 1.0f;
}

// Solid-angle density with which next-event estimation would have chosen the point of
// emitter `prim` seen from a point at distance dist with cosine cos_y at the light.
INLINE float emitter_solid_angle_pdf(GpuPrimitive prim, float dist, float cos_y) {
    if (frame.lights.x <= 0.0f || cos_y <= 0.0f) return 0.0f;
    float area = primitive_area(prim);
    if (!(area > 0.0f)) return 0.0f; // not an emitter (SDF objects)
    float pick = area * luminance(vec3(materials[prim_material(prim)].emission)) / frame.lights.x;
    return (1.0f - environment_selection_probability()) * pick * dist * dist / (cos_y * area);
}

INLINE uint pick_emitter(float u) {
    uint lo = 0u;
    uint hi = frame.emitter_count - 1u;
    while (lo < hi) {
        uint mid = (lo + hi) / 2u;
        if (u < emitters[mid].info.z)
            hi = mid;
        else
            lo = mid + 1u;
    }
    return lo;
}

// The first surface along a ray and its shading point; false on a miss.
INLINE bool trace_shaded(vec3 origin, vec3 dir, OUT(SurfacePoint) s, OUT(ShadingPoint) sp) {
    float t;
    GpuPrimitive prim;
    float u;
    float v;
    if (!trace_surface(origin, dir, FLOAT_MAX, t, prim, u, v)) return false;
    s = surface_point(prim, origin, dir, t, u, v);
    sp = shading_point(prim, s);
    return true;
}

INLINE bool is_black(vec3 c) { return !(c.x > 0.0f || c.y > 0.0f || c.z > 0.0f); }

// Shadow rays. A context that defines PATH_DEFERRED_SHADOWS (the wavefront's shading
// kernels) traces none: it provides
//   void defer_shadows_begin(vec3 throughput);  (a vertex's rays follow, with its throughput)
//   void defer_shadow(vec3 o, vec3 wi, float t_max, vec3 contribution);
// and a later stage adds throughput * (the sum, in the order given, of the contributions of
// the rays that nothing blocks) to the path's radiance: the same operations as here.
#ifdef PATH_DEFERRED_SHADOWS
INLINE bool shadow_deferred(vec3 o, vec3 wi, float t_max, vec3 contribution) {
    defer_shadow(o, wi, t_max, contribution);
    return true;
}
#else
INLINE bool shadow_deferred(vec3 o, vec3 wi, float t_max, vec3 contribution) { return false; }
#endif

// One light sample for a non-delta surface: an emitter point or an environment direction,
// weighted by MIS against BSDF sampling when `mis` (the path tracer, whose BSDF-sampled
// rays also find the lights), else by 1 (the photon mapper's gather, where only this
// sample finds them); plus every punctual light (delta: no MIS). Each contribution is
// formed before its shadow ray is tested (or deferred: shadow_deferred).
INLINE vec3 direct_light_sample(ShadingPoint sp, vec3 wo, SampleKey key, uint bounce, bool mis) {
    vec3 result = vec3(0.0f);
    for (uint i = 0u; SCENE_PUNCTUAL_LIGHTS != 0 && i < frame.point_light_count; ++i) {
        vec3 wi;
        float dist;
        vec3 li = punctual_incident(point_lights[i], sp.position, wi, dist);
        if (is_black(li)) continue;
        vec3 f = bsdf_eval(sp.material, sp.normal, wo, wi);
        if (is_black(f)) continue;
        vec3 o = spawn_origin(sp, wi);
        float t_max = dist < FLOAT_MAX ? dist * (1.0f - 1e-4f) : FLOAT_MAX;
        // (Deferred, the visibility is 0 or 1: f * li * 1 is f * li.)
        if (shadow_deferred(o, wi, t_max, f * li)) continue;
        float visible = punctual_visibility(o, wi, t_max);
        if (!(visible > 0.0f)) continue;
        result += f * li * visible;
    }
    float p_env = environment_selection_probability();
    if (frame.emitter_count == 0u && p_env == 0.0f) return result;
    vec2 u = sample_2d(key, bounce, DIM_LIGHT_U);
    if (sample_1d(key, bounce, DIM_LIGHT_KIND) < p_env) {
        vec3 wi;
        float pdf;
        if (!sample_environment(u, wi, pdf)) return result;
        vec3 f = bsdf_eval(sp.material, sp.normal, wo, wi);
        if (is_black(f)) return result;
        float light_pdf = p_env * pdf;
        float w = mis ? power_heuristic(light_pdf, bsdf_pdf(sp.material, sp.normal, wo, wi)) : 1.0f;
        vec3 contribution = f * environment_radiance(wi) * (w / light_pdf);
        vec3 o = spawn_origin(sp, wi);
        if (shadow_deferred(o, wi, FLOAT_MAX, contribution) || trace_occluded(o, wi, FLOAT_MAX))
            return result;
        return result + contribution;
    }
    GpuEmitter emitter = emitters[pick_emitter(sample_1d(key, bounce, DIM_LIGHT_PICK))];
    SurfacePoint y = sample_primitive(emitter.prim, u);
    vec3 to_light = y.position - sp.position;
    float dist2 = dot(to_light, to_light);
    if (!(dist2 > 0.0f)) return result;
    float dist = sqrt(dist2);
    vec3 wi = to_light / dist;
    ShadingPoint light = shading_point(emitter.prim, y);
    vec3 le = emitted_radiance(light.material, y.normal, -wi);
    if (is_black(le)) return result;
    vec3 f = bsdf_eval(sp.material, sp.normal, wo, wi);
    if (is_black(f)) return result;
    float light_pdf = emitter_solid_angle_pdf(emitter.prim, dist, abs(dot(y.normal, wi)));
    if (!(light_pdf > 0.0f)) return result;
    float w = mis ? power_heuristic(light_pdf, bsdf_pdf(sp.material, sp.normal, wo, wi)) : 1.0f;
    vec3 contribution = f * le * (w / light_pdf);
    vec3 o = spawn_origin(sp, wi);
    float t_max = length(y.position - o) * (1.0f - 1e-4f);
    if (shadow_deferred(o, wi, t_max, contribution) || trace_occluded(o, wi, t_max)) return result;
    return result + contribution;
}

INLINE vec3 direct_light(ShadingPoint sp, vec3 wo, SampleKey key, uint bounce) {
    return direct_light_sample(sp, wo, key, bounce, true);
}

// Direction towards the first light, for the Gooch model's lighting term.
INLINE vec3 gooch_light_direction(vec3 p, vec3 fallback) {
    if (SCENE_PUNCTUAL_LIGHTS != 0 && frame.point_light_count > 0u) {
        vec3 wi;
        float dist;
        punctual_incident(point_lights[0], p, wi, dist);
        return wi;
    }
    if (frame.emitter_count > 0u) {
        vec3 c = (vec3(emitters[0].prim.p0) + vec3(emitters[0].prim.p1) + vec3(emitters[0].prim.p2)) / 3.0f;
        if (prim_kind(emitters[0].prim) == PRIM_SPHERE) c = vec3(emitters[0].prim.p0);
        return normalize(c - p);
    }
    return fallback;
}

// ---- AOVs of the first hit ----

struct FirstHit {
    vec3 albedo;
    vec3 normal;
    float depth; // distance along the camera ray; 0 on a miss
    float steps; // sphere-tracing steps of the camera ray (SDF_CONTEXT; else 0)
};

INLINE void clear_aov(OUT(FirstHit) a) {
    a.albedo = vec3(0.0f);
    a.normal = vec3(0.0f);
    a.depth = 0.0f;
    a.steps = 0.0f;
}

// A ray's closest hit; for the camera ray (`camera`), its sphere-tracing steps go into
// the AOV. One call site of the traversal per integrator loop: a second copy of it, inlined,
// slows the triangle-only kernel on lavapipe.
INLINE bool trace_counted(bool camera, vec3 origin, vec3 dir, OUT(float) t,
                          OUT(GpuPrimitive) prim, OUT(float) u, OUT(float) v,
                          INOUT(FirstHit) aov) {
#ifdef SDF_CONTEXT
    if (camera) sdf_steps_reset();
#endif
    bool hit = trace_surface(origin, dir, FLOAT_MAX, t, prim, u, v);
#ifdef SDF_CONTEXT
    if (camera) aov.steps = float(sdf_steps_read());
#endif
    return hit;
}

// The ambient term's occlusion: the notes' SDF march along the normal when the scene asks
// for it (it sees the SDF objects only), else the ray-traced estimate of shared/integrators/ao.h.
INLINE float ambient_visibility(ShadingPoint sp, vec3 wo, SampleKey key, uint depth) {
#ifdef SDF_CONTEXT
    if (frame.sdf.z > 0.0f) {
        vec3 n = dot(sp.normal, wo) >= 0.0f ? sp.normal : -sp.normal;
        return sdf_ambient_occlusion(offset_origin(sp.position, n), n, frame.sdf.z);
    }
#endif
    return ambient_occlusion_at(sp.position, sp.geo_normal, sp.normal, wo, key, depth);
}

// ---- ray cones (texture filtering) ----

// The angle a camera ray's cone spreads by: one pixel of the viewing plane (half-height 1
// at camera_position.w) seen from the eye. Cones start at width 0 (a pinhole; the lens of
// depth of field blurs more than a pixel's footprint anyway).
INLINE float pixel_spread_angle() {
    return 2.0f / (frame.camera_position.w * float(frame.height));
}

// ---- path tracing ----

// A path between its vertices: what path_radiance carries from one bounce to the next, and
// what the wavefront kernels (kernels/wavefront_*.comp) keep in device memory between their
// stages. path_radiance is path_begin, then per bounce one closest-hit query followed by
// path_missed (the path ends) or path_hit; the wavefront runs the same three functions, the
// query in its own kernel, so both give the same paths.
struct PathState {
    vec3 radiance;
    vec3 throughput;
    float prev_pdf;
    bool prev_delta;
    // The ray cone that filters textures: on the camera ray and after specular bounces
    // (which keep its spread: flat mirrors); a rough or diffuse bounce integrates over
    // its lobe anyway, and turns the filtering off (spread < 0).
    float cone_width;
    float cone_spread;
    // The attenuation coefficient of the medium the ray travels through: a glass object's
    // volume (KHR_materials_volume) after the path refracted into it, else none (nested
    // objects are not tracked: leaving one leaves every medium).
    vec3 sigma;
};

INLINE void path_begin(OUT(PathState) st) {
    st.radiance = vec3(0.0f);
    st.throughput = vec3(1.0f);
    st.prev_pdf = 0.0f;
    st.prev_delta = true;
    st.cone_width = 0.0f;
    st.cone_spread = pixel_spread_angle();
    st.sigma = vec3(0.0f);
}

INLINE bool path_in_medium(PathState st) {
    return st.sigma.x > 0.0f || st.sigma.y > 0.0f || st.sigma.z > 0.0f;
}

// The ray along dir found nothing: the environment's light, and the path ends. A ray that
// leaves a medium it never exits (an open mesh) travels through it for ever: nothing.
INLINE void path_missed(INOUT(PathState) st, vec3 dir) {
    if (path_in_medium(st)) return;
    float w = 1.0f;
    if (!st.prev_delta && environment_has_map())
        w = power_heuristic(st.prev_pdf, environment_selection_probability() * environment_pdf(dir));
    st.radiance += st.throughput * environment_radiance(dir) * w;
}

// Vertex `bounce`, where the ray (origin, dir) hit prim at t (barycentrics u, v): its
// emission, next-event estimation and the BSDF-sampled continuation. False when the path
// ends there; else origin and dir are the next ray. Vertex `bounce` scatters for bounce <
// max_depth. The ray leaving the last one is still traced, for the emission it finds:
// next-event estimation there is weighted by MIS against exactly that BSDF-sampled ray, and
// a uniform background is reached by it alone, so stopping before it lost light at the
// depth limit (a fifth of a glossy highlight's direct light at max_depth 1; found against
// Mitsuba 3, tests/reference/).
INLINE bool path_hit(INOUT(PathState) st, uint bounce, float t, GpuPrimitive prim, float u,
                     float v, INOUT(vec3) origin, INOUT(vec3) dir, SampleKey key,
                     INOUT(FirstHit) aov) {
    // Beer-Lambert along the segment.
    if (path_in_medium(st)) st.throughput *= exp(-st.sigma * t);
    SurfacePoint s = surface_point(prim, origin, dir, t, u, v);
    float width = st.cone_spread >= 0.0f ? st.cone_width + st.cone_spread * t : 0.0f;
    ShadingPoint sp = shading_point_filtered(prim, s, dir, width);
    vec3 wo = -dir;
    if (bounce == 0u) {
        aov.albedo = material_albedo(sp.material);
        aov.normal = dot(sp.normal, wo) >= 0.0f ? sp.normal : -sp.normal;
        aov.depth = t;
    }
    vec3 le = emitted_radiance(sp.material, s.normal, wo);
    if (!is_black(le)) {
        float w = 1.0f;
        if (!st.prev_delta)
            w = power_heuristic(st.prev_pdf, emitter_solid_angle_pdf(prim, t, abs(dot(s.normal, dir))));
        st.radiance += st.throughput * le * w;
    }
    if (bounce == frame.max_depth) return false;
    uint type = material_type(sp.material);
    if (material_is(type, MATERIAL_GOOCH)) {
        st.radiance += st.throughput * gooch_shade(sp.material, sp.normal, wo,
                                                   gooch_light_direction(sp.position, wo));
        return false;
    }
    if (!material_is_delta(sp.material)) {
#ifdef PATH_DEFERRED_SHADOWS
        defer_shadows_begin(st.throughput);
        direct_light(sp, wo, key, bounce); // (zero: every contribution waits for its ray)
#else
        st.radiance += st.throughput * direct_light(sp, wo, key, bounce);
#endif
    }

    BsdfSample bs;
    vec3 ub = vec3(sample_2d(key, bounce, DIM_BSDF_U), sample_1d(key, bounce, DIM_BSDF_PICK));
    if (!bsdf_sample(sp.material, sp.normal, wo, ub, bs)) return false;
    st.throughput *= bs.weight;
    st.prev_pdf = bs.pdf;
    st.prev_delta = (bs.flags & BSDF_DELTA) != 0u;
    st.cone_width = width;
    if (!st.prev_delta) st.cone_spread = -1.0f;
    if ((bs.flags & BSDF_TRANSMISSION) != 0u && material_is(material_type(sp.material), MATERIAL_GLASS))
        st.sigma = dot(bs.wi, sp.geo_normal) < 0.0f ? vec3(sp.material.volume) : vec3(0.0f);
    origin = spawn_origin(sp, bs.wi);
    dir = bs.wi;
    if (bounce >= 3u) {
        float q = min(max(st.throughput.x, max(st.throughput.y, st.throughput.z)), 0.95f);
        if (sample_1d(key, bounce, DIM_ROULETTE) >= q) return false;
        st.throughput /= q;
    }
    return true;
}

// The material type a hit is shaded as (the wavefront bins hits by it): an SDF hit names
// its node's material in v (shared/data/sdf_hit.h).
INLINE uint hit_material_type(GpuPrimitive prim, float v) {
    uint material = prim_hit_carries_surface(prim) ? uint(v) : prim_material(prim);
    return material_type(materials[material]);
}

INLINE vec3 path_radiance(vec3 origin, vec3 dir, SampleKey key, OUT(FirstHit) aov) {
    clear_aov(aov);
    PathState st;
    path_begin(st);
    for (uint bounce = 0u; bounce <= frame.max_depth; ++bounce) {
        float t;
        GpuPrimitive prim;
        float u;
        float v;
        if (!trace_counted(bounce == 0u, origin, dir, t, prim, u, v, aov)) {
            path_missed(st, dir);
            break;
        }
        if (!path_hit(st, bounce, t, prim, u, v, origin, dir, key, aov)) break;
    }
    return st.radiance;
}

// ---- Whitted ray tracing ----
//
// The ray tree of a sample, depth first: a stack of rays, each with the weight it carries to
// the pixel. whitted_radiance pops a ray, traces it, and adds whitted_missed or whitted_hit,
// which may push the reflected and refracted rays; the wavefront's Whitted stages
// (kernels/wavefront_whitted_*.comp) keep the stack in device memory and run the same
// functions in the same order.

struct WhittedRay {
    vec3 origin;
    vec3 dir;
    vec3 weight;
    uint depth;
    float cone_width; // of its texture-filtering ray cone at the origin (spread: a pixel's)
    vec3 sigma;       // attenuation coefficient of the medium it travels through
};

// The stack's entries that a sample can fill: rays of depth max_depth or more are never
// pushed, and at most the deepest level holds two, so max_depth entries, at most
// WHITTED_STACK (beyond which both forms drop the rays that do not fit).
INLINE uint whitted_stack_entries() {
    return min(WHITTED_STACK, max(frame.max_depth, 1u));
}

INLINE WhittedRay whitted_camera_ray(vec3 origin, vec3 dir) {
    WhittedRay r;
    r.origin = origin;
    r.dir = dir;
    r.weight = vec3(1.0f);
    r.depth = 0u;
    r.cone_width = 0.0f;
    r.sigma = vec3(0.0f);
    return r;
}

INLINE bool whitted_in_medium(WhittedRay r) {
    return r.sigma.x > 0.0f || r.sigma.y > 0.0f || r.sigma.z > 0.0f;
}

// A ray that hit nothing: the environment's light, unless it travels inside a medium.
INLINE void whitted_missed(INOUT(vec3) radiance, WhittedRay r) {
    if (!whitted_in_medium(r)) radiance += r.weight * environment_radiance(r.dir);
}

const uint WHITTED_PUSH_REFRACTED = 1u;
const uint WHITTED_PUSH_REFLECTED = 2u;

// Ray r's hit at (t, prim, u, v): its emission and local shading (every light with hard
// shadows, one sample of each area light, and the ambient term) added to the radiance. A
// mirror or smooth glass returns the rays to push, WHITTED_PUSH_* in the order they are
// pushed (refracted first, so the reflection is traced first). `first`: the camera ray's
// hit, whose AOVs it sets.
INLINE uint whitted_hit(INOUT(vec3) radiance, WhittedRay r, bool first, float t,
                        GpuPrimitive prim, float u, float v, SampleKey key, INOUT(FirstHit) aov,
                        OUT(WhittedRay) refracted, OUT(WhittedRay) reflected) {
    if (whitted_in_medium(r)) r.weight *= exp(-r.sigma * t);
    SurfacePoint s = surface_point(prim, r.origin, r.dir, t, u, v);
    float width = r.cone_width + pixel_spread_angle() * t;
    ShadingPoint sp = shading_point_filtered(prim, s, r.dir, width);
    vec3 wo = -r.dir;
    if (first) {
        aov.albedo = material_albedo(sp.material);
        aov.normal = dot(sp.normal, wo) >= 0.0f ? sp.normal : -sp.normal;
        aov.depth = t;
    }
    radiance += r.weight * emitted_radiance(sp.material, s.normal, wo);
    uint type = material_type(sp.material);
    if (material_is(type, MATERIAL_GOOCH)) {
        radiance += r.weight * gooch_shade(sp.material, sp.normal, wo,
                                           gooch_light_direction(sp.position, wo));
        return 0u;
    }
    if (material_is(type, MATERIAL_MIRROR) || (material_is(type, MATERIAL_GLASS) && sp.material.params.x < SMOOTH_ROUGHNESS)) {
        if (r.depth + 1u >= frame.max_depth) return 0u;
        uint push = 0u;
        vec3 n = sp.normal;
        float c = dot(n, wo);
        float fr = 1.0f;
        vec3 tint = vec3(sp.material.base_color);
        if (material_is(type, MATERIAL_GLASS)) {
            float eta = c > 0.0f ? sp.material.params.z : 1.0f / sp.material.params.z;
            vec3 side = c > 0.0f ? n : -n;
            fr = fresnel_dielectric(abs(c), eta);
            vec3 wt;
            if (fr < 1.0f && refract_direction(wo, side, eta, wt)) {
                refracted.origin = spawn_origin(sp, wt);
                refracted.dir = wt;
                refracted.weight = r.weight * tint * ((1.0f - fr) / (eta * eta));
                refracted.depth = r.depth + 1u;
                refracted.cone_width = width;
                refracted.sigma =
                    dot(wt, sp.geo_normal) < 0.0f ? vec3(sp.material.volume) : vec3(0.0f);
                push = WHITTED_PUSH_REFRACTED;
            }
            tint = vec3(1.0f);
        }
        vec3 wr = reflect_direction(wo, c >= 0.0f ? n : -n);
        reflected.origin = spawn_origin(sp, wr);
        reflected.dir = wr;
        reflected.weight = r.weight * tint * fr;
        reflected.depth = r.depth + 1u;
        reflected.cone_width = width;
        reflected.sigma = r.sigma; // reflected: stays on its side
        return push | WHITTED_PUSH_REFLECTED;
    }
    radiance += r.weight * direct_light(sp, wo, key, r.depth);
    radiance += r.weight * material_albedo(sp.material) * frame.background.w *
                ambient_visibility(sp, wo, key, r.depth);
    return 0u;
}

INLINE vec3 whitted_radiance(vec3 origin, vec3 dir, SampleKey key, OUT(FirstHit) aov) {
    clear_aov(aov);
    WhittedRay stack[WHITTED_STACK];
    uint sp_count = 1u;
    stack[0] = whitted_camera_ray(origin, dir);
    vec3 radiance = vec3(0.0f);
    bool first = true;
    while (sp_count > 0u) {
        sp_count -= 1u;
        WhittedRay r = stack[sp_count];
        float t;
        GpuPrimitive prim;
        float u;
        float v;
        if (!trace_counted(first, r.origin, r.dir, t, prim, u, v, aov)) {
            whitted_missed(radiance, r);
            first = false;
            continue;
        }
        WhittedRay refracted;
        WhittedRay reflected;
        uint push = whitted_hit(radiance, r, first, t, prim, u, v, key, aov, refracted, reflected);
        first = false;
        if ((push & WHITTED_PUSH_REFRACTED) != 0u && sp_count < WHITTED_STACK) {
            stack[sp_count] = refracted;
            sp_count += 1u;
        }
        if ((push & WHITTED_PUSH_REFLECTED) != 0u && sp_count < WHITTED_STACK) {
            stack[sp_count] = reflected;
            sp_count += 1u;
        }
    }
    return radiance;
}

// ---- the notes' step-count view (a scene with SDF objects only) ----

#ifdef SDF_CONTEXT

// A heat ramp of a camera ray's sphere-tracing steps: black (none) through blue and red to
// yellow at SDF_STEPS_VIEW_MAX or more.
const float SDF_STEPS_VIEW_MAX = 64.0f;

INLINE vec3 steps_color(float steps) {
    float x = clamp(steps / SDF_STEPS_VIEW_MAX, 0.0f, 1.0f);
    return vec3(clamp(3.0f * x - 1.0f, 0.0f, 1.0f), clamp(3.0f * x - 2.0f, 0.0f, 1.0f),
                clamp(3.0f * x, 0.0f, 1.0f) * clamp(2.0f - 3.0f * x, 0.0f, 1.0f));
}

INLINE vec3 steps_view(vec3 origin, vec3 dir, OUT(FirstHit) aov) {
    clear_aov(aov);
    float t;
    GpuPrimitive prim;
    float u;
    float v;
    if (trace_counted(true, origin, dir, t, prim, u, v, aov)) aov.depth = t;
    return steps_color(aov.steps);
}
#endif

// Sample s of pixel (x, y): its radiance (black when not finite) and its first-hit AOVs.
INLINE vec3 pixel_sample(uint x, uint y, uint s, OUT(FirstHit) aov) {
    vec3 origin;
    vec3 dir;
    SampleKey key = pixel_sample_ray(frame, x, y, s, origin, dir);
    vec3 c;
    // (A kernel compiled for one integrator has the others' code compiled out.)
    if (SCENE_RUNS_INTEGRATOR(INTEGRATOR_WHITTED) && frame.integrator == INTEGRATOR_WHITTED)
        c = whitted_radiance(origin, dir, key, aov);
#ifdef SDF_CONTEXT
    else if (SCENE_RUNS_INTEGRATOR(INTEGRATOR_SDF_STEPS) && frame.integrator == INTEGRATOR_SDF_STEPS)
        c = steps_view(origin, dir, aov);
#endif
    else
        c = path_radiance(origin, dir, key, aov);
    return finite_or_black(c);
}

// The AOV channels of a sample (shared/data/path_sums.h), PATH_SUM_ALBEDO onwards.
INLINE float aov_channel(FirstHit aov, uint c) {
    if (c < PATH_SUM_STEPS) return aov.albedo[c - PATH_SUM_ALBEDO];
    if (c == PATH_SUM_STEPS) return aov.steps;
    if (c < PATH_SUM_DEPTH) return aov.normal[c - PATH_SUM_NORMAL];
    return aov.depth;
}
