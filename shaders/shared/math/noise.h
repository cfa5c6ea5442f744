// The notes' procedural textures as pure functions of a point: Perlin gradient noise
// (Appendix B: unit gradients on the integer lattice, the ease curve S(t) = 3t² − 2t³,
// interpolation one axis at a time) and its fractal sum over octaves; the brick pattern of
// the texture-mapping slides; wood rings f(P) = (x² + z² + noise(P)) mod 1; a checkerboard.
#ifndef LANTERN_SHARED_NOISE_H
#define LANTERN_SHARED_NOISE_H
#include "shared/math/constants.h"
#include "shared/math/rng.h"

SHARED_BEGIN

// The notes' ease curve: flat at 0 and 1, so the noise has no creases at cell borders.
INLINE float noise_ease(float t) {
    return t * t * (3.0f - 2.0f * t);
}

// The random unit vector "cached" at a lattice point. A hash of the coordinates stands in
// for the notes' table of seeds: nothing to upload, the same on GPU and CPU, and no period.
INLINE vec3 lattice_gradient(int ix, int iy, int iz) {
    uint h = hash_combine(hash_combine(mix_bits(uint(ix) + 0x3c6ef372u), uint(iy)), uint(iz));
    float z = 1.0f - 2.0f * bits_to_unit_float(h);
    float phi = TWO_PI * bits_to_unit_float(mix_bits(h ^ 0x68e31da4u));
    float r = sqrt(max(0.0f, 1.0f - z * z));
    return vec3(r * cos(phi), r * sin(phi), z);
}

// The dot product of a corner's gradient with the vector from that corner to the point.
INLINE float lattice_dot(int ix, int iy, int iz, vec3 from_corner) {
    return dot(lattice_gradient(ix, iy, iz), from_corner);
}

// Perlin gradient noise: 0 at every lattice point, continuous with a continuous gradient,
// within [-1, 1] (with unit gradients |noise| ≤ √3 / 2).
INLINE float perlin_noise(vec3 p) {
    vec3 cell = floor(p);
    vec3 f = p - cell;
    int x = int(cell.x);
    int y = int(cell.y);
    int z = int(cell.z);
    float n000 = lattice_dot(x, y, z, f);
    float n100 = lattice_dot(x + 1, y, z, f - vec3(1.0f, 0.0f, 0.0f));
    float n010 = lattice_dot(x, y + 1, z, f - vec3(0.0f, 1.0f, 0.0f));
    float n110 = lattice_dot(x + 1, y + 1, z, f - vec3(1.0f, 1.0f, 0.0f));
    float n001 = lattice_dot(x, y, z + 1, f - vec3(0.0f, 0.0f, 1.0f));
    float n101 = lattice_dot(x + 1, y, z + 1, f - vec3(1.0f, 0.0f, 1.0f));
    float n011 = lattice_dot(x, y + 1, z + 1, f - vec3(0.0f, 1.0f, 1.0f));
    float n111 = lattice_dot(x + 1, y + 1, z + 1, f - vec3(1.0f, 1.0f, 1.0f));
    float sx = noise_ease(f.x);
    float sy = noise_ease(f.y);
    float sz = noise_ease(f.z);
    // Along x first, then y, then z, as the notes do in two dimensions.
    float n00 = mix(n000, n100, sx);
    float n10 = mix(n010, n110, sx);
    float n01 = mix(n001, n101, sx);
    float n11 = mix(n011, n111, sx);
    float n0 = mix(n00, n10, sy);
    float n1 = mix(n01, n11, sy);
    return mix(n0, n1, sz);
}

// The fractal sum of 1 to 8 octaves, each at twice the frequency and half the amplitude of
// the one before, divided by the sum of the amplitudes so that it stays within [-1, 1].
INLINE float fractal_noise(vec3 p, float octaves) {
    uint count = uint(clamp(octaves, 1.0f, 8.0f));
    float sum = 0.0f;
    float amplitude = 1.0f;
    float total = 0.0f;
    vec3 q = p;
    for (uint o = 0u; o < count; ++o) {
        sum += amplitude * perlin_noise(q);
        total += amplitude;
        q *= 2.0f;
        amplitude *= 0.5f;
    }
    return sum / total;
}

// The notes' brick pattern: 1 on mortar, 0 on brick. (u, v) is divided into `scale`
// cells per unit; a brick is two cells wide, and alternate rows are offset by a cell, so
// a cell has a vertical mortar line at its left only where the parities of its column
// and row agree. `mortar` is the width of a line, as a fraction of a cell.
INLINE float brick_mortar(vec2 uv, float scale, float mortar) {
    float x = scale * uv.x;
    float y = scale * uv.y;
    float tx = floor(x);
    float ty = floor(y);
    bool oddity = mod(tx, 2.0f) == mod(ty, 2.0f);
    bool edge = (x - tx < mortar && oddity) || (y - ty < mortar);
    return edge ? 1.0f : 0.0f;
}

// The notes' wood rings: the fraction of the way from early to late wood at p, with the
// noise that keeps the rings from being perfect circles about the y axis.
INLINE float wood_rings(vec3 p, float octaves) {
    return fract(p.x * p.x + p.z * p.z + fractal_noise(p, octaves));
}

// 0 or 1 in alternate squares, `scale` squares per unit of u and of v.
INLINE float checker(vec2 uv, float scale) {
    return mod(floor(scale * uv.x) + floor(scale * uv.y), 2.0f);
}

SHARED_END

// The Voronoi (cellular) texture, with the other patterns wherever they are included (the
// C++ contexts include this file before their bodies).
#include "shared/math/voronoi.h"
#endif
