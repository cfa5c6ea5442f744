// The notes' ambient occlusion A_p = (1/π) ∫_Ω V(p, ω) (n·ω) dω by Monte Carlo: with
// cosine-weighted directions (pdf (n·ω)/π) each ray's weight is its visibility V, so A_p is
// the fraction of rays that travel `max_distance` without meeting geometry (occluders
// farther away, like the sky, do not count). Used by the ray-traced AO view (kernels/rtao,
// engine/cpu/ao) and by the Whitted integrator's ambient term.
//
// Included INSIDE a kernel context (like path_integrator.h, which includes it; no include
// guard), which must provide `FrameParams frame` and
// `bool trace_occluded(vec3 o, vec3 d, float t_max)`, with shared/math/rng.h, shared/math/sampling.h
// and shared/math/surface.h included before the context.

// AO rays draw from their own range of dimensions, far above the integrators' (bounce ×
// RNG_DIMS_PER_BOUNCE + dimension), so that adding occlusion rays to the Whitted ambient
// changes none of its other random numbers.
const uint AO_DIM_BASE = 0x40000000u;
const uint AO_MAX_SAMPLES = 64u;

// The 2D random number of occlusion ray j (< AO_MAX_SAMPLES) at `bounce` of path `key`.
INLINE vec2 ao_random(SampleKey key, uint bounce, uint j) {
    uint d = AO_DIM_BASE + (bounce * AO_MAX_SAMPLES + j) * 2u;
    return vec2(bits_to_unit_float(rng_hash(key.pixel, key.sample_index, d, key.seed)),
                bits_to_unit_float(rng_hash(key.pixel, key.sample_index, d + 1u, key.seed)));
}

// A_p at p, for unit shading normal n and geometric normal geo_n, both on the side the
// rays leave from, with `count` rays (<= AO_MAX_SAMPLES) of path `key` at `bounce`.
INLINE float ambient_occlusion(vec3 p, vec3 geo_n, vec3 n, SampleKey key, uint bounce,
                               uint count, float max_distance) {
    if (!(max_distance > 0.0f) || count == 0u) return 1.0f;
    vec3 o = offset_origin(p, geo_n);
    uint visible = 0u;
    for (uint j = 0u; j < count; ++j) {
        vec3 w = to_world(sample_cosine_hemisphere(ao_random(key, bounce, j)), n);
        // A direction below the geometric surface (bent shading normals) is blocked by it.
        if (dot(w, geo_n) < 0.0f) continue;
        if (!trace_occluded(o, w, max_distance)) visible += 1u;
    }
    return float(visible) / float(count);
}

// Rays per shading point of the Whitted ambient term: few, as the term is a small part.
const uint WHITTED_AO_SAMPLES = 4u;

// The Whitted ambient's occlusion at a surface seen from direction wo, within the scene's
// AO distance (frame.lights.y; 0 leaves the ambient term unoccluded).
INLINE float ambient_occlusion_at(vec3 p, vec3 geo_n, vec3 n, vec3 wo, SampleKey key,
                                  uint bounce) {
    if (!(frame.background.w > 0.0f)) return 1.0f; // no ambient term: no rays
    vec3 ng = dot(geo_n, wo) >= 0.0f ? geo_n : -geo_n;
    vec3 ns = dot(n, wo) >= 0.0f ? n : -n;
    return ambient_occlusion(p, ng, ns, key, bounce, WHITTED_AO_SAMPLES, frame.lights.y);
}

// Sums of ray-traced AO over samples [sample_begin, sample_begin + sample_count) at a
// G-buffer texel's point (position_depth; w = 0: a miss) and normal n: x = rays that
// escaped, y = rays cast (0 for a miss). Each sample is a fresh set of `samples` rays.
INLINE vec2 rtao_samples(vec4 position_depth, vec3 n, uint pixel, uint sample_begin,
                         uint sample_count, uint samples, float max_distance) {
    if (!(position_depth.w > 0.0f)) return vec2(0.0f);
    vec3 p = vec3(position_depth);
    float visible = 0.0f;
    for (uint s = sample_begin; s < sample_begin + sample_count; ++s) {
        SampleKey key;
        key.pixel = pixel;
        key.sample_index = s;
        key.seed = frame.seed;
        key.pad = 0u;
        visible += ambient_occlusion(p, n, n, key, 0u, samples, max_distance) * float(samples);
    }
    return vec2(visible, float(sample_count * samples));
}
