// Textures and the surface attributes shading needs beyond the hit: texture lookups (images
// through their samplers: uv transform, wrap modes, bilinear or nearest; the procedural
// patterns of shared/math/noise.h), the interpolated shading normal and texture coordinates
// of a hit, normal mapping, and a material with its textures applied, so that the BSDF code
// never sees a texture.
//
// Included INSIDE a kernel context (like path_integrator.h; no include guard), which must
// provide the arrays textures[] (GpuTexture), texels[] (vec4) and shading[]
// (GpuTriangleShading, by global primitive id), and must have included shared/math/noise.h,
// shared/math/sampling.h and shared/data/scene_data.h before the context. (In GLSL the context is
// the file itself, so the headers are included here too; their guards keep them single.)
#ifndef __cplusplus
#include "shared/math/noise.h"
#include "shared/math/sampling.h"
#include "shared/data/scene_data.h"
#endif

// Image texel (x, y) of texture t, row 0 at v = 0.
INLINE vec4 image_texel(GpuTexture t, uint x, uint y) {
    return texels[floatBitsToUint(t.info.y) + y * floatBitsToUint(t.info.z) + x];
}

// Texel index i of a row or column of n texels under a wrap mode: repeat (modulo n), clamp
// (to the edge) or mirror (repeat with every other copy reversed, as GL's mirrored repeat).
INLINE uint wrap_texel_index(int i, int n, uint mode) {
    if (mode == TEXTURE_WRAP_CLAMP) return uint(clamp(i, 0, n - 1));
    if (mode == TEXTURE_WRAP_MIRROR) {
        int k = ((i % (2 * n)) + 2 * n) % (2 * n);
        return uint(k < n ? k : 2 * n - 1 - k);
    }
    return uint(((i % n) + n) % n);
}

// A coordinate brought into one period of its wrap mode before it becomes a texel index,
// so that indices stay small and exact: [0, 1) for repeat, [0, 2) for mirror, [-1, 2] for
// clamp. Non-finite coordinates read as 0.
INLINE float reduce_texture_coordinate(float s, uint mode) {
    if (isnan(s) || isinf(s)) return 0.0f;
    if (mode == TEXTURE_WRAP_CLAMP) return clamp(s, -1.0f, 2.0f);
    if (mode == TEXTURE_WRAP_MIRROR) return s - 2.0f * floor(0.5f * s);
    return fract(s);
}

// An image at uv through its sampler: uv mapped by the texture's uv transform, then read
// bilinearly between texel centres (texel (i, j) centred at ((i + 0.5) / width,
// (j + 0.5) / height)) or from the nearest texel, the texel indices wrapped per axis.
INLINE vec4 image_sample(GpuTexture t, vec2 uv) {
    uint w = floatBitsToUint(t.info.z);
    uint h = floatBitsToUint(t.info.w);
    if (w == 0u || h == 0u) return vec4(1.0f);
    vec2 st = vec2(t.color_a.x * uv.x + t.color_a.z * uv.y + t.color_b.x,
                   t.color_a.y * uv.x + t.color_a.w * uv.y + t.color_b.y);
    uint sampler_bits = floatBitsToUint(t.color_b.z);
    uint wrap_u = sampler_bits & 3u;
    uint wrap_v = (sampler_bits >> 2u) & 3u;
    st = vec2(reduce_texture_coordinate(st.x, wrap_u), reduce_texture_coordinate(st.y, wrap_v));
    int iw = int(w);
    int ih = int(h);
    if ((sampler_bits & TEXTURE_SAMPLER_NEAREST) != 0u) {
        uint x = wrap_texel_index(int(floor(st.x * float(w))), iw, wrap_u);
        uint y = wrap_texel_index(int(floor(st.y * float(h))), ih, wrap_v);
        return image_texel(t, x, y);
    }
    float x = st.x * float(w) - 0.5f;
    float y = st.y * float(h) - 0.5f;
    float fx = floor(x);
    float fy = floor(y);
    float ax = x - fx;
    float ay = y - fy;
    uint x0 = wrap_texel_index(int(fx), iw, wrap_u);
    uint x1 = wrap_texel_index(int(fx) + 1, iw, wrap_u);
    uint y0 = wrap_texel_index(int(fy), ih, wrap_v);
    uint y1 = wrap_texel_index(int(fy) + 1, ih, wrap_v);
    vec4 top = mix(image_texel(t, x0, y0), image_texel(t, x1, y0), ax);
    vec4 bottom = mix(image_texel(t, x0, y1), image_texel(t, x1, y1), ax);
    return mix(top, bottom, ay);
}

// Texture `id` at texture coordinates uv and world position p (the volumetric patterns,
// Perlin noise and wood, read p; the others uv).
INLINE vec4 eval_texture(uint id, vec2 uv, vec3 p) {
    GpuTexture t = textures[id];
    uint kind = floatBitsToUint(t.info.x);
    vec3 a = vec3(t.color_a);
    vec3 b = vec3(t.color_b);
    float scale = t.color_a.w;
    float param = t.color_b.w;
    if (kind == TEXTURE_IMAGE) return image_sample(t, uv);
    if (kind == TEXTURE_BRICK) return vec4(mix(a, b, brick_mortar(uv, scale, param)), 1.0f);
    if (kind == TEXTURE_CHECKER) return vec4(mix(a, b, checker(uv, scale)), 1.0f);
    if (kind == TEXTURE_PERLIN) {
        float n = fractal_noise(p * scale, param);
        return vec4(mix(a, b, clamp(0.5f + 0.5f * n, 0.0f, 1.0f)), 1.0f);
    }
    if (kind == TEXTURE_WOOD) return vec4(mix(a, b, wood_rings(p * scale, param)), 1.0f);
    return vec4(1.0f);
}

// Spherical coordinates of a unit direction from a sphere's centre, in the environment
// map's convention: u = 0.5 + atan2(d.x, -d.z) / 2π, v = acos(d.y) / π.
INLINE vec2 sphere_uv(vec3 d) {
    return vec2(0.5f + atan(d.x, -d.z) * (0.5f * INV_PI), acos(clamp(d.y, -1.0f, 1.0f)) * INV_PI);
}

// The texture coordinates of a triangle's three corners: its mesh's, or (0,0), (1,0),
// (0,1) when it has none (so uv are then the barycentric weights).
INLINE void triangle_uvs(GpuTriangleShading s, OUT(vec2) t0, OUT(vec2) t1, OUT(vec2) t2) {
    if ((floatBitsToUint(s.uv.w) & 2u) != 0u) {
        t0 = vec2(s.n0_u0.w, s.n1_v0.w);
        t1 = vec2(s.n2_u1.w, s.uv.x);
        t2 = vec2(s.uv.y, s.uv.z);
    } else {
        t0 = vec2(0.0f, 0.0f);
        t1 = vec2(1.0f, 0.0f);
        t2 = vec2(0.0f, 1.0f);
    }
}

// The centre of a sphere's or an SDF object's spherical texture coordinates: the sphere's
// centre, the centre of the object's box (an SDF has no parametrisation of its own; a
// sphere centred in its box gets exactly the analytic sphere's coordinates).
INLINE vec3 spherical_centre(GpuPrimitive prim) {
    return prim_kind(prim) == PRIM_SDF ? 0.5f * (vec3(prim.p0) + vec3(prim.p1)) : vec3(prim.p0);
}

// The shading normal and texture coordinates at a hit with barycentric weights (u, v) of
// vertices 1 and 2 (for spheres and SDF objects u, v are unused). The shading normal is the
// interpolated vertex normal where the mesh has them, turned to the side of geo_normal;
// else geo_normal. Spheres and SDF objects get spherical coordinates about
// spherical_centre.
INLINE void surface_attributes(GpuPrimitive prim, uint global_id, vec3 position, vec3 geo_normal,
                               float u, float v, OUT(vec3) shading_normal, OUT(vec2) uv) {
    shading_normal = geo_normal;
    if (prim_kind(prim) == PRIM_SPHERE || prim_kind(prim) == PRIM_SDF) {
        vec3 d = position - spherical_centre(prim);
        float len = length(d);
        uv = sphere_uv(len > 0.0f ? d / len : geo_normal);
        return;
    }
    GpuTriangleShading s = shading[global_id];
    float w = 1.0f - u - v;
    vec2 t0;
    vec2 t1;
    vec2 t2;
    triangle_uvs(s, t0, t1, t2);
    uv = w * t0 + u * t1 + v * t2;
    if ((floatBitsToUint(s.uv.w) & 1u) != 0u) {
        vec3 n = w * vec3(s.n0_u0) + u * vec3(s.n1_v0) + v * vec3(s.n2_u1);
        float len = length(n);
        // Opposite vertex normals can cancel; the geometric normal is the safe answer.
        if (len > 1e-6f) shading_normal = dot(n, geo_normal) < 0.0f ? -n / len : n / len;
    }
}

// dP/du and dP/dv at a point p of a primitive; false where they are undefined (a triangle
// whose texture coordinates have no area, a sphere's poles). An SDF object's are those of
// the sphere about its box centre through p (its spherical uv).
INLINE bool surface_derivatives(GpuPrimitive prim, uint global_id, vec3 p, OUT(vec3) dpdu,
                                OUT(vec3) dpdv) {
    dpdu = vec3(0.0f);
    dpdv = vec3(0.0f);
    if (prim_kind(prim) == PRIM_SPHERE || prim_kind(prim) == PRIM_SDF) {
        vec3 d = p - spherical_centre(prim);
        // u grows with the angle atan2(d.x, -d.z) about +Y; v grows from +Y downwards.
        dpdu = vec3(-d.z, 0.0f, d.x);
        dpdv = cross(d, dpdu);
        return dot(dpdu, dpdu) > 1e-12f * dot(d, d);
    }
    vec2 t0;
    vec2 t1;
    vec2 t2;
    triangle_uvs(shading[global_id], t0, t1, t2);
    vec3 dp1 = vec3(prim.p1) - vec3(prim.p0);
    vec3 dp2 = vec3(prim.p2) - vec3(prim.p0);
    vec2 duv1 = t1 - t0;
    vec2 duv2 = t2 - t0;
    float det = duv1.x * duv2.y - duv1.y * duv2.x;
    if (abs(det) < 1e-12f) return false;
    float inv = 1.0f / det;
    dpdu = (dp1 * duv2.y - dp2 * duv1.y) * inv;
    dpdv = (dp2 * duv1.x - dp1 * duv2.x) * inv;
    return true;
}

// The material's normal map applied to shading_normal: the texel's rgb in [0, 1] is a
// tangent-space normal 2·rgb − 1, its x and y multiplied by the normal scale (as glTF
// does). The tangent is dP/du made orthogonal to the normal; the map's +y points towards
// decreasing v (up in the image, glTF's convention), whatever the handedness of the uvs.
INLINE vec3 apply_normal_map(GpuMaterial m, vec3 shading_normal, GpuPrimitive prim, uint global_id,
                             vec2 uv, vec3 p) {
    uint id = floatBitsToUint(m.textures.z);
    if (id == NO_TEXTURE) return shading_normal;
    vec3 c = vec3(eval_texture(id, uv, p));
    float scale = m.params2.w;
    vec3 n = shading_normal;
    vec3 dpdu;
    vec3 dpdv;
    vec3 t = vec3(0.0f);
    vec3 b = vec3(0.0f);
    bool frame = surface_derivatives(prim, global_id, p, dpdu, dpdv);
    if (frame) {
        t = dpdu - n * dot(n, dpdu);
        float len = length(t);
        frame = len > 1e-6f * length(dpdu);
        if (frame) {
            t = t / len;
            b = cross(n, t);
            if (dot(b, dpdv) > 0.0f) b = -b;
        }
    }
    // Without a frame from the uvs any tangent will do; the map's tilt is then arbitrary
    // in direction but still of the right size.
    if (!frame) orthonormal_basis(n, t, b);
    vec3 mapped = ((2.0f * c.x - 1.0f) * scale) * t + ((2.0f * c.y - 1.0f) * scale) * b +
                  (2.0f * c.z - 1.0f) * n;
    float len = length(mapped);
    return len > 0.0f ? mapped / len : n;
}

// The material with its textures applied: base colour × texture rgb; glTF metallic-
// roughness: roughness × G, metallic × B; emission × emission texture rgb. The normal map
// is left to apply_normal_map.
INLINE GpuMaterial resolve_material(GpuMaterial m, vec2 uv, vec3 p) {
    GpuMaterial r = m;
    uint base = floatBitsToUint(m.textures.x);
    if (base != NO_TEXTURE) {
        vec4 t = eval_texture(base, uv, p);
        r.base_color = vec4(vec3(m.base_color) * vec3(t), m.base_color.w);
    }
    uint metal_rough = floatBitsToUint(m.textures.y);
    if (metal_rough != NO_TEXTURE) {
        vec4 t = eval_texture(metal_rough, uv, p);
        r.params.x = m.params.x * t.y;
        r.params.y = m.params.y * t.z;
    }
    uint emission = floatBitsToUint(m.textures.w);
    if (emission != NO_TEXTURE) {
        vec4 t = eval_texture(emission, uv, p);
        r.emission = vec4(vec3(m.emission) * vec3(t), m.emission.w);
    }
    return r;
}
