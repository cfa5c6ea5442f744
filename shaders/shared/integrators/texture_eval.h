// Textures and the surface attributes shading needs beyond the hit: texture lookups (images
// through their samplers: uv transform, wrap modes, bilinear or nearest; the procedural
// patterns of shared/math/noise.h), the interpolated shading normal and texture coordinates
// of a hit, normal mapping, and a material with its textures applied, so that the BSDF code
// never sees a texture.
//
// Also the alpha test of glTF's alphaMode (alpha_passes), which the traversals call.
//
// Included INSIDE a kernel context (like path_integrator.h; no include guard in C++, where
// each context struct includes it), which must provide the arrays textures[] (GpuTexture),
// texels[] (vec4), shading[] (GpuTriangleShading, by global primitive id) and materials[],
// and must have included shared/math/noise.h, shared/math/sampling.h, shared/math/rng.h and
// shared/data/scene_data.h before the context. (In GLSL the context is the file itself, so
// the headers are included here too; their guards keep them single, and this file's guard
// lets both the traversal, for the alpha test, and the kernel include it.)
#if defined(__cplusplus) || !defined(LANTERN_TEXTURE_EVAL_GLSL)
#ifndef __cplusplus
#define LANTERN_TEXTURE_EVAL_GLSL
#include "shared/math/noise.h"
#include "shared/math/voronoi.h"
#include "shared/math/rng.h"
#include "shared/math/sampling.h"
#include "shared/data/scene_data.h"
#endif

#include "shared/integrators/instance.h" // (context-included with this file)
#include "shared/data/layered_materials.h"
#include "shared/data/scene_features.h"

// A texture slot that names a texture (compiled out where the scene has no textures).
INLINE bool textured(uint id) { return SCENE_TEXTURE_KINDS != 0u && id != NO_TEXTURE; }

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

// Width, height and first texel of mip level k of image t. Level 0 is the image; each next
// level is half the size (rounded down, at least 1) and follows the one before in texels[]
// (engine/render/flat_scene.cpp builds them, each texel the box-filtered area of the level
// above it).
INLINE uvec3 mip_level(GpuTexture t, uint k) {
    uint w = floatBitsToUint(t.info.z);
    uint h = floatBitsToUint(t.info.w);
    uint first = floatBitsToUint(t.info.y);
    for (uint i = 0u; i < k; ++i) {
        first += w * h;
        w = max(w / 2u, 1u);
        h = max(h / 2u, 1u);
    }
    return uvec3(w, h, first);
}

// Level `level` at st (already reduced to its wrap mode's period) bilinearly between texel
// centres (texel (i, j) centred at ((i + 0.5) / width, (j + 0.5) / height)), or from the
// nearest texel, the texel indices wrapped per axis.
INLINE vec4 image_level_sample(uvec3 level, vec2 st, uint sampler_bits) {
    uint wrap_u = sampler_bits & 3u;
    uint wrap_v = (sampler_bits >> 2u) & 3u;
    int iw = int(level.x);
    int ih = int(level.y);
    if ((sampler_bits & TEXTURE_SAMPLER_NEAREST) != 0u) {
        uint x = wrap_texel_index(int(floor(st.x * float(level.x))), iw, wrap_u);
        uint y = wrap_texel_index(int(floor(st.y * float(level.y))), ih, wrap_v);
        return texels[level.z + y * level.x + x];
    }
    float x = st.x * float(level.x) - 0.5f;
    float y = st.y * float(level.y) - 0.5f;
    float fx = floor(x);
    float fy = floor(y);
    float ax = x - fx;
    float ay = y - fy;
    uint x0 = wrap_texel_index(int(fx), iw, wrap_u);
    uint x1 = wrap_texel_index(int(fx) + 1, iw, wrap_u);
    uint y0 = wrap_texel_index(int(fy), ih, wrap_v);
    uint y1 = wrap_texel_index(int(fy) + 1, ih, wrap_v);
    vec4 top = mix(texels[level.z + y0 * level.x + x0], texels[level.z + y0 * level.x + x1], ax);
    vec4 bottom =
        mix(texels[level.z + y1 * level.x + x0], texels[level.z + y1 * level.x + x1], ax);
    return mix(top, bottom, ay);
}

// An image at uv through its sampler: uv mapped by the texture's uv transform, wrapped, and
// read from its mip-maps (the notes' "preventing aliasing in texture reads") for a filter
// footprint `footprint` wide in uv units: trilinearly, between the two levels whose texels
// are nearest the footprint's size (level log2(footprint in texels of level 0)). A footprint
// of 0, an image without mip-maps (they are built for linear filtering only) or one smaller
// than a texel reads level 0 bilinearly (or its nearest texel).
INLINE vec4 image_sample_filtered(GpuTexture t, vec2 uv, float footprint) {
    uint w = floatBitsToUint(t.info.z);
    uint h = floatBitsToUint(t.info.w);
    if (w == 0u || h == 0u) return vec4(1.0f);
    vec2 st = vec2(t.color_a.x * uv.x + t.color_a.z * uv.y + t.color_b.x,
                   t.color_a.y * uv.x + t.color_a.w * uv.y + t.color_b.y);
    uint sampler_bits = floatBitsToUint(t.color_b.z);
    st = vec2(reduce_texture_coordinate(st.x, sampler_bits & 3u),
              reduce_texture_coordinate(st.y, (sampler_bits >> 2u) & 3u));
    uint levels = 1u + ((sampler_bits >> TEXTURE_SAMPLER_LEVELS_SHIFT) & 31u);
    // The footprint in texels of level 0: the transform scales uv areas by |det|.
    float det = abs(t.color_a.x * t.color_a.w - t.color_a.z * t.color_a.y);
    float texels_wide = footprint * sqrt(det * float(w) * float(h));
    if (levels == 1u || !(texels_wide > 1.0f)) return image_level_sample(mip_level(t, 0u), st, sampler_bits);
    float lod = min(log2(texels_wide), float(levels - 1u));
    uint k = min(uint(lod), levels - 1u);
    float frac = lod - float(k);
    vec4 a = image_level_sample(mip_level(t, k), st, sampler_bits);
    if (k + 1u >= levels || frac <= 0.0f) return a;
    return mix(a, image_level_sample(mip_level(t, k + 1u), st, sampler_bits), frac);
}

// An image at uv through its sampler, unfiltered: its level 0.
INLINE vec4 image_sample(GpuTexture t, vec2 uv) { return image_sample_filtered(t, uv, 0.0f); }

// Texture `id` at texture coordinates uv and world position p (the volumetric patterns,
// Perlin noise, wood and Voronoi cells, read p; the others uv); images filtered for a footprint that many
// uv units wide (image_sample_filtered), the patterns unfiltered.
INLINE vec4 eval_texture_footprint(uint id, vec2 uv, vec3 p, float footprint) {
    GpuTexture t = textures[id];
    uint kind = floatBitsToUint(t.info.x);
    vec3 a = vec3(t.color_a);
    vec3 b = vec3(t.color_b);
    float scale = t.color_a.w;
    float param = t.color_b.w;
    if (SCENE_HAS_TEXTURE_KIND(TEXTURE_IMAGE) && kind == TEXTURE_IMAGE) return image_sample_filtered(t, uv, footprint);
    if (SCENE_HAS_TEXTURE_KIND(TEXTURE_BRICK) && kind == TEXTURE_BRICK) return vec4(mix(a, b, brick_mortar(uv, scale, param)), 1.0f);
    if (SCENE_HAS_TEXTURE_KIND(TEXTURE_CHECKER) && kind == TEXTURE_CHECKER) return vec4(mix(a, b, checker(uv, scale)), 1.0f);
    if (SCENE_HAS_TEXTURE_KIND(TEXTURE_PERLIN) && kind == TEXTURE_PERLIN) {
        float n = fractal_noise(p * scale, param);
        return vec4(mix(a, b, clamp(0.5f + 0.5f * n, 0.0f, 1.0f)), 1.0f);
    }
    if (SCENE_HAS_TEXTURE_KIND(TEXTURE_WOOD) && kind == TEXTURE_WOOD) return vec4(mix(a, b, wood_rings(p * scale, param)), 1.0f);
    if (SCENE_HAS_TEXTURE_KIND(TEXTURE_VORONOI) && kind == TEXTURE_VORONOI)
        return vec4(voronoi_texture(p * scale, uint(param), a, b), 1.0f);
    return vec4(1.0f);
}

INLINE vec4 eval_texture(uint id, vec2 uv, vec3 p) { return eval_texture_footprint(id, uv, p, 0.0f); }

// A hit's texture coordinates: xy TEXCOORD_0, zw TEXCOORD_1, and the width of its filter
// footprint in the units of each set (0: unfiltered).
struct TexCoords {
    vec4 uvs;
    vec2 footprint;
};

INLINE TexCoords unfiltered_texcoords(vec4 uvs) {
    TexCoords c;
    c.uvs = uvs;
    c.footprint = vec2(0.0f);
    return c;
}

// Texture `id` at a hit's texture coordinates (an image reads the set its sampler names,
// the patterns the first) and world position p.
// The coordinate set texture `id` reads: 1 for an image whose sampler asks for TEXCOORD_1.
INLINE uint texture_uv_set(uint id) {
    GpuTexture t = textures[id];
    return floatBitsToUint(t.info.x) == TEXTURE_IMAGE &&
                   (floatBitsToUint(t.color_b.z) & TEXTURE_SAMPLER_UV1) != 0u
               ? 1u
               : 0u;
}

INLINE vec4 eval_texture_at(uint id, TexCoords c, vec3 p) {
    return texture_uv_set(id) == 1u ? eval_texture_footprint(id, vec2(c.uvs.z, c.uvs.w), p, c.footprint.y)
                  : eval_texture_footprint(id, vec2(c.uvs.x, c.uvs.y), p, c.footprint.x);
}

// Spherical coordinates of a unit direction from a sphere's centre, in the environment
// map's convention: u = 0.5 + atan2(d.x, -d.z) / 2π, v = acos(d.y) / π.
INLINE vec2 sphere_uv(vec3 d) {
    return vec2(0.5f + atan(d.x, -d.z) * (0.5f * INV_PI), acos(clamp(d.y, -1.0f, 1.0f)) * INV_PI);
}

// The texture coordinates of a triangle's three corners in set 0 (TEXCOORD_0) or 1: its
// mesh's, or (0,0), (1,0), (0,1) when it has none (so uv are then the barycentric weights).
// Set 1 of a mesh without TEXCOORD_1 is its set 0.
INLINE void triangle_uv_set(uint global_id, uint set, OUT(vec2) t0, OUT(vec2) t1,
                            OUT(vec2) t2) {
    GpuTriangleShading s = shading[global_id];
    uint flags = floatBitsToUint(s.uv.w);
    if (set == 1u && (flags & SHADING_EXTRAS) != 0u) {
        uint e = flags >> SHADING_EXTRAS_SHIFT;
        vec4 a = shading[e].uv;
        vec4 b = shading[e + 1u].n0_u0;
        t0 = vec2(a.x, a.y);
        t1 = vec2(a.z, a.w);
        t2 = vec2(b.x, b.y);
    } else if ((flags & SHADING_UVS) != 0u) {
        t0 = vec2(s.n0_u0.w, s.n1_v0.w);
        t1 = vec2(s.n2_u1.w, s.uv.x);
        t2 = vec2(s.uv.y, s.uv.z);
    } else {
        t0 = vec2(0.0f, 0.0f);
        t1 = vec2(1.0f, 0.0f);
        t2 = vec2(0.0f, 1.0f);
    }
}

// A triangle's texture coordinates (xy: set 0, zw: set 1) and vertex colour (white without
// COLOR_0) at barycentric weights (u, v) of vertices 1 and 2.
INLINE void triangle_texcoords(uint global_id, float u, float v, OUT(vec4) uvs, OUT(vec4) color) {
    float w = 1.0f - u - v;
    vec2 t0;
    vec2 t1;
    vec2 t2;
    triangle_uv_set(global_id, 0u, t0, t1, t2);
    vec2 uv0 = w * t0 + u * t1 + v * t2;
    color = vec4(1.0f);
    uint flags = floatBitsToUint(shading[global_id].uv.w);
    if ((flags & SHADING_EXTRAS) != 0u) {
        uint e = flags >> SHADING_EXTRAS_SHIFT;
        GpuTriangleShading a = shading[e];
        color = w * a.n0_u0 + u * a.n1_v0 + v * a.n2_u1;
        triangle_uv_set(global_id, 1u, t0, t1, t2);
        vec2 uv1 = w * t0 + u * t1 + v * t2;
        uvs = vec4(uv0.x, uv0.y, uv1.x, uv1.y);
    } else {
        uvs = vec4(uv0.x, uv0.y, uv0.x, uv0.y);
    }
}

// The centre of a sphere's, an SDF object's or a CSG shape's spherical texture coordinates:
// the sphere's centre, the centre of the object's box (an SDF has no parametrisation of its own; a
// sphere centred in its box gets exactly the analytic sphere's coordinates).
INLINE vec3 spherical_centre(GpuPrimitive prim) {
    return prim_hit_carries_surface(prim) ? 0.5f * (vec3(prim.p0) + vec3(prim.p1)) : vec3(prim.p0);
}

// The shading normal, texture coordinates (xy: TEXCOORD_0, zw: TEXCOORD_1) and vertex
// colour at a hit with barycentric weights (u, v) of vertices 1 and 2 (for spheres and SDF
// objects u, v are unused). The shading normal is the interpolated vertex normal where the
// mesh has them, turned to the side of geo_normal; else geo_normal. Spheres and SDF objects
// get spherical coordinates about spherical_centre in both sets, and white.
INLINE void surface_attributes(GpuPrimitive prim, uint global_id, vec3 position, vec3 geo_normal,
                               float u, float v, OUT(vec3) shading_normal, OUT(vec4) uvs,
                               OUT(vec4) color) {
    shading_normal = geo_normal;
    if (prim_kind(prim) == PRIM_SPHERE || prim_hit_carries_surface(prim)) {
        vec3 d = position - spherical_centre(prim);
        float len = length(d);
        vec2 uv = sphere_uv(len > 0.0f ? d / len : geo_normal);
        uvs = vec4(uv.x, uv.y, uv.x, uv.y);
        color = vec4(1.0f);
        return;
    }
    triangle_texcoords(global_id, u, v, uvs, color);
    GpuTriangleShading s = shading[global_id];
    if ((floatBitsToUint(s.uv.w) & SHADING_NORMALS) != 0u) {
        float w = 1.0f - u - v;
        vec3 n = w * vec3(s.n0_u0) + u * vec3(s.n1_v0) + v * vec3(s.n2_u1);
        if (prim_instance(prim) != 0u) n = instance_normal_to_world(prim_instance(prim) - 1u, n);
        float len = length(n);
        // Opposite vertex normals can cancel; the geometric normal is the safe answer.
        if (len > 1e-6f) shading_normal = dot(n, geo_normal) < 0.0f ? -n / len : n / len;
    }
}

// The width, in uv units of each set (x: TEXCOORD_0, y: TEXCOORD_1), of a ray cone `width`
// wide (world units) where it meets a primitive along dir with geometric normal
// geo_normal at p: the cone's footprint on the surface (width / |cos|, the long axis of its
// ellipse, so that isotropic filtering never undersamples; after Akenine-Möller et al.,
// "Texture level of detail strategies for real-time ray tracing", 2019) times the uv
// length per world length, sqrt(uv area / world area) of the triangle (for spheres and SDF
// objects, whose uv covers 1 over 4π r², sqrt(1 / 4π r²)). A width of 0 gives 0.
INLINE vec2 texcoord_footprint(GpuPrimitive prim, uint global_id, vec3 p, vec3 geo_normal,
                               vec3 dir, float width) {
    if (!(width > 0.0f)) return vec2(0.0f);
    float along = width / max(abs(dot(dir, geo_normal)), 1e-3f);
    if (prim_kind(prim) == PRIM_SPHERE || prim_hit_carries_surface(prim)) {
        float r = length(p - spherical_centre(prim));
        float s = r > 0.0f ? along / (sqrt(4.0f * PI) * r) : 0.0f;
        return vec2(s, s);
    }
    float world = length(cross(vec3(prim.p1) - vec3(prim.p0), vec3(prim.p2) - vec3(prim.p0)));
    if (!(world > 0.0f)) return vec2(0.0f);
    vec2 out_scale = vec2(0.0f);
    for (uint set = 0u; set < 2u; ++set) {
        vec2 t0;
        vec2 t1;
        vec2 t2;
        triangle_uv_set(global_id, set, t0, t1, t2);
        vec2 d1 = t1 - t0;
        vec2 d2 = t2 - t0;
        float uv_area = abs(d1.x * d2.y - d1.y * d2.x);
        float s = along * sqrt(uv_area / world);
        if (set == 0u)
            out_scale.x = s;
        else
            out_scale.y = s;
    }
    return out_scale;
}

// dP/du and dP/dv, for the texture coordinates of `set`, at a point p of a primitive; false
// where they are undefined (a triangle whose texture coordinates have no area, a sphere's
// poles). An SDF object's are those of the sphere about its box centre through p (its
// spherical uv).
INLINE bool surface_derivatives(GpuPrimitive prim, uint global_id, uint set, vec3 p,
                                OUT(vec3) dpdu, OUT(vec3) dpdv) {
    dpdu = vec3(0.0f);
    dpdv = vec3(0.0f);
    if (prim_kind(prim) == PRIM_SPHERE || prim_hit_carries_surface(prim)) {
        vec3 d = p - spherical_centre(prim);
        // u grows with the angle atan2(d.x, -d.z) about +Y; v grows from +Y downwards.
        dpdu = vec3(-d.z, 0.0f, d.x);
        dpdv = cross(d, dpdu);
        return dot(dpdu, dpdu) > 1e-12f * dot(d, d);
    }
    vec2 t0;
    vec2 t1;
    vec2 t2;
    triangle_uv_set(global_id, set, t0, t1, t2);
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

// Normal map `id` (NO_TEXTURE: none) applied to shading_normal: the texel's rgb in [0, 1] is
// a tangent-space normal 2·rgb − 1, its x and y multiplied by `scale` (as glTF does). The tangent is dP/du (of the coordinates the map reads, after its uv transform, so
// that a rotated map tilts along the image's turned axes) made orthogonal to the normal; the
// map's +y points towards decreasing v (up in the image, glTF's convention), whatever the
// handedness of the uvs.
INLINE vec3 apply_normal_texture(uint id, float scale, vec3 shading_normal, GpuPrimitive prim,
                                 uint global_id, TexCoords uvs, vec3 p) {
    if (!textured(id)) return shading_normal;
    vec3 c = vec3(eval_texture_at(id, uvs, p));
    uint set = texture_uv_set(id);
    vec3 n = shading_normal;
    vec3 dpdu;
    vec3 dpdv;
    vec3 t = vec3(0.0f);
    vec3 b = vec3(0.0f);
    bool frame = surface_derivatives(prim, global_id, set, p, dpdu, dpdv);
    // An image read through a uv transform (KHR_texture_transform) tilts along the image's
    // axes: the derivatives by the transformed coordinates, dP/duv' = dP/duv · M^-1.
    if (frame && floatBitsToUint(textures[id].info.x) == TEXTURE_IMAGE) {
        vec4 mt = textures[id].color_a; // M column-major: (m00, m10, m01, m11)
        float det = mt.x * mt.w - mt.z * mt.y;
        if (abs(det) > 1e-12f) {
            vec3 du = (mt.w * dpdu - mt.y * dpdv) / det;
            vec3 dv = (mt.x * dpdv - mt.z * dpdu) / det;
            dpdu = du;
            dpdv = dv;
        }
    }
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

// The material's normal map (its scale in params2.w).
INLINE vec3 apply_normal_map(GpuMaterial m, vec3 shading_normal, GpuPrimitive prim, uint global_id,
                             TexCoords uvs, vec3 p) {
    return apply_normal_texture(floatBitsToUint(m.textures.z), m.params2.w, shading_normal, prim,
                                global_id, uvs, p);
}

#if LANTERN_LAYERED_MATERIALS
// The coat's normal map (KHR_materials_clearcoat's clearcoatNormalTexture; its scale in
// coat.z).
INLINE uint coat_normal_texture(GpuMaterial m) { return floatBitsToUint(m.layer_textures.z); }

// The layers' six factor textures, k = 0..5: clearcoat, clearcoat roughness, specular,
// specular colour, sheen colour, sheen roughness.
INLINE uint layer_texture(GpuMaterial m, uint k) {
    if (k == 0u) return floatBitsToUint(m.layer_textures.x);
    if (k == 1u) return floatBitsToUint(m.layer_textures.y);
    if (k == 2u) return floatBitsToUint(m.layer_textures.w);
    if (k == 3u) return floatBitsToUint(m.layer_textures2.x);
    if (k == 4u) return floatBitsToUint(m.layer_textures2.y);
    return floatBitsToUint(m.layer_textures2.z);
}
#endif

// The material with its textures applied: base colour × texture rgb × vertex colour rgb;
// glTF metallic-roughness: roughness × G, metallic × B; emission × emission texture rgb;
// with layers, each layer's factors × their textures' channels (Material in
// engine/scene/scene.h names them). The normal maps are left to apply_normal_texture
// (shading_point_filtered applies the base's and the coat's).
INLINE GpuMaterial resolve_material(GpuMaterial m, TexCoords uvs, vec4 color, vec3 p) {
    GpuMaterial r = m;
    vec3 base_rgb = vec3(m.base_color) * vec3(color);
    uint base = floatBitsToUint(m.textures.x);
    if (textured(base)) base_rgb *= vec3(eval_texture_at(base, uvs, p));
    r.base_color = vec4(base_rgb.x, base_rgb.y, base_rgb.z, m.base_color.w);
    uint metal_rough = floatBitsToUint(m.textures.y);
    if (textured(metal_rough)) {
        vec4 t = eval_texture_at(metal_rough, uvs, p);
        r.params.x = m.params.x * t.y;
        r.params.y = m.params.y * t.z;
    }
    uint emission = floatBitsToUint(m.textures.w);
    if (textured(emission)) {
        vec4 t = eval_texture_at(emission, uvs, p);
        r.emission = vec4(vec3(m.emission) * vec3(t), m.emission.w);
    }
#if LANTERN_LAYERED_MATERIALS
    // One lookup for all six, in a loop: lavapipe's compile time grows with every inlined
    // copy of the texture code (six copies took its compiler minutes).
    for (uint k = 0u; k < 6u; ++k) {
        uint id = layer_texture(m, k);
        if (!textured(id)) continue;
        vec4 t = eval_texture_at(id, uvs, p);
        if (k == 0u) {
            r.coat.x *= t.x;
        } else if (k == 1u) {
            r.coat.y *= t.y;
        } else if (k == 2u) {
            r.specular_color.w *= t.w;
        } else if (k == 3u) {
            r.specular_color = vec4(r.specular_color.x * t.x, r.specular_color.y * t.y,
                                    r.specular_color.z * t.z, r.specular_color.w);
        } else if (k == 4u) {
            r.sheen = vec4(r.sheen.x * t.x, r.sheen.y * t.y, r.sheen.z * t.z, r.sheen.w);
        } else {
            r.sheen.w *= t.w;
        }
    }
#endif
    return r;
}

// A material's alpha at a point: its factor × the base colour texture's alpha × the vertex
// colour's alpha.
INLINE float surface_alpha(GpuMaterial m, TexCoords uvs, vec4 color, vec3 p) {
    float a = m.alpha.x * color.w;
    uint base = floatBitsToUint(m.textures.x);
    if (textured(base)) a *= eval_texture_at(base, uvs, p).w;
    return a;
}

// Whether a ray travelling along dir that meets alpha-tested triangle `prim` at barycentric
// weights (u, v) hits it. MASK: where alpha >= the cutoff. BLEND: with probability alpha,
// decided by a hash of the primitive, the hit's place on it and the ray's direction, each
// quantised to 1/4096 (hashed stochastic transparency): a decision the same wherever the two
// backends' hits differ only by rounding, and independent between the rays of different
// samples, which meet the surface at other places or from other directions.
INLINE bool alpha_passes(GpuPrimitive prim, float u, float v, vec3 dir) {
    GpuMaterial m = materials[prim_material(prim)];
    uint mode = floatBitsToUint(m.alpha.z);
    if (mode == ALPHA_OPAQUE) return true;
    uint id = prim_global_id(prim);
    vec4 uvs;
    vec4 color;
    triangle_texcoords(id, u, v, uvs, color);
    vec3 p = (1.0f - u - v) * vec3(prim.p0) + u * vec3(prim.p1) + v * vec3(prim.p2);
    float a = surface_alpha(m, unfiltered_texcoords(uvs), color, p);
    if (mode == ALPHA_MASK) return a >= m.alpha.y;
    uint h = hash_combine(mix_bits(id), uint(clamp(u, 0.0f, 1.0f) * 4096.0f));
    h = hash_combine(h, uint(clamp(v, 0.0f, 1.0f) * 4096.0f));
    h = hash_combine(h, uint((clamp(dir.x, -1.0f, 1.0f) + 1.0f) * 2048.0f));
    h = hash_combine(h, uint((clamp(dir.y, -1.0f, 1.0f) + 1.0f) * 2048.0f));
    h = hash_combine(h, uint((clamp(dir.z, -1.0f, 1.0f) + 1.0f) * 2048.0f));
    return bits_to_unit_float(h) < a;
}
#endif
