// The counter-based random numbers (shaders/shared/math/rng.h), the Owen-scrambled Sobol
// pixel jitter (sobol.h) and the warps of sampling.h, against values derived here
// independently: MurmurHash3's published test vectors, the Sobol generator matrix from
// Lucas' theorem, hand-derived points of the concentric map, and statistics with a stated
// significance (chi-square for uniformity, Pearson's r for decorrelation).
#include "statistics.h"
#include "shared/math/rng.h"
#include "shared/math/sampling.h"
#include "shared/math/sobol.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace lantern::shader;

using lantern::test::chi_square_critical;
using lantern::test::chi_square_uniform;
using lantern::test::correlation;
using lantern::test::decorrelation_bound;

namespace {

SampleKey key_of(uint pixel, uint sample, uint seed) {
    SampleKey k;
    k.pixel = pixel;
    k.sample_index = sample;
    k.seed = seed;
    k.pad = 0;
    return k;
}

// MurmurHash3_x86_32 (Appleby, SMHasher), written here from the published algorithm, with
// the 32-bit finaliser as a parameter so that the shader's mix_bits can be put in its place.
uint32_t murmur3_32(const std::string& key, uint32_t seed,
                    const std::function<uint32_t(uint32_t)>& fmix) {
    auto rotl = [](uint32_t x, int r) { return (x << r) | (x >> (32 - r)); };
    const uint32_t c1 = 0xcc9e2d51u, c2 = 0x1b873593u;
    const size_t nblocks = key.size() / 4;
    uint32_t h = seed;
    for (size_t i = 0; i < nblocks; ++i) {
        uint32_t k = 0;
        for (int b = 0; b < 4; ++b) k |= uint32_t(uint8_t(key[4 * i + b])) << (8 * b);
        k *= c1;
        k = rotl(k, 15);
        k *= c2;
        h ^= k;
        h = rotl(h, 13);
        h = h * 5u + 0xe6546b64u;
    }
    uint32_t k = 0;
    const size_t tail = nblocks * 4;
    switch (key.size() & 3u) {
    case 3: k ^= uint32_t(uint8_t(key[tail + 2])) << 16; [[fallthrough]];
    case 2: k ^= uint32_t(uint8_t(key[tail + 1])) << 8; [[fallthrough]];
    case 1:
        k ^= uint32_t(uint8_t(key[tail]));
        k *= c1;
        k = rotl(k, 15);
        k *= c2;
        h ^= k;
    }
    h ^= uint32_t(key.size());
    return fmix(h);
}

uint32_t reference_fmix32(uint32_t h) {
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return h;
}

// The second Sobol dimension from its generator matrix, Pascal's triangle mod 2: output bit
// r (weight 2^-(r+1)) is the XOR over the index's bits c of binomial(c, r) mod 2, which by
// Lucas' theorem is 1 exactly when the bits of r are a subset of those of c.
uint32_t reference_sobol_1(uint32_t index) {
    uint32_t out = 0;
    for (uint32_t r = 0; r < 32; ++r) {
        uint32_t bit = 0;
        for (uint32_t c = 0; c < 32; ++c)
            if (((index >> c) & 1u) && (r & c) == r) bit ^= 1u;
        out |= bit << (31 - r);
    }
    return out;
}

int leading_zeros(uint32_t x) {
    int n = 0;
    for (uint32_t m = 0x80000000u; m != 0 && (x & m) == 0; m >>= 1) ++n;
    return n;
}

} // namespace

TEST_CASE("rng: mix_bits is MurmurHash3's fmix32 (the published test vectors)") {
    struct Vector {
        std::string key;
        uint32_t seed;
        uint32_t hash;
    };
    using namespace std::string_literals;
    const Vector vectors[] = {
        {"", 0u, 0x00000000u},
        {"", 1u, 0x514E28B7u},
        {"", 0xffffffffu, 0x81F16F39u},
        {"\0\0\0\0"s, 0u, 0x2362F9DEu},
        {"\xff\xff\xff\xff", 0u, 0x76293B50u},
        {"\x21\x43\x65\x87", 0u, 0xF55B516Bu},
        {"\x21\x43\x65\x87", 0x5082EDEEu, 0x2362F9DEu},
        {"\x21\x43\x65", 0u, 0x7E4A8634u},
        {"\x21\x43", 0u, 0xA0F7B07Au},
        {"\x21", 0u, 0x72661CF4u},
        {"\0\0\0"s, 0u, 0x85F0B427u},
        {"\0\0"s, 0u, 0x30F4C306u},
        {"\0"s, 0u, 0x514E28B7u},
        {"aaaa", 0x9747b28cu, 0x5A97808Au},
        {"abc", 0x9747b28cu, 0xC84A62DDu},
        {"Hello, world!", 0x9747b28cu, 0x24884CBAu},
        {"The quick brown fox jumps over the lazy dog", 0x9747b28cu, 0x2FA826CDu},
    };
    for (const Vector& v : vectors) {
        INFO("key of " << v.key.size() << " bytes, seed " << v.seed);
        // The reference itself reproduces the published vectors...
        CHECK(murmur3_32(v.key, v.seed, reference_fmix32) == v.hash);
        // ... and so it does with the shader's finaliser in place of its own.
        CHECK(murmur3_32(v.key, v.seed, [](uint32_t h) { return mix_bits(h); }) == v.hash);
    }
    // An empty key hashes to fmix32(seed): the shader's function directly.
    CHECK(mix_bits(1u) == 0x514E28B7u);
    CHECK(mix_bits(0xffffffffu) == 0x81F16F39u);
    std::mt19937 rng(1);
    for (int i = 0; i < 100000; ++i) {
        uint32_t x = rng();
        REQUIRE(mix_bits(x) == reference_fmix32(x));
    }
}

TEST_CASE("rng: 32 random bits become 24-bit floats from 0 up to but not including 1") {
    // The top 24 bits, as a multiple of 2^-24 (values derived by hand).
    CHECK(bits_to_unit_float(0u) == 0.0f);
    CHECK(bits_to_unit_float(0x000000ffu) == 0.0f);
    CHECK(bits_to_unit_float(0x00000100u) == std::ldexp(1.0f, -24));
    CHECK(bits_to_unit_float(0x80000000u) == 0.5f);
    CHECK(bits_to_unit_float(0x40000000u) == 0.25f);
    CHECK(bits_to_unit_float(0xC0000000u) == 0.75f);
    // The largest value is 1 − 2^-24, never 1 (a float(bits) / 2^32 would round to 1).
    CHECK(bits_to_unit_float(0xffffffffu) == 1.0f - std::ldexp(1.0f, -24));
    CHECK(bits_to_unit_float(0xffffffffu) < 1.0f);
}

TEST_CASE("rng: every bounce's dimensions fit in its own range") {
    const uint dims[] = {DIM_PIXEL_X,    DIM_PIXEL_Y, DIM_LENS_U,  DIM_LENS_V,
                         DIM_LIGHT_PICK, DIM_LIGHT_U, DIM_LIGHT_V, DIM_BSDF_U,
                         DIM_BSDF_V,     DIM_ROULETTE, DIM_BSDF_PICK, DIM_LIGHT_KIND};
    std::vector<bool> used(RNG_DIMS_PER_BOUNCE, false);
    for (uint d : dims) {
        INFO("dimension " << d);
        REQUIRE(d < RNG_DIMS_PER_BOUNCE); // else it is the next bounce's dimension
        CHECK_FALSE(used[d]);             // two purposes drawing the same number
        used[d] = true;
    }
}

TEST_CASE("rng: numbers are decorrelated across pixels, samples, bounces, dimensions and seeds") {
    // Pearson's r between the number of a key and that of a neighbouring key (one field
    // moved by one), over n keys; the bound fails an independent stream with p = 1e-5.
    const size_t n = 50000;
    struct Neighbour {
        const char* what;
        std::function<float(uint i)> a, b;
    };
    auto k = [](uint i) { return key_of(i % 1000u, i / 1000u, 7u); };
    const Neighbour pairs[] = {
        {"pixel", [&](uint i) { return sample_1d(k(i), 1, DIM_BSDF_U); },
         [&](uint i) { SampleKey q = k(i); q.pixel += 1; return sample_1d(q, 1, DIM_BSDF_U); }},
        {"sample", [&](uint i) { return sample_1d(k(i), 1, DIM_BSDF_U); },
         [&](uint i) { SampleKey q = k(i); q.sample_index += 1; return sample_1d(q, 1, DIM_BSDF_U); }},
        {"seed", [&](uint i) { return sample_1d(k(i), 1, DIM_BSDF_U); },
         [&](uint i) { SampleKey q = k(i); q.seed += 1; return sample_1d(q, 1, DIM_BSDF_U); }},
        {"dimension", [&](uint i) { return sample_1d(k(i), 1, DIM_BSDF_U); },
         [&](uint i) { return sample_1d(k(i), 1, DIM_BSDF_V); }},
        {"bounce", [&](uint i) { return sample_1d(k(i), 1, DIM_BSDF_U); },
         [&](uint i) { return sample_1d(k(i), 2, DIM_BSDF_U); }},
        // Bounce b + 1 and dimension d must not be bounce b and dimension d + 1.
        {"bounce vs dimension", [&](uint i) { return sample_1d(k(i), 2, DIM_LIGHT_U); },
         [&](uint i) { return sample_1d(k(i), 1, DIM_LIGHT_V); }},
        {"sample_2d's halves", [&](uint i) { return sample_2d(k(i), 0, DIM_LENS_U).x; },
         [&](uint i) { return sample_2d(k(i), 0, DIM_LENS_U).y; }},
    };
    for (const Neighbour& p : pairs) {
        std::vector<double> x(n), y(n);
        for (uint i = 0; i < n; ++i) {
            x[i] = p.a(i);
            y[i] = p.b(i);
        }
        double r = correlation(x, y);
        INFO(p.what << ": r = " << r);
        CHECK(std::abs(r) < decorrelation_bound(n));
    }
}

TEST_CASE("rng: values are uniform on the unit interval (chi-square, p = 0.01)") {
    const int bins = 100, n = 200000;
    std::vector<int> counts(bins, 0);
    for (int i = 0; i < n; ++i) {
        float u = sample_1d(key_of(uint(i % 977), uint(i / 977), 7), 1, DIM_LIGHT_U);
        REQUIRE(u >= 0.0f);
        REQUIRE(u < 1.0f);
        counts[int(u * bins)]++;
    }
    // chi-square critical value for 99 degrees of freedom at p = 0.01
    CHECK(chi_square_uniform(counts, double(n) / bins) < 134.64);
}

TEST_CASE("rng: pairs of dimensions are jointly uniform on the unit square (chi-square, p = 0.001)") {
    const int side = 16, n = 256 * 400;
    std::vector<int> counts(side * side, 0);
    for (int i = 0; i < n; ++i) {
        vec2 u = sample_2d(key_of(uint(i % 4099), uint(i / 4099), 3), 0, DIM_LIGHT_U);
        counts[int(u.y * side) * side + int(u.x * side)]++;
    }
    double x2 = chi_square_uniform(counts, double(n) / (side * side));
    INFO("chi-square " << x2);
    CHECK(x2 < chi_square_critical(side * side - 1, 3.09));
}

TEST_CASE("sobol: the second dimension matches its generator matrix (Lucas' theorem)") {
    // The first points, by hand: 0, 1/2, 3/4, 1/4, 5/8, 1/8, 3/8, 7/8.
    const float first[] = {0.0f, 0.5f, 0.75f, 0.25f, 0.625f, 0.125f, 0.375f, 0.875f};
    for (uint i = 0; i < 8; ++i) CHECK(bits_to_unit_float(sobol_dimension_1(i)) == first[i]);
    for (uint32_t i = 0; i < (1u << 14); ++i) REQUIRE(sobol_dimension_1(i) == reference_sobol_1(i));
    std::mt19937 rng(5);
    for (int j = 0; j < 2000; ++j) {
        uint32_t i = rng();
        REQUIRE(sobol_dimension_1(i) == reference_sobol_1(i));
    }
}

TEST_CASE("sobol: the Owen scramble is nested: each bit flips by the bits above it only") {
    // Two values whose first difference is at bit j (from the top) keep their common prefix
    // and still differ at bit j after a nested scramble, whatever the seed: a leading-zero
    // count of the XOR that the scramble keeps.
    std::mt19937 rng(2);
    for (int i = 0; i < 20000; ++i) {
        uint32_t v = rng(), seed = rng();
        int j = int(rng() % 32u);
        uint32_t w = v ^ (0x80000000u >> j) ^ (((0x80000000u >> j) - 1u) & rng());
        REQUIRE(leading_zeros(v ^ w) == j);
        INFO("v " << v << " w " << w << " seed " << seed);
        REQUIRE(leading_zeros(owen_scramble(v, seed) ^ owen_scramble(w, seed)) == j);
    }
    // Over seeds, a value's scrambled top 8 bits are uniform (chi-square, p = 0.001).
    for (uint32_t v : {0u, 0x80000000u, 0x12345678u}) {
        std::vector<int> counts(256, 0);
        const int n = 256 * 200;
        for (int s = 0; s < n; ++s)
            counts[owen_scramble(v, mix_bits(uint32_t(s) + 17u)) >> 24]++;
        double x2 = chi_square_uniform(counts, n / 256.0);
        INFO("value " << v << ": chi-square " << x2);
        CHECK(x2 < chi_square_critical(255, 3.09));
    }
}

TEST_CASE("pixel jitter is a (0,m,2)-net for every power-of-two prefix") {
    for (uint pixel : {0u, 1u, 12345u}) {
        for (uint m = 0; m <= 8; ++m) {
            const uint n = 1u << m;
            std::vector<vec2> pts;
            for (uint s = 0; s < n; ++s) pts.push_back(pixel_jitter(key_of(pixel, s, 9)));
            // every elementary interval of shape 2^k × 2^(m-k) holds exactly one point
            for (uint k = 0; k <= m; ++k) {
                uint nx = 1u << k, ny = 1u << (m - k);
                std::vector<int> cell(n, 0);
                for (vec2 p : pts) cell[uint(p.y * ny) * nx + uint(p.x * nx)]++;
                for (int c : cell) REQUIRE(c == 1);
            }
        }
    }
}

TEST_CASE("pixel jitter is scrambled independently per pixel and per axis") {
    // A pixel's first sample (unscrambled: the corner (0, 0)) is uniform over pixels and
    // decorrelated between x and y and between neighbouring pixels (Pearson's r, p = 1e-5).
    const size_t n = 40000;
    std::vector<double> x(n), y(n), x_next(n);
    std::vector<int> counts(64, 0);
    for (uint p = 0; p < n; ++p) {
        vec2 a = pixel_jitter(key_of(p, 0, 4));
        x[p] = a.x;
        y[p] = a.y;
        x_next[p] = pixel_jitter(key_of(p + 1, 0, 4)).x;
        counts[int(a.y * 8) * 8 + int(a.x * 8)]++;
    }
    INFO("r(x, y) " << correlation(x, y) << ", r(x, next pixel's x) " << correlation(x, x_next));
    CHECK(std::abs(correlation(x, y)) < decorrelation_bound(n));
    CHECK(std::abs(correlation(x, x_next)) < decorrelation_bound(n));
    CHECK(chi_square_uniform(counts, n / 64.0) < chi_square_critical(63, 3.09));
    // Another seed scrambles the same pixel differently.
    std::vector<double> x_seed(n);
    for (uint p = 0; p < n; ++p) x_seed[p] = pixel_jitter(key_of(p, 0, 5)).x;
    CHECK(std::abs(correlation(x, x_seed)) < decorrelation_bound(n));
}

TEST_CASE("the concentric map sends the square's centre, edges and corners where Shirley-Chiu say") {
    // Derived by hand from p = 2u − 1: the centre to the origin, edge midpoints to the
    // axes, corners to the diagonals (r = 1, θ = π/4 + kπ/2).
    const float h = std::sqrt(0.5f);
    struct Case {
        vec2 u, disk;
    };
    const Case cases[] = {
        {{0.5f, 0.5f}, {0.0f, 0.0f}},   {{1.0f, 0.5f}, {1.0f, 0.0f}},
        {{0.0f, 0.5f}, {-1.0f, 0.0f}},  {{0.5f, 1.0f}, {0.0f, 1.0f}},
        {{0.5f, 0.0f}, {0.0f, -1.0f}},  {{1.0f, 1.0f}, {h, h}},
        {{0.0f, 0.0f}, {-h, -h}},       {{0.0f, 1.0f}, {-h, h}},
        {{1.0f, 0.0f}, {h, -h}},
        // p = (0.5, 0.25): r = 0.5, θ = π/8.
        {{0.75f, 0.625f}, {0.5f * std::cos(0.39269908f), 0.5f * std::sin(0.39269908f)}},
    };
    for (const Case& c : cases) {
        vec2 d = sample_concentric_disk(c.u);
        INFO("u (" << c.u.x << ", " << c.u.y << ") -> (" << d.x << ", " << d.y << ")");
        CHECK(d.x == Approx(c.disk.x).margin(1e-6));
        CHECK(d.y == Approx(c.disk.y).margin(1e-6));
    }
}

TEST_CASE("cosine hemisphere sampling has pdf cos(theta)/pi (chi-square, p = 0.001)") {
    // Under pdf cos θ / π, cos²θ and φ / 2π are independent and uniform on [0, 1).
    const int n = 100000, bins = 50;
    std::vector<int> by_cos2(bins, 0), by_phi(bins, 0);
    double mean_z = 0.0;
    for (int i = 0; i < n; ++i) {
        vec3 d = sample_cosine_hemisphere(sample_2d(key_of(uint(i), 0, 1), 0, 0));
        REQUIRE(d.z >= 0.0f);
        REQUIRE(length(d) == Approx(1.0f).margin(1e-5));
        mean_z += d.z;
        by_cos2[std::min(bins - 1, int(d.z * d.z * bins))]++;
        double phi = std::atan2(double(d.y), double(d.x));
        if (phi < 0.0) phi += 2.0 * M_PI;
        by_phi[std::min(bins - 1, int(phi / (2.0 * M_PI) * bins))]++;
    }
    // E[cos θ] under pdf cos θ / π is 2/3; standard error ≈ 0.24/√n
    CHECK(mean_z / n == Approx(2.0 / 3.0).margin(0.004));
    CHECK(chi_square_uniform(by_cos2, double(n) / bins) < chi_square_critical(bins - 1, 3.09));
    CHECK(chi_square_uniform(by_phi, double(n) / bins) < chi_square_critical(bins - 1, 3.09));
}

TEST_CASE("orthonormal basis is a right-handed orthonormal frame for any normal") {
    std::vector<vec3> normals = {vec3(0, 0, 1), vec3(0, 0, -1), vec3(1, 0, 0), vec3(0, -1, 0)};
    for (int i = 0; i < 1000; ++i)
        normals.push_back(sample_uniform_sphere(sample_2d(key_of(uint(i), 0, 2), 0, 0)));
    for (vec3 n : normals) {
        vec3 t, b;
        orthonormal_basis(n, t, b);
        INFO("n (" << n.x << ", " << n.y << ", " << n.z << ")");
        CHECK(dot(t, n) == Approx(0.0f).margin(1e-5));
        CHECK(dot(b, n) == Approx(0.0f).margin(1e-5));
        CHECK(dot(t, b) == Approx(0.0f).margin(1e-5));
        CHECK(length(t) == Approx(1.0f).margin(1e-5));
        CHECK(length(b) == Approx(1.0f).margin(1e-5));
        // t × b = n: to_world keeps the hemisphere about n on n's side.
        vec3 c = cross(t, b);
        CHECK(distance(c, n) == Approx(0.0f).margin(1e-5));
        CHECK(dot(to_world(vec3(0.0f, 0.0f, 1.0f), n), n) == Approx(1.0f).margin(1e-5));
    }
}
