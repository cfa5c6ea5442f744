// Every material's BSDF: evaluation (f·|cos θi|), sampling and its pdf (solid angle),
// dispatched on the material type (a switch, no virtual calls). World-space vectors point
// away from the surface; `n` is the shading normal on the geometric front side. Reflective
// materials are two-sided (they flip n to the side of wo); glass uses the side of wo to
// know whether the ray enters (eta = ior) or leaves (eta = 1/ior).
// Textures are applied before (resolve_material), so a GpuMaterial here is plain numbers.
#ifndef LANTERN_SHARED_BSDF_H
#define LANTERN_SHARED_BSDF_H
#include "shared/math/fresnel.h"
#include "shared/math/microfacet.h"
#include "shared/math/sampling.h"
#include "shared/data/scene_data.h"
#include "shared/data/scene_features.h"

#include "shared/data/layered_materials.h"
#if LANTERN_LAYERED_MATERIALS
#include "shared/math/sheen_albedo.h"
#endif

SHARED_BEGIN

const uint BSDF_DELTA = 1u;        // a Dirac distribution: not for next-event estimation
const uint BSDF_TRANSMISSION = 2u; // went through the surface

struct BsdfSample {
    vec3 wi;
    float pdf;   // solid-angle density, or the discrete probability for a delta lobe
    vec3 weight; // f·|cos θi| / pdf
    uint flags;
};

INLINE uint material_type(GpuMaterial m) { return floatBitsToUint(m.base_color.w); }

// type == t, compiled out (false) where the scene has no material of type t.
INLINE bool material_is(uint type, uint t) { return SCENE_HAS_MATERIAL(t) && type == t; }

// Below this roughness glass is treated as perfectly smooth.
const float SMOOTH_ROUGHNESS = 0.02f;

INLINE bool material_is_delta(GpuMaterial m) {
    uint t = material_type(m);
    return material_is(t, MATERIAL_MIRROR) || (material_is(t, MATERIAL_GLASS) && m.params.x < SMOOTH_ROUGHNESS);
}

struct ShadingFrame {
    vec3 t;
    vec3 b;
    vec3 n;
};

INLINE ShadingFrame make_shading_frame(vec3 n) {
    ShadingFrame f;
    orthonormal_basis(n, f.t, f.b);
    f.n = n;
    return f;
}

INLINE vec3 frame_local(ShadingFrame f, vec3 w) { return vec3(dot(w, f.t), dot(w, f.b), dot(w, f.n)); }
INLINE vec3 frame_world(ShadingFrame f, vec3 l) { return l.x * f.t + l.y * f.b + l.z * f.n; }

// ---- Phong: kd/pi + ks (n+2)/(2 pi) cos^n(alpha), alpha between wi and wo's mirror ----

INLINE vec3 phong_kd(GpuMaterial m) { return vec3(m.base_color) * (1.0f - m.params2.z); }
INLINE vec3 phong_ks(GpuMaterial m) { return vec3(m.specular_color) * m.params2.z; }

INLINE float phong_specular_probability(GpuMaterial m) {
    float d = luminance(phong_kd(m));
    float s = luminance(phong_ks(m));
    return d + s > 0.0f ? s / (d + s) : 0.0f;
}

INLINE float phong_lobe_cos(vec3 lo, vec3 li) {
    vec3 r = vec3(-lo.x, -lo.y, lo.z);
    return max(dot(r, li), 0.0f);
}

INLINE vec3 phong_eval(GpuMaterial m, vec3 lo, vec3 li) {
    if (li.z <= 0.0f || lo.z <= 0.0f) return vec3(0.0f);
    float e = m.params2.y;
    vec3 f = phong_kd(m) * INV_PI + phong_ks(m) * ((e + 2.0f) / TWO_PI) * pow(phong_lobe_cos(lo, li), e);
    return f * li.z;
}

INLINE float phong_pdf(GpuMaterial m, vec3 lo, vec3 li) {
    if (li.z <= 0.0f || lo.z <= 0.0f) return 0.0f;
    float ps = phong_specular_probability(m);
    float e = m.params2.y;
    return (1.0f - ps) * li.z * INV_PI + ps * ((e + 1.0f) / TWO_PI) * pow(phong_lobe_cos(lo, li), e);
}

INLINE vec3 phong_sample_direction(GpuMaterial m, vec3 lo, vec3 u) {
    if (u.z < phong_specular_probability(m)) {
        float cos_a = pow(u.x, 1.0f / (m.params2.y + 1.0f));
        float sin_a = sqrt(max(0.0f, 1.0f - cos_a * cos_a));
        float phi = TWO_PI * u.y;
        vec3 r = vec3(-lo.x, -lo.y, lo.z);
        return to_world(vec3(sin_a * cos(phi), sin_a * sin(phi), cos_a), r);
    }
    return sample_cosine_hemisphere(vec2(u.x, u.y));
}

// ---- glTF metallic-roughness: GGX specular (Schlick) over a Lambertian base weighted by
// 1 - F(cos θo): what the specular layer reflects towards wo the base does not get, which
// keeps the directional albedo at most 1 at grazing angles (glTF's 1 - F(v·h) does not: it
// measured 1.19 at 85°). F mixes the metal's (F0 = base colour) and the dielectric's by
// metallic; the dielectric's F0 is ((ior - 1) / (ior + 1))² × KHR_materials_specular's
// colour (at most 1), its F0 and F90 scaled by the specular factor (0.04 and 1 by default).
// With layers (below): KHR_materials_sheen's sheen over that, and KHR_materials_clearcoat's
// coat over both. ----

INLINE vec3 metal_rough_dielectric_f0(GpuMaterial m) {
    float r = (m.params.z - 1.0f) / (m.params.z + 1.0f);
    return min(vec3(r * r) * vec3(m.specular_color), vec3(1.0f));
}

INLINE vec3 metal_rough_fresnel(GpuMaterial m, float cos_theta) {
    vec3 dielectric = m.specular_color.w * fresnel_schlick(metal_rough_dielectric_f0(m), cos_theta);
    return mix(dielectric, fresnel_schlick(vec3(m.base_color), cos_theta), m.params.y);
}

INLINE float metal_rough_specular_probability(GpuMaterial m, vec3 lo) {
    float s = luminance(metal_rough_fresnel(m, lo.z));
    float d = luminance(vec3(m.base_color)) * (1.0f - m.params.y) * (1.0f - s);
    if (d <= 0.0f) return 1.0f;
    if (s <= 0.0f) return 0.0f;
    return clamp(s / (s + d), 0.1f, 0.9f);
}

INLINE vec3 metal_rough_base_eval(GpuMaterial m, vec3 lo, vec3 li) {
    vec2 alpha = ggx_alpha(m.params.x, m.params2.x);
    vec3 h = normalize(lo + li);
    vec3 f = metal_rough_fresnel(m, dot(lo, h));
    vec3 spec = f * (ggx_d(h, alpha) * ggx_g2(lo, li, alpha) / (4.0f * lo.z * li.z));
    vec3 diff = (vec3(1.0f) - metal_rough_fresnel(m, lo.z)) * vec3(m.base_color) *
                ((1.0f - m.params.y) * INV_PI);
    return spec + diff;
}

INLINE float metal_rough_base_pdf(GpuMaterial m, vec3 lo, vec3 li) {
    vec2 alpha = ggx_alpha(m.params.x, m.params2.x);
    vec3 h = normalize(lo + li);
    float ps = metal_rough_specular_probability(m, lo);
    float spec = ggx_visible_pdf(lo, h, alpha) / (4.0f * dot(lo, h));
    return ps * spec + (1.0f - ps) * li.z * INV_PI;
}

INLINE vec3 metal_rough_base_sample(GpuMaterial m, vec3 lo, vec3 u) {
    if (u.z < metal_rough_specular_probability(m, lo)) {
        vec3 h = ggx_sample_visible(lo, ggx_alpha(m.params.x, m.params2.x), vec2(u.x, u.y));
        return reflect_direction(lo, h);
    }
    return sample_cosine_hemisphere(vec2(u.x, u.y));
}

#if LANTERN_LAYERED_MATERIALS
// ---- the layers: KHR_materials_clearcoat's coat (GGX, isotropic, F0 0.04 = ior 1.5) over
// KHR_materials_sheen's sheen (the Charlie distribution of Estevez and Kulla 2017 with
// Ashikhmin's visibility, as the extension defines it) over the base. What the coat does
// not reflect passes it twice, 1 - cc F(cos θ) each way; the sheen scales what is under it
// by min(1 - max(sheen) E(cos θo), 1 - max(sheen) E(cos θi)), E its directional albedo
// (shared/math/sheen_albedo.h: a fit of its quadrature), as the extension does. ----

INLINE float coat_fresnel(float cos_theta) { return fresnel_schlick(vec3(0.04f), cos_theta).x; }

INLINE float sheen_alpha(GpuMaterial m) {
    float r = max(m.sheen.w, 0.07f);
    return r * r;
}

INLINE float sheen_albedo_at(uint row, float mu) {
    vec4 c = sheen_albedo_row(row);
    return exp(c.x + mu * (c.y + mu * (c.z + mu * c.w)));
}

INLINE float sheen_albedo(float mu, float roughness) {
    float y = clamp(roughness, 0.0f, 1.0f) * float(SHEEN_TABLE_N - 1u);
    uint y0 = min(uint(y), SHEEN_TABLE_N - 2u);
    float m = clamp(mu, 0.0f, 1.0f);
    return mix(sheen_albedo_at(y0, m), sheen_albedo_at(y0 + 1u, m), y - float(y0));
}

INLINE float sheen_max(GpuMaterial m) { return max(max(m.sheen.x, m.sheen.y), m.sheen.z); }

// The sheen lobe (without cos θi).
INLINE vec3 sheen_eval(GpuMaterial m, vec3 lo, vec3 li) {
    float alpha = sheen_alpha(m);
    vec3 h = normalize(lo + li);
    float sin2 = max(0.0f, 1.0f - h.z * h.z);
    float d = (2.0f + 1.0f / alpha) * pow(sin2, 0.5f / alpha) * (0.5f * INV_PI);
    float v = 1.0f / (4.0f * (li.z + lo.z - li.z * lo.z));
    return vec3(m.sheen) * (d * v);
}

INLINE float sheen_scale(GpuMaterial m, vec3 lo, vec3 li) {
    float s = sheen_max(m);
    return max(0.0f, min(1.0f - s * sheen_albedo(lo.z, m.sheen.w), 1.0f - s * sheen_albedo(li.z, m.sheen.w)));
}

// The coat's lobe (without cos θi), in its own frame; zero below its horizon.
INLINE float coat_eval(GpuMaterial m, vec3 lo, vec3 li) {
    if (lo.z <= 0.0f || li.z <= 0.0f) return 0.0f;
    vec2 alpha = ggx_alpha(m.coat.y, 0.0f);
    vec3 h = normalize(lo + li);
    return m.coat.x * coat_fresnel(dot(lo, h)) * ggx_d(h, alpha) * ggx_g2(lo, li, alpha) /
           (4.0f * lo.z * li.z);
}

INLINE float coat_pdf(GpuMaterial m, vec3 lo, vec3 li) {
    if (lo.z <= 0.0f || li.z <= 0.0f) return 0.0f;
    vec2 alpha = ggx_alpha(m.coat.y, 0.0f);
    vec3 h = normalize(lo + li);
    return ggx_visible_pdf(lo, h, alpha) / (4.0f * dot(lo, h));
}

// What passes the coat one way at cos θ (its own frame): 1 - cc F(cos θ).
INLINE float coat_transmittance(GpuMaterial m, float cos_theta) {
    return 1.0f - m.coat.x * coat_fresnel(clamp(cos_theta, 0.0f, 1.0f));
}

// Lobe choice: the coat, the sheen (cosine-distributed), else the base.
INLINE float coat_probability(GpuMaterial m) { return 0.3f * clamp(m.coat.x, 0.0f, 1.0f); }
INLINE float sheen_probability(GpuMaterial m) {
    return 0.3f * clamp(sheen_max(m), 0.0f, 1.0f) * (1.0f - coat_probability(m));
}
#endif

// The coat's frame: from the shading point's coat normal (GpuMaterial.coat_normal, turned
// by `side` as the caller turned n), or the base's frame f when it has none.
INLINE ShadingFrame coat_frame(GpuMaterial m, ShadingFrame f, float side) {
#if LANTERN_LAYERED_MATERIALS
    if (m.coat_normal.w > 0.0f) return make_shading_frame(side * vec3(m.coat_normal));
#endif
    return f;
}

// lo, li: wo and wi in the base's frame; co, ci: in the coat's (the same without a coat
// normal of its own).
INLINE vec3 metal_rough_eval(GpuMaterial m, vec3 lo, vec3 li, vec3 co, vec3 ci) {
    if (li.z <= 0.0f || lo.z <= 0.0f) return vec3(0.0f);
    vec3 f = metal_rough_base_eval(m, lo, li);
#if LANTERN_LAYERED_MATERIALS
    f = sheen_eval(m, lo, li) + sheen_scale(m, lo, li) * f;
    return vec3(coat_eval(m, co, ci) * max(ci.z, 0.0f)) +
           (coat_transmittance(m, co.z) * coat_transmittance(m, ci.z) * li.z) * f;
#else
    return f * li.z;
#endif
}

INLINE float metal_rough_pdf(GpuMaterial m, vec3 lo, vec3 li, vec3 co, vec3 ci) {
    if (li.z <= 0.0f || lo.z <= 0.0f) return 0.0f;
    float pdf = metal_rough_base_pdf(m, lo, li);
#if LANTERN_LAYERED_MATERIALS
    float pc = coat_probability(m);
    float ps = sheen_probability(m);
    pdf = pc * coat_pdf(m, co, ci) + ps * li.z * INV_PI + (1.0f - pc - ps) * pdf;
#endif
    return pdf;
}

// wi in the base's frame f; the coat's lobe is sampled in its frame fc.
INLINE vec3 metal_rough_sample_direction(GpuMaterial m, ShadingFrame f, ShadingFrame fc, vec3 wo,
                                         vec3 lo, vec3 u) {
#if LANTERN_LAYERED_MATERIALS
    float pc = coat_probability(m);
    float ps = sheen_probability(m);
    if (u.z < pc) {
        bool own = m.coat_normal.w > 0.0f;
        vec3 co = own ? frame_local(fc, wo) : lo;
        if (co.z <= 0.0f) return vec3(0.0f, 0.0f, -1.0f); // absorbed: its pdf is 0
        vec3 h = ggx_sample_visible(co, ggx_alpha(m.coat.y, 0.0f), vec2(u.x, u.y));
        vec3 ci = reflect_direction(co, h);
        // Below the coat's horizon the lobe has no density (coat_pdf): absorbed, as it is
        // below the base's when the two frames are one.
        if (ci.z <= 0.0f) return vec3(0.0f, 0.0f, -1.0f);
        return own ? frame_local(f, frame_world(fc, ci)) : ci;
    }
    if (u.z < pc + ps) return sample_cosine_hemisphere(vec2(u.x, u.y));
    u.z = (u.z - pc - ps) / (1.0f - pc - ps);
#endif
    return metal_rough_base_sample(m, lo, u);
}

// ---- rough dielectric (Walter et al. 2007), in the local frame, either side ----

// The generalised half vector of lo and li, facing +z; false for a backfacing microfacet.
INLINE bool glass_half_vector(float ior, vec3 lo, vec3 li, OUT(vec3) wm, OUT(float) etap) {
    bool reflect = lo.z * li.z > 0.0f;
    etap = reflect ? 1.0f : (lo.z > 0.0f ? ior : 1.0f / ior);
    wm = li * etap + lo;
    if (li.z == 0.0f || lo.z == 0.0f || dot(wm, wm) == 0.0f) return false;
    wm = normalize(wm);
    if (wm.z < 0.0f) wm = -wm;
    return dot(wm, li) * li.z >= 0.0f && dot(wm, lo) * lo.z >= 0.0f;
}

INLINE float glass_fresnel(float ior, float cos_om) {
    return fresnel_dielectric(abs(cos_om), cos_om < 0.0f ? 1.0f / ior : ior);
}

INLINE vec3 rough_glass_eval(GpuMaterial m, vec3 lo, vec3 li) {
    vec3 wm;
    float etap;
    float ior = m.params.z;
    if (!glass_half_vector(ior, lo, li, wm, etap)) return vec3(0.0f);
    vec2 alpha = ggx_alpha(m.params.x, m.params2.x);
    float f = glass_fresnel(ior, dot(lo, wm));
    float dg = ggx_d(wm, alpha) * ggx_g2(lo, li, alpha);
    if (lo.z * li.z > 0.0f) return vec3(dg * f / (4.0f * abs(lo.z)));
    float denom = dot(li, wm) + dot(lo, wm) / etap;
    denom = denom * denom * li.z * lo.z;
    float ft = dg * (1.0f - f) * abs(dot(li, wm) * dot(lo, wm) / denom) / (etap * etap);
    return vec3(m.base_color) * (ft * abs(li.z));
}

INLINE float rough_glass_pdf(GpuMaterial m, vec3 lo, vec3 li) {
    vec3 wm;
    float etap;
    float ior = m.params.z;
    if (!glass_half_vector(ior, lo, li, wm, etap)) return 0.0f;
    vec2 alpha = ggx_alpha(m.params.x, m.params2.x);
    float f = glass_fresnel(ior, dot(lo, wm));
    float visible = ggx_visible_pdf(lo, wm, alpha);
    if (lo.z * li.z > 0.0f) return visible / (4.0f * abs(dot(lo, wm))) * f;
    float denom = dot(li, wm) + dot(lo, wm) / etap;
    return visible * abs(dot(li, wm)) / (denom * denom) * (1.0f - f);
}

INLINE bool rough_glass_sample_direction(GpuMaterial m, vec3 lo, vec3 u, OUT(vec3) li) {
    float ior = m.params.z;
    vec3 wm = ggx_sample_visible(lo, ggx_alpha(m.params.x, m.params2.x), vec2(u.x, u.y));
    float cos_om = dot(lo, wm);
    if (u.z < glass_fresnel(ior, cos_om)) {
        li = reflect_direction(lo, wm);
        return li.z * lo.z > 0.0f;
    }
    vec3 n_side = cos_om > 0.0f ? wm : -wm;
    if (!refract_direction(lo, n_side, cos_om > 0.0f ? ior : 1.0f / ior, li)) return false;
    return li.z * lo.z < 0.0f;
}

// ---- the interface ----

// -1 where a reflective material turns n towards wo, else 1.
INLINE float bsdf_side(uint type, vec3 n, vec3 wo) {
    return !material_is(type, MATERIAL_GLASS) && dot(n, wo) < 0.0f ? -1.0f : 1.0f;
}

INLINE vec3 bsdf_eval(GpuMaterial m, vec3 n, vec3 wo, vec3 wi) {
    uint type = material_type(m);
    if (material_is_delta(m) || material_is(type, MATERIAL_GOOCH)) return vec3(0.0f);
    float side = bsdf_side(type, n, wo);
    n = side * n;
    ShadingFrame f = make_shading_frame(n);
    vec3 lo = frame_local(f, wo);
    vec3 li = frame_local(f, wi);
    if (material_is(type, MATERIAL_PHONG)) return phong_eval(m, lo, li);
    if (material_is(type, MATERIAL_METAL_ROUGH)) {
        ShadingFrame fc = coat_frame(m, f, side);
        return metal_rough_eval(m, lo, li, frame_local(fc, wo), frame_local(fc, wi));
    }
    if (material_is(type, MATERIAL_GLASS)) return rough_glass_eval(m, lo, li);
    if (li.z <= 0.0f || lo.z <= 0.0f) return vec3(0.0f);
    return vec3(m.base_color) * (INV_PI * li.z);
}

INLINE float bsdf_pdf(GpuMaterial m, vec3 n, vec3 wo, vec3 wi) {
    uint type = material_type(m);
    if (material_is_delta(m) || material_is(type, MATERIAL_GOOCH)) return 0.0f;
    float side = bsdf_side(type, n, wo);
    n = side * n;
    ShadingFrame f = make_shading_frame(n);
    vec3 lo = frame_local(f, wo);
    vec3 li = frame_local(f, wi);
    if (material_is(type, MATERIAL_PHONG)) return phong_pdf(m, lo, li);
    if (material_is(type, MATERIAL_METAL_ROUGH)) {
        ShadingFrame fc = coat_frame(m, f, side);
        return metal_rough_pdf(m, lo, li, frame_local(fc, wo), frame_local(fc, wi));
    }
    if (material_is(type, MATERIAL_GLASS)) return rough_glass_pdf(m, lo, li);
    if (li.z <= 0.0f || lo.z <= 0.0f) return 0.0f;
    return li.z * INV_PI;
}

// Draws wi from u in [0,1)^3; false when the sample is absorbed (below the surface, TIR
// through a rough interface, ...).
INLINE bool bsdf_sample(GpuMaterial m, vec3 n, vec3 wo, vec3 u, OUT(BsdfSample) s) {
    uint type = material_type(m);
    s.flags = 0u;
    s.pdf = 0.0f;
    s.weight = vec3(0.0f);
    s.wi = vec3(0.0f);
    if (material_is(type, MATERIAL_GOOCH)) return false;
    float side = bsdf_side(type, n, wo);
    n = side * n;
    ShadingFrame f = make_shading_frame(n);
    vec3 lo = frame_local(f, wo);
    if (material_is(type, MATERIAL_MIRROR)) {
        if (lo.z <= 0.0f) return false;
        s.wi = frame_world(f, vec3(-lo.x, -lo.y, lo.z));
        s.pdf = 1.0f;
        s.weight = vec3(m.base_color);
        s.flags = BSDF_DELTA;
        return true;
    }
    if (material_is(type, MATERIAL_GLASS) && m.params.x < SMOOTH_ROUGHNESS) {
        float eta = lo.z > 0.0f ? m.params.z : 1.0f / m.params.z;
        vec3 side = vec3(0.0f, 0.0f, lo.z > 0.0f ? 1.0f : -1.0f);
        float fr = fresnel_dielectric(abs(lo.z), eta);
        vec3 lt;
        if (u.z < fr || !refract_direction(lo, side, eta, lt)) {
            s.wi = frame_world(f, vec3(-lo.x, -lo.y, lo.z));
            s.pdf = fr;
            s.weight = vec3(1.0f);
            s.flags = BSDF_DELTA;
            return true;
        }
        s.wi = frame_world(f, lt);
        s.pdf = 1.0f - fr;
        s.weight = vec3(m.base_color) / (eta * eta);
        s.flags = BSDF_DELTA | BSDF_TRANSMISSION;
        return true;
    }
    vec3 li;
    if (material_is(type, MATERIAL_GLASS)) {
        if (!rough_glass_sample_direction(m, lo, u, li)) return false;
    } else if (material_is(type, MATERIAL_PHONG)) {
        li = phong_sample_direction(m, lo, u);
    } else if (material_is(type, MATERIAL_METAL_ROUGH)) {
        li = metal_rough_sample_direction(m, f, coat_frame(m, f, side), wo, lo, u);
    } else {
        li = sample_cosine_hemisphere(vec2(u.x, u.y));
    }
    s.wi = normalize(frame_world(f, li));
    s.pdf = bsdf_pdf(m, n, wo, s.wi);
    if (!(s.pdf > 0.0f)) return false;
    s.weight = bsdf_eval(m, n, wo, s.wi) / s.pdf;
    if (lo.z * dot(s.wi, n) < 0.0f) s.flags = BSDF_TRANSMISSION;
    return true;
}

// The notes' Gooch shading: cool-to-warm by the lighting term, plus a highlight. `l` is
// the unit direction to the light.
INLINE vec3 gooch_shade(GpuMaterial m, vec3 n, vec3 wo, vec3 l) {
    if (dot(n, wo) < 0.0f) n = -n;
    vec3 base = vec3(m.base_color);
    vec3 kcool = min(vec3(m.gooch_cool) + m.gooch_cool.w * base, vec3(1.0f));
    vec3 kwarm = min(vec3(m.gooch_warm) + m.gooch_warm.w * base, vec3(1.0f));
    vec3 k = mix(kcool, kwarm, 0.5f * (1.0f + dot(n, l)));
    float spec = pow(max(dot(reflect_direction(l, n), wo), 0.0f), 32.0f);
    return min(k + vec3(spec), vec3(1.0f));
}

// What the albedo AOV records.
INLINE vec3 material_albedo(GpuMaterial m) { return vec3(m.base_color); }

SHARED_END
#endif
