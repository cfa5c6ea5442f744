// The photon-mapping gather, written once: the notes' rendering pass. A camera ray is
// traced through specular surfaces to its first diffuse point P (mirrors followed, smooth
// glass split into a transmitted path and a reflected branch, see photon_radiance);
// there the radiance is direct light by next-event estimation (no MIS: the maps hold no
// direct photons), plus caustics straight from the caustic map, plus indirect light from
// the global map — read at P, or (final gather) at the points that `final_gather` BSDF
// rays from P reach. Each map read sums f · Φ · K over the photons within the radius, K
// the Epanechnikov kernel of shared/data/photon_grid.h; photons farther than a tenth of r from
// P's tangent plane are left out (they lie on another surface).
//
// Included INSIDE a kernel context after shared/integrators/path_integrator.h; the context provides
//   uint photon_cell_begin(uint map, uint entry);  // first of the entry's photons ...
//   uint photon_cell_end(uint map, uint entry);    // ... and one past its last
//   GpuPhoton photon_at(uint map, uint i);        // the i-th photon in cell order

struct PhotonLookup {
    float radius;
    float cell_size;
    uint table_size;
    uint count; // photons in the map (0: skip it)
};

INLINE vec3 photon_estimate(uint map, PhotonLookup lk, ShadingPoint sp, vec3 wo) {
    vec3 sum = vec3(0.0f);
    if (lk.count == 0u) return sum;
    float r2 = lk.radius * lk.radius;
    PhotonBuckets b = photon_lookup_buckets(sp.position, lk.cell_size, lk.table_size);
    for (uint k = 0u; k < b.count; ++k) {
        uint end = photon_cell_end(map, b.entry[k]);
        for (uint i = photon_cell_begin(map, b.entry[k]); i < end; ++i) {
            GpuPhoton ph = photon_at(map, i);
            vec3 d = vec3(ph.position) - sp.position;
            float d2 = dot(d, d);
            if (d2 >= r2 || abs(dot(d, sp.geo_normal)) > PHOTON_DISC_THICKNESS * lk.radius)
                continue;
            vec3 wi = -vec3(ph.direction);
            float c = abs(dot(sp.normal, wi));
            if (!(c > 0.0f)) continue;
            vec3 f = bsdf_eval(sp.material, sp.normal, wo, wi) / c;
            sum += f * vec3(ph.power) * photon_kernel(d2, r2);
        }
    }
    return sum;
}

// Direct light at a non-delta point: every punctual light, and one sample of an emitter
// or the environment map, each weighted 1 (the photon maps do not hold this light). Next-
// event estimation does not sample a constant background (the path tracer finds it with
// its BSDF-sampled rays), so here one BSDF-sampled ray that escapes brings it in; its
// random numbers are the BSDF dimensions of this bounce, which the camera path does not use
// at the non-delta point where it ends.
INLINE vec3 photon_direct_light(ShadingPoint sp, vec3 wo, SampleKey key, uint bounce) {
    vec3 result = direct_light_sample(sp, wo, key, bounce, false);
    if (environment_has_map() || is_black(vec3(frame.background))) return result;
    BsdfSample bs;
    vec3 ub = vec3(sample_2d(key, bounce, DIM_BSDF_U), sample_1d(key, bounce, DIM_BSDF_PICK));
    if (!bsdf_sample(sp.material, sp.normal, wo, ub, bs)) return result;
    if (trace_occluded(spawn_origin(sp, bs.wi), bs.wi, FLOAT_MAX)) return result;
    return result + bs.weight * vec3(frame.background);
}

// Radiance leaving a non-delta point towards wo, without its emission: direct light,
// caustics and the global map's indirect light.
INLINE vec3 photon_surface_radiance(ShadingPoint sp, vec3 wo, SampleKey key, uint bounce,
                                    PhotonLookup global_map, PhotonLookup caustic_map) {
    return photon_direct_light(sp, wo, key, bounce) +
           photon_estimate(PHOTON_MAP_CAUSTIC, caustic_map, sp, wo) +
           photon_estimate(PHOTON_MAP_GLOBAL, global_map, sp, wo);
}

// The indirect light at sp by `rays` BSDF samples, each followed through specular bounces
// to a non-delta point whose outgoing radiance the maps give. Dimensions: bounce
// max_depth + 1 + 5 ray + hop (hop 0 the ray itself, 1..4 its specular hops), beyond
// the camera path's.
INLINE vec3 photon_final_gather(ShadingPoint sp, vec3 wo, SampleKey key, uint rays,
                                PhotonLookup global_map, PhotonLookup caustic_map) {
    vec3 sum = vec3(0.0f);
    for (uint r = 0u; r < rays; ++r) {
        uint dim_bounce = frame.max_depth + 1u + r * 5u;
        BsdfSample bs;
        vec3 ub = vec3(sample_2d(key, dim_bounce, DIM_BSDF_U),
                       sample_1d(key, dim_bounce, DIM_BSDF_PICK));
        if (!bsdf_sample(sp.material, sp.normal, wo, ub, bs)) continue;
        vec3 weight = bs.weight;
        vec3 origin = spawn_origin(sp, bs.wi);
        vec3 dir = bs.wi;
        for (uint hop = 0u; hop < 4u; ++hop) {
            SurfacePoint s;
            ShadingPoint y;
            if (!trace_shaded(origin, dir, s, y)) break;
            vec3 wy = -dir;
            if (!material_is_delta(y.material)) {
                // the emission seen here is direct light at sp, which NEE took already
                if (material_type(y.material) != MATERIAL_GOOCH)
                    sum += weight * photon_surface_radiance(y, wy, key, dim_bounce + 1u + hop,
                                                            global_map, caustic_map);
                break;
            }
            vec3 uh = vec3(sample_2d(key, dim_bounce + 1u + hop, DIM_BSDF_U),
                           sample_1d(key, dim_bounce + 1u + hop, DIM_BSDF_PICK));
            if (!bsdf_sample(y.material, y.normal, wy, uh, bs)) break;
            weight *= bs.weight;
            origin = spawn_origin(y, bs.wi);
            dir = bs.wi;
        }
    }
    return sum / float(max(rays, 1u));
}

// Where the random numbers of the reflected branches begin: past the camera path's
// bounces and the final gather's (at most 256 rays of 5 hops each).
INLINE uint photon_branch_dims(uint bounce) { return frame.max_depth * (bounce + 2u) + 1282u; }

// What a hit on a camera-side path shows before the maps are read: its emission, and for a
// Gooch surface its whole shading, which ends the path (then true).
INLINE bool photon_hit_light(SurfacePoint s, ShadingPoint sp, vec3 wo, OUT(vec3) light) {
    light = emitted_radiance(sp.material, s.normal, wo);
    if (material_type(sp.material) != MATERIAL_GOOCH) return false;
    light += gooch_shade(sp.material, sp.normal, wo, gooch_light_direction(sp.position, wo));
    return true;
}

// A reflected branch of a glass split: followed through delta surfaces by BSDF sampling for
// at most `hops` hits to its first non-delta point, where the maps and next-event
// estimation give its radiance (the global map read there, no final gather); with every
// emission it sees on the way.
INLINE vec3 photon_branch_radiance(vec3 origin, vec3 dir, SampleKey key, uint dims, uint hops,
                                   PhotonLookup global_map, PhotonLookup caustic_map) {
    vec3 radiance = vec3(0.0f);
    vec3 weight = vec3(1.0f);
    for (uint hop = 0u; hop < hops; ++hop) {
        SurfacePoint s;
        ShadingPoint sp;
        if (!trace_shaded(origin, dir, s, sp)) {
            radiance += weight * environment_radiance(dir);
            break;
        }
        vec3 wo = -dir;
        vec3 light;
        bool ends = photon_hit_light(s, sp, wo, light);
        radiance += weight * light;
        if (ends) break;
        if (!material_is_delta(sp.material)) {
            radiance += weight * photon_surface_radiance(sp, wo, key, dims + hop, global_map,
                                                         caustic_map);
            break;
        }
        BsdfSample bs;
        vec3 ub = vec3(sample_2d(key, dims + hop, DIM_BSDF_U),
                       sample_1d(key, dims + hop, DIM_BSDF_PICK));
        if (!bsdf_sample(sp.material, sp.normal, wo, ub, bs)) break;
        weight *= bs.weight;
        origin = spawn_origin(sp, bs.wi);
        dir = bs.wi;
    }
    return radiance;
}

// Radiance along a camera ray: emission seen directly or through specular bounces, and at
// the first non-delta point what the maps and next-event estimation give. Mirrors are
// followed; smooth glass is split — the transmitted ray continues the path with weight
// (1 − F) tint / η², the reflected one is a branch of weight F — so that the rare camera
// samples whose Fresnel reflection finds a small bright lamp are not left to chance (they
// were the fireflies of the caustic scene's convergence runs).
INLINE vec3 photon_radiance(vec3 origin, vec3 dir, SampleKey key, uint final_gather,
                            PhotonLookup global_map, PhotonLookup caustic_map) {
    vec3 radiance = vec3(0.0f);
    vec3 throughput = vec3(1.0f);
    for (uint bounce = 0u; bounce < frame.max_depth; ++bounce) {
        SurfacePoint s;
        ShadingPoint sp;
        if (!trace_shaded(origin, dir, s, sp)) {
            radiance += throughput * environment_radiance(dir);
            break;
        }
        vec3 wo = -dir;
        vec3 light;
        bool ends = photon_hit_light(s, sp, wo, light);
        radiance += throughput * light;
        if (ends) break;
        if (!material_is_delta(sp.material)) {
            vec3 l;
            if (final_gather > 0u)
                l = photon_direct_light(sp, wo, key, bounce) +
                    photon_estimate(PHOTON_MAP_CAUSTIC, caustic_map, sp, wo) +
                    photon_final_gather(sp, wo, key, final_gather, global_map, caustic_map);
            else
                l = photon_surface_radiance(sp, wo, key, bounce, global_map, caustic_map);
            radiance += throughput * l;
            break;
        }
        if (material_type(sp.material) == MATERIAL_GLASS) {
            float c = dot(sp.normal, wo);
            float eta = c > 0.0f ? sp.material.params.z : 1.0f / sp.material.params.z;
            vec3 n = c >= 0.0f ? sp.normal : -sp.normal;
            float fr = fresnel_dielectric(abs(c), eta);
            vec3 wt;
            if (fr < 1.0f && refract_direction(wo, n, eta, wt)) {
                vec3 wr = reflect_direction(wo, n);
                if (fr > 0.0f)
                    radiance += (throughput * fr) *
                                photon_branch_radiance(spawn_origin(sp, wr), wr, key,
                                                       photon_branch_dims(bounce),
                                                       frame.max_depth - bounce - 1u, global_map,
                                                       caustic_map);
                throughput *= (1.0f - fr) * vec3(sp.material.base_color) / (eta * eta);
                origin = spawn_origin(sp, wt);
                dir = wt;
                continue;
            }
            // total internal reflection: the sampled reflection below
        }
        BsdfSample bs;
        vec3 ub = vec3(sample_2d(key, bounce, DIM_BSDF_U), sample_1d(key, bounce, DIM_BSDF_PICK));
        if (!bsdf_sample(sp.material, sp.normal, wo, ub, bs)) break;
        throughput *= bs.weight;
        origin = spawn_origin(sp, bs.wi);
        dir = bs.wi;
    }
    return radiance;
}
