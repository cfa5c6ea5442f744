// The environment: a constant background, or an equirectangular map (+Y up;
// u = 0.5 + atan2(d.x, -d.z) / 2π, v = acos(d.y) / π) importance-sampled by texel
// (luminance + floor) × sin θ through the tables in env_cdf (built by
// engine/render/environment_cdf).
//
// Table layout (W × H texels): env_cdf[0 .. H] the marginal CDF over rows; then for each
// row y, W + 1 entries of its conditional CDF at (H + 1) + y (W + 1); at (H + 1) + H (W + 1)
// the mean of (luminance + floor) × sin θ over the texels (the normaliser), and after it the
// floor: a hundredth of the map's mean luminance.
//
// Context-included (no include guard), like path_integrator.h: reads frame, textures[],
// texels[] and env_cdf[].

#include "shared/data/scene_features.h"

INLINE vec2 environment_uv(vec3 d) {
    return vec2(0.5f + atan(d.x, -d.z) * (0.5f * INV_PI), acos(clamp(d.y, -1.0f, 1.0f)) * INV_PI);
}

INLINE vec3 environment_direction(vec2 uv) {
    float phi = (uv.x - 0.5f) * TWO_PI;
    float theta = uv.y * PI;
    float s = sin(theta);
    return vec3(s * sin(phi), cos(theta), -s * cos(phi));
}

INLINE bool environment_has_map() {
    return SCENE_ENVIRONMENT_MAP != 0 && floatBitsToUint(frame.environment.x) != NO_TEXTURE;
}

INLINE uvec2 environment_size() {
    return uvec2(floatBitsToUint(frame.environment.z), floatBitsToUint(frame.environment.w));
}

INLINE vec3 environment_texel(uint x, uint y) {
    GpuTexture t = textures[floatBitsToUint(frame.environment.x)];
    uint width = floatBitsToUint(t.info.z);
    return vec3(texels[floatBitsToUint(t.info.y) + y * width + x]);
}

INLINE uvec2 environment_texel_of(vec2 uv) {
    uvec2 size = environment_size();
    uint x = min(uint(max(uv.x, 0.0f) * float(size.x)), size.x - 1u);
    uint y = min(uint(max(uv.y, 0.0f) * float(size.y)), size.y - 1u);
    return uvec2(x, y);
}

// Radiance arriving from direction d: the texels interpolated bilinearly between their
// centres, wrapping around in u and clamped at the poles in v.
INLINE vec3 environment_radiance(vec3 d) {
    if (!environment_has_map()) return vec3(frame.background);
    vec2 uv = environment_uv(d);
    uvec2 size = environment_size();
    vec2 p = uv * vec2(size) - vec2(0.5f);
    vec2 p0 = floor(p);
    vec2 f = p - p0;
    int w = int(size.x);
    int h = int(size.y);
    uint x0 = uint(((int(p0.x) % w) + w) % w);
    uint x1 = (x0 + 1u) % size.x;
    uint y0 = uint(clamp(int(p0.y), 0, h - 1));
    uint y1 = uint(clamp(int(p0.y) + 1, 0, h - 1));
    vec3 top = mix(environment_texel(x0, y0), environment_texel(x1, y0), f.x);
    vec3 bottom = mix(environment_texel(x0, y1), environment_texel(x1, y1), f.x);
    return mix(top, bottom, f.y) * frame.environment.y;
}

INLINE float environment_normaliser() {
    uvec2 size = environment_size();
    return env_cdf[(size.y + 1u) + size.y * (size.x + 1u)];
}

// The luminance added to every texel's in the sampling density, so that it is positive
// wherever the interpolated radiance can be (next to a bright texel, say).
INLINE float environment_density_floor() {
    uvec2 size = environment_size();
    return env_cdf[(size.y + 1u) + size.y * (size.x + 1u) + 1u];
}

// Solid-angle density of sample_environment: piecewise constant per texel, in proportion
// to (luminance + floor) × sin θ; 0 for a constant background (not sampled).
INLINE float environment_pdf(vec3 d) {
    if (!environment_has_map()) return 0.0f;
    vec2 uv = environment_uv(d);
    float s = sin(uv.y * PI);
    float total = environment_normaliser();
    if (s <= 0.0f || total <= 0.0f) return 0.0f;
    uvec2 t = environment_texel_of(uv);
    float theta_c = (float(t.y) + 0.5f) / float(environment_size().y) * PI;
    float f = (luminance(environment_texel(t.x, t.y)) + environment_density_floor()) * sin(theta_c);
    return (f / total) / (2.0f * PI * PI * s);
}

// Index i with cdf[base + i] <= u < cdf[base + i + 1], i in [0, n).
INLINE uint environment_find(uint base, uint n, float u) {
    uint lo = 0u;
    uint hi = n - 1u;
    while (lo < hi) {
        uint mid = (lo + hi + 1u) / 2u;
        if (env_cdf[base + mid] <= u)
            lo = mid;
        else
            hi = mid - 1u;
    }
    return lo;
}

INLINE bool sample_environment(vec2 u, OUT(vec3) d, OUT(float) pdf) {
    uvec2 size = environment_size();
    uint y = environment_find(0u, size.y, u.y);
    uint row = (size.y + 1u) + y * (size.x + 1u);
    uint x = environment_find(row, size.x, u.x);
    // continuous position inside the chosen texel
    float y0 = env_cdf[y];
    float y1 = env_cdf[y + 1u];
    float x0 = env_cdf[row + x];
    float x1 = env_cdf[row + x + 1u];
    float fy = y1 > y0 ? (u.y - y0) / (y1 - y0) : 0.5f;
    float fx = x1 > x0 ? (u.x - x0) / (x1 - x0) : 0.5f;
    vec2 uv = vec2((float(x) + fx) / float(size.x), (float(y) + fy) / float(size.y));
    d = environment_direction(uv);
    pdf = environment_pdf(d);
    return pdf > 0.0f;
}
