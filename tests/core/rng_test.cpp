#include "shared/math/rng.h"
#include "shared/math/sampling.h"
#include "shared/math/sobol.h"

#include <catch2/catch.hpp>

#include <set>
#include <vector>

using namespace lantern::shader;

namespace {

SampleKey key_of(uint pixel, uint sample, uint seed) {
    SampleKey k;
    k.pixel = pixel;
    k.sample_index = sample;
    k.seed = seed;
    k.pad = 0;
    return k;
}

// Pearson's chi-square statistic of counts against a uniform expectation.
double chi_square_uniform(const std::vector<int>& counts, double expected) {
    double x2 = 0.0;
    for (int c : counts) x2 += (c - expected) * (c - expected) / expected;
    return x2;
}

} // namespace

TEST_CASE("rng is a pure function of pixel, sample, bounce, dimension and seed") {
    SampleKey a = key_of(17, 5, 3);
    CHECK(sample_1d(a, 2, DIM_BSDF_U) == sample_1d(a, 2, DIM_BSDF_U));
    std::set<float> distinct;
    distinct.insert(sample_1d(a, 2, DIM_BSDF_U));
    distinct.insert(sample_1d(a, 3, DIM_BSDF_U));  // other bounce
    distinct.insert(sample_1d(a, 2, DIM_BSDF_V));  // other dimension
    distinct.insert(sample_1d(key_of(18, 5, 3), 2, DIM_BSDF_U)); // other pixel
    distinct.insert(sample_1d(key_of(17, 6, 3), 2, DIM_BSDF_U)); // other sample
    distinct.insert(sample_1d(key_of(17, 5, 4), 2, DIM_BSDF_U)); // other seed
    CHECK(distinct.size() == 6);
}

TEST_CASE("rng values are uniform on [0,1) (chi-square, p = 0.01)") {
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

TEST_CASE("pixel jitter differs between pixels (scrambled per pixel)") {
    vec2 a = pixel_jitter(key_of(1, 0, 0));
    vec2 b = pixel_jitter(key_of(2, 0, 0));
    CHECK((a.x != b.x || a.y != b.y));
}

TEST_CASE("cosine hemisphere sampling has the right moments") {
    const int n = 100000;
    double mean_z = 0.0;
    for (int i = 0; i < n; ++i) {
        vec3 d = sample_cosine_hemisphere(
            vec2(sample_1d(key_of(i, 0, 1), 0, 0), sample_1d(key_of(i, 0, 1), 0, 1)));
        REQUIRE(d.z >= 0.0f);
        REQUIRE(length(d) == Approx(1.0f).margin(1e-5));
        mean_z += d.z;
    }
    // E[cos θ] under pdf cos θ / π is 2/3; standard error ≈ 0.24/√n
    CHECK(mean_z / n == Approx(2.0 / 3.0).margin(0.004));
}

TEST_CASE("orthonormal basis is orthonormal for any normal") {
    for (int i = 0; i < 1000; ++i) {
        vec3 n = sample_uniform_sphere(vec2(sample_1d(key_of(i, 0, 2), 0, 0), sample_1d(key_of(i, 0, 2), 0, 1)));
        vec3 t, b;
        orthonormal_basis(n, t, b);
        CHECK(dot(t, n) == Approx(0.0f).margin(1e-5));
        CHECK(dot(b, n) == Approx(0.0f).margin(1e-5));
        CHECK(dot(t, b) == Approx(0.0f).margin(1e-5));
        CHECK(length(t) == Approx(1.0f).margin(1e-5));
    }
}
