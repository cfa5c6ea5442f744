// Unidirectional path tracing of diffuse surfaces with emission: next-event estimation to
// area emitters (one picked in proportion to power) and to every point light, cosine-
// weighted bounces, Russian roulette after three bounces. Emission found by a bounce is not
// added (next-event estimation already counted it); the uniform background is.
//
// Included INSIDE a kernel context, which must provide before the include:
//   FrameParams frame; arrays primitives[], materials[], emitters[], point_lights[];
//   bool trace_closest(vec3 o, vec3 d, float t_max, OUT(float) t, OUT(uint) prim_index,
//                      OUT(float) u, OUT(float) v);
//   bool trace_occluded(vec3 o, vec3 d, float t_max);
// In GLSL the context is the kernel file; in C++ it is a struct (engine/cpu), so these
// become member functions reading member arrays. No include guard: each context includes it.

// Index of the emitter whose cumulative probability interval holds u.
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

// Incident radiance from all lights times cos at p, summed (irradiance estimate); a
// diffuse surface reflects albedo / pi of it.
INLINE vec3 direct_irradiance(vec3 p, vec3 n, SampleKey key, uint bounce) {
    vec3 e = vec3(0.0f);
    for (uint i = 0u; i < frame.point_light_count; ++i) {
        vec3 to_light = vec3(point_lights[i].position) - p;
        float dist2 = dot(to_light, to_light);
        float dist = sqrt(dist2);
        vec3 w = to_light / dist;
        float cos_p = dot(n, w);
        if (cos_p <= 0.0f) continue;
        if (trace_occluded(p, w, dist * (1.0f - 1e-4f))) continue;
        e += vec3(point_lights[i].intensity) * (cos_p / dist2);
    }
    if (frame.emitter_count > 0u) {
        uint index = pick_emitter(sample_1d(key, bounce, DIM_LIGHT_PICK));
        GpuEmitter emitter = emitters[index];
        SurfacePoint y = sample_primitive(emitter.prim, sample_2d(key, bounce, DIM_LIGHT_U));
        vec3 to_light = y.position - p;
        float dist2 = dot(to_light, to_light);
        float dist = sqrt(dist2);
        vec3 w = to_light / dist;
        float cos_p = dot(n, w);
        vec3 le = emitted_radiance(materials[prim_material(emitter.prim)], y.normal, -w);
        if (cos_p > 0.0f && dist2 > 0.0f && (le.x > 0.0f || le.y > 0.0f || le.z > 0.0f) &&
            !trace_occluded(p, w, dist * (1.0f - 1e-4f))) {
            float cos_y = abs(dot(y.normal, w));
            // pdf in area measure: pick probability / area
            e += le * (cos_p * cos_y * emitter.info.x / (dist2 * emitter.info.y));
        }
    }
    return e;
}

INLINE vec3 path_radiance(vec3 origin, vec3 dir, SampleKey key) {
    vec3 radiance = vec3(0.0f);
    vec3 throughput = vec3(1.0f);
    for (uint bounce = 0u; bounce < frame.max_depth; ++bounce) {
        float t;
        uint prim_index;
        float u;
        float v;
        if (!trace_closest(origin, dir, FLOAT_MAX, t, prim_index, u, v)) {
            radiance += throughput * vec3(frame.background);
            break;
        }
        GpuPrimitive prim = primitives[prim_index];
        GpuMaterial material = materials[prim_material(prim)];
        SurfacePoint s = surface_point(prim, origin, dir, t, u, v);
        if (bounce == 0u) radiance += throughput * emitted_radiance(material, s.normal, -dir);
        // Surfaces reflect on both sides: shade with the normal facing the incoming ray.
        vec3 n = dot(s.normal, dir) < 0.0f ? s.normal : -s.normal;
        vec3 albedo = vec3(material.base_color);
        vec3 p = offset_origin(s.position, n);
        radiance += throughput * albedo * INV_PI * direct_irradiance(p, n, key, bounce);

        // Cosine sampling makes the Lambertian weight f·cos/pdf equal to the albedo.
        vec3 local = sample_cosine_hemisphere(sample_2d(key, bounce, DIM_BSDF_U));
        dir = normalize(to_world(local, n));
        origin = p;
        throughput *= albedo;
        if (bounce >= 3u) {
            float q = min(max(throughput.x, max(throughput.y, throughput.z)), 0.95f);
            if (sample_1d(key, bounce, DIM_ROULETTE) >= q) break;
            throughput /= q;
        }
    }
    return radiance;
}

// The sum of samples [sample_begin, sample_begin + sample_count) of pixel (x, y); a sample
// that is not finite counts as black.
INLINE vec3 pixel_radiance_sum(uint x, uint y, uint sample_begin, uint sample_count) {
    vec3 sum = vec3(0.0f);
    for (uint s = sample_begin; s < sample_begin + sample_count; ++s) {
        SampleKey key;
        key.pixel = y * frame.width + x;
        key.sample_index = s;
        key.seed = frame.seed;
        key.pad = 0u;
        vec2 film = vec2(float(x), float(y)) + pixel_jitter(key);
        vec3 origin;
        vec3 dir;
        camera_ray(frame, film, sample_2d(key, 0u, DIM_LENS_U), origin, dir);
        vec3 c = path_radiance(origin, dir, key);
        if (any(isnan(c)) || any(isinf(c))) c = vec3(0.0f);
        sum += c;
    }
    return sum;
}
