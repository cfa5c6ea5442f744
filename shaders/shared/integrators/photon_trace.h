// Photon scattering, written once: a photon leaves a light chosen in proportion to its
// power, and at each hit the notes' Russian roulette picks diffuse reflection, specular
// reflection, transmission or absorption with probabilities pd, ps, pt taken from the
// surface's reflectances. Photons are stored at diffuse hits: in the caustic map when only
// specular bounces came before (L S+ D), in the global map after a diffuse bounce
// (L D (S|D)* D); a direct hit (L D) is left to the gather's next-event estimation.
//
// Emission: area lights by their (untextured) power, the photon scaled by the emission
// texture where it leaves; spots within their cone by cos^m; directional lights from a
// disc of the scene's bounding radius; the environment from such a disc too, its direction
// sampled like next-event estimation samples it (the map's importance tables, or uniformly
// for a constant background) and the photon weighted by L / pdf.
// Materials: diffuse pd = max(albedo); mirror ps = max(colour); smooth glass ps = F,
// pt = (1 − F) max(tint) with F the Fresnel reflectance. A chosen event scales the power by
// reflectance / probability, which is at most 1 per channel (the max), so a photon's power
// never grows. Phong, metallic-roughness and rough glass are glossy: the photon follows
// their BSDF sampling and survives with probability min(1, max weight); they count as
// diffuse (they are stored on and make later photons global, not caustic). Gooch absorbs.
//
// Included INSIDE a kernel context (like shared/integrators/path_integrator.h, which must come first),
// which also provides: photon_lights[] (GpuPhotonLight) and
//   void store_photon(uint map, GpuPhoton p);
// Random numbers: key (photon index, pass, photon seed); dimensions of bounce 0 place the
// photon on its light, those of bounce b + 1 decide its fate at hit b.

INLINE SampleKey photon_key(uint photon_index, uint pass, uint seed) {
    SampleKey key;
    key.pixel = photon_index;
    key.sample_index = pass;
    key.seed = hash_combine(seed, 0x70686f74u); // apart from the camera samples' numbers
    key.pad = 0u;
    return key;
}

INLINE uint pick_photon_light(float u, uint count) {
    uint lo = 0u;
    uint hi = count - 1u;
    while (lo < hi) {
        uint mid = (lo + hi) / 2u;
        if (u < photon_lights[mid].info.z)
            hi = mid;
        else
            lo = mid + 1u;
    }
    return lo;
}

// A direction about `axis` whose density is proportional to cos^m within the cone of
// cosines [c, 1].
INLINE vec3 sample_spot_direction(vec3 axis, float m, float c, vec2 u) {
    float cm = c > 0.0f ? pow(c, m + 1.0f) : (m > 0.0f ? 0.0f : c);
    float cos_t = m > 0.0f ? pow(cm + u.x * (1.0f - cm), 1.0f / (m + 1.0f)) : c + u.x * (1.0f - c);
    float sin_t = sqrt(max(0.0f, 1.0f - cos_t * cos_t));
    float phi = TWO_PI * u.y;
    return to_world(vec3(sin_t * cos(phi), sin_t * sin(phi), cos_t), axis);
}

// The cone a spot light shines into: its hard cone, or the hemisphere when only the
// (L·S)^m falloff limits it (m > 0), or the whole sphere.
INLINE float spot_cone_cos(GpuPointLight l) {
    float m = l.intensity.w;
    float c = l.direction.w;
    return m > 0.0f ? max(c, 0.0f) : c;
}

struct PhotonState {
    vec3 origin;
    vec3 dir;
    vec3 power;
};

INLINE PhotonState emit_photon(PhotonParams params, SampleKey key) {
    PhotonState ph;
    GpuPhotonLight light = photon_lights[pick_photon_light(sample_1d(key, 0u, DIM_LIGHT_PICK),
                                                           params.light_count)];
    ph.power = vec3(light.power) / (light.power.w * float(params.photons_per_pass));
    uint kind = floatBitsToUint(light.info.x);
    uint index = floatBitsToUint(light.info.y);
    vec2 up = sample_2d(key, 0u, DIM_LIGHT_U);
    vec2 ud = sample_2d(key, 0u, DIM_BSDF_U);
    if (kind == PHOTON_LIGHT_EMITTER) {
        GpuPrimitive prim = emitters[index].prim;
        SurfacePoint y = sample_primitive(prim, up);
        // an emission texture scales the power where the photon leaves (the light's power
        // is the untextured one; the point is uniform on its area, so this stays unbiased)
        vec3 le = vec3(materials[prim_material(prim)].emission);
        vec3 textured = vec3(shading_point(prim, y).material.emission);
        ph.power *= vec3(le.x > 0.0f ? textured.x / le.x : 0.0f,
                         le.y > 0.0f ? textured.y / le.y : 0.0f,
                         le.z > 0.0f ? textured.z / le.z : 0.0f);
        vec3 n = y.normal;
        bool two_sided = materials[prim_material(prim)].emission.w != 0.0f;
        if (two_sided && sample_1d(key, 0u, DIM_BSDF_PICK) < 0.5f) n = -n;
        ph.dir = to_world(sample_cosine_hemisphere(ud), n);
        ph.origin = offset_origin(y.position, n);
        return ph;
    }
    if (kind == PHOTON_LIGHT_ENVIRONMENT) {
        vec3 w; // towards the environment
        float pdf = 1.0f / (4.0f * PI);
        if (environment_has_map()) {
            if (!sample_environment(ud, w, pdf)) pdf = 0.0f;
        } else {
            w = sample_uniform_sphere(ud);
        }
        // power = π R² L / pdf over the pick and N: the light's power is π R² ∫ L dω
        float disc = PI * params.bounds.w * params.bounds.w;
        ph.power = pdf > 0.0f ? environment_radiance(w) * (disc / (pdf * light.power.w *
                                                                  float(params.photons_per_pass)))
                              : vec3(0.0f);
        ph.dir = pdf > 0.0f ? -w : vec3(0.0f, -1.0f, 0.0f);
        vec2 disk = sample_concentric_disk(up) * params.bounds.w;
        ph.origin = vec3(params.bounds) + to_world(vec3(disk.x, disk.y, -2.0f * params.bounds.w), ph.dir);
        return ph;
    }
    GpuPointLight l = point_lights[index];
    uint type = floatBitsToUint(l.position.w);
    if (type == LIGHT_DIRECTIONAL) {
        vec3 d = vec3(l.direction);
        vec2 disk = sample_concentric_disk(up) * params.bounds.w;
        ph.dir = d;
        vec3 behind = vec3(disk.x, disk.y, -2.0f * params.bounds.w);
        ph.origin = vec3(params.bounds) + to_world(behind, d);
        return ph;
    }
    ph.origin = vec3(l.position);
    if (type == LIGHT_SPOT)
        ph.dir = sample_spot_direction(vec3(l.direction), l.intensity.w, spot_cone_cos(l), ud);
    else
        ph.dir = sample_uniform_sphere(ud);
    return ph;
}

INLINE float max_component(vec3 c) { return max(c.x, max(c.y, c.z)); }

// A photon between its hits: what trace_photon carries from one bounce to the next, and
// what the photon stages (kernels/photon_stage_*.comp) keep in device memory between theirs.
// trace_photon is photon_begin, then per bounce one closest-hit query, after which a miss
// ends the photon and a hit runs photon_hit.
struct PhotonPath {
    PhotonState ph;
    bool diffuse_before; // a diffuse (or glossy) bounce came before: global map
};

// Photon photon_index of pass params.pass leaves its light; false when it carries nothing
// (a textured emitter's dark texel, a failed sky sample).
INLINE bool photon_begin(PhotonParams params, uint photon_index, uint seed, OUT(PhotonPath) path) {
    path.ph = emit_photon(params, photon_key(photon_index, params.pass, seed));
    path.diffuse_before = false;
    return !is_black(path.ph.power);
}

// The photon's hit at (t, prim, u, v) of bounce `bounce`: stored where it is diffuse (not on
// its first hit), then scattered by the notes' roulette; false where it ends (absorbed, Gooch,
// a failed sample), else its next ray is in path.ph.
INLINE bool photon_hit(PhotonParams params, uint photon_index, uint seed, uint bounce,
                       INOUT(PhotonPath) path, float t, GpuPrimitive prim, float u, float v) {
    SampleKey key = photon_key(photon_index, params.pass, seed);
    SurfacePoint s = surface_point(prim, path.ph.origin, path.ph.dir, t, u, v);
    ShadingPoint sp = shading_point(prim, s);
    vec3 wo = -path.ph.dir;
    uint type = material_type(sp.material);
    if (type == MATERIAL_GOOCH) return false;
    bool delta = material_is_delta(sp.material);
    if (!delta && (path.diffuse_before || bounce > 0u)) {
        GpuPhoton stored;
        uint id = photon_index * PHOTON_MAX_BOUNCES + bounce;
        stored.position = vec4(sp.position, uintBitsToFloat(id));
        stored.direction = vec4(path.ph.dir, 0.0f);
        stored.power = vec4(path.ph.power, 0.0f);
        store_photon(path.diffuse_before ? PHOTON_MAP_GLOBAL : PHOTON_MAP_CAUSTIC, stored);
    }
    uint b = bounce + 1u;
    vec3 n = dot(sp.normal, wo) >= 0.0f ? sp.normal : -sp.normal; // on wo's side
    float xi = sample_1d(key, b, DIM_ROULETTE);
    if (!delta && type != MATERIAL_DIFFUSE) {
        // glossy: the BSDF's own sampling, then survival by its weight
        BsdfSample bs;
        vec3 ub = vec3(sample_2d(key, b, DIM_BSDF_U), sample_1d(key, b, DIM_BSDF_PICK));
        if (!bsdf_sample(sp.material, sp.normal, wo, ub, bs)) return false;
        float q = min(1.0f, max_component(bs.weight));
        if (!(xi < q)) return false;
        path.ph.power *= bs.weight / q;
        path.ph.dir = bs.wi;
        path.diffuse_before = true;
    } else {
        vec3 rho_d = vec3(0.0f);
        vec3 rho_s = vec3(0.0f);
        vec3 rho_t = vec3(0.0f);
        float eta = 1.0f;
        vec3 side = n;
        vec3 base = min(vec3(sp.material.base_color), vec3(1.0f));
        if (type == MATERIAL_DIFFUSE) {
            rho_d = base;
        } else if (type == MATERIAL_MIRROR) {
            rho_s = base;
        } else {
            float c = dot(sp.normal, wo);
            eta = c > 0.0f ? sp.material.params.z : 1.0f / sp.material.params.z;
            float fr = fresnel_dielectric(abs(c), eta);
            rho_s = vec3(fr);
            rho_t = (1.0f - fr) * base;
        }
        float pd = max_component(rho_d);
        float ps = max_component(rho_s);
        float pt = max_component(rho_t);
        if (xi < pd) {
            path.ph.dir = to_world(sample_cosine_hemisphere(sample_2d(key, b, DIM_BSDF_U)), n);
            path.ph.power *= rho_d / pd;
            path.diffuse_before = true;
        } else if (xi < pd + ps) {
            path.ph.dir = reflect_direction(wo, n);
            path.ph.power *= rho_s / ps;
        } else if (xi < pd + ps + pt) {
            vec3 wt;
            if (!refract_direction(wo, side, eta, wt)) return false;
            path.ph.dir = wt;
            path.ph.power *= rho_t / pt;
        } else {
            return false; // absorbed
        }
    }
    path.ph.origin = spawn_origin(sp, path.ph.dir);
    return true;
}

// Traces photon `photon_index` of pass params.pass, storing it at its diffuse hits.
INLINE void trace_photon(PhotonParams params, uint photon_index, uint seed) {
    PhotonPath path;
    if (!photon_begin(params, photon_index, seed, path)) return;
    for (uint bounce = 0u; bounce < params.max_bounces; ++bounce) {
        float t;
        GpuPrimitive prim;
        float u;
        float v;
        if (!trace_surface(path.ph.origin, path.ph.dir, FLOAT_MAX, t, prim, u, v)) return;
        if (!photon_hit(params, photon_index, seed, bounce, path, t, prim, u, v)) return;
    }
}
