// The notes' procedural textures (shaders/shared/math/noise.h) on the CPU: Perlin noise is zero
// on the lattice, bounded, continuous and smooth; the brick, wood and checker patterns
// give the values the notes' definitions give.
#include "shared/math/noise.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace lantern::shader;

namespace {

vec3 random_point(std::mt19937& rng, float extent) {
    std::uniform_real_distribution<float> d(-extent, extent);
    return vec3(d(rng), d(rng), d(rng));
}

} // namespace

TEST_CASE("noise: the ease curve S(t) = 3t^2 - 2t^3", "[noise]") {
    CHECK(noise_ease(0.0f) == 0.0f);
    CHECK(noise_ease(1.0f) == 1.0f);
    CHECK(noise_ease(0.5f) == 0.5f);
    CHECK(noise_ease(0.25f) == Approx(3.0f / 16.0f - 2.0f / 64.0f));
    // Flat at both ends, which is what hides the lattice.
    const float h = 1e-3f;
    CHECK(noise_ease(h) / h == Approx(0.0f).margin(5e-3));
    CHECK((1.0f - noise_ease(1.0f - h)) / h == Approx(0.0f).margin(5e-3));
}

TEST_CASE("noise: lattice gradients are unit vectors, fixed per lattice point", "[noise]") {
    for (int i = -20; i <= 20; ++i) {
        vec3 g = lattice_gradient(i, 3 * i + 1, -7 * i);
        CHECK(length(g) == Approx(1.0f).epsilon(1e-5));
        vec3 again = lattice_gradient(i, 3 * i + 1, -7 * i);
        CHECK(g == again);
    }
    CHECK(lattice_gradient(1, 2, 3) != lattice_gradient(3, 2, 1));
}

TEST_CASE("noise: Perlin noise is zero at every lattice point", "[noise]") {
    for (int x = -3; x <= 3; ++x)
        for (int y = -3; y <= 3; ++y)
            for (int z = -3; z <= 3; ++z) {
                vec3 p{float(x), float(y), float(z)};
                CHECK(perlin_noise(p) == 0.0f);
                // Every octave's lattice contains the integers, so the sum is zero too.
                CHECK(fractal_noise(p, 5.0f) == 0.0f);
            }
    CHECK(perlin_noise(vec3(1000.0f, -2000.0f, 77.0f)) == 0.0f);
}

TEST_CASE("noise: Perlin noise is bounded near [-1, 1] and not degenerate", "[noise]") {
    std::mt19937 rng(7);
    double sum = 0.0, sum_sq = 0.0;
    float lo = 0.0f, hi = 0.0f;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        float v = perlin_noise(random_point(rng, 100.0f));
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        sum += v;
        sum_sq += double(v) * v;
    }
    INFO("range [" << lo << ", " << hi << "]");
    // With unit gradients the bound is √3/2.
    CHECK(lo >= -0.8661f);
    CHECK(hi <= 0.8661f);
    CHECK(lo < -0.4f);
    CHECK(hi > 0.4f);
    double mean = sum / n;
    double sd = std::sqrt(sum_sq / n - mean * mean);
    CHECK(std::abs(mean) < 0.01);
    CHECK(sd > 0.1);
    CHECK(sd < 0.4);

    for (int i = 0; i < 10000; ++i) {
        float v = fractal_noise(random_point(rng, 30.0f), 6.0f);
        CHECK(std::abs(v) <= 1.0f);
    }
    vec3 p(0.3f, 1.7f, -2.2f);
    CHECK(fractal_noise(p, 1.0f) == perlin_noise(p));
    CHECK(fractal_noise(p, 2.0f) ==
          Approx((perlin_noise(p) + 0.5f * perlin_noise(2.0f * p)) / 1.5f));
}

TEST_CASE("noise: Perlin noise is continuous, across cell borders too", "[noise]") {
    std::mt19937 rng(11);
    const float h = 1e-3f;
    float worst = 0.0f;
    for (int i = 0; i < 20000; ++i) {
        vec3 p = random_point(rng, 20.0f);
        vec3 step = normalize(random_point(rng, 1.0f)) * h;
        worst = std::max(worst, std::abs(perlin_noise(p + step) - perlin_noise(p)));
    }
    // The gradient of the noise is bounded (by a few units), so steps of 1e-3 change it
    // by a few thousandths at most.
    CHECK(worst < 5e-3f);
    CHECK(worst > 0.0f);
    // Either side of a cell face.
    for (int i = 0; i < 1000; ++i) {
        vec3 p = random_point(rng, 20.0f);
        p.x = std::floor(p.x);
        float below = perlin_noise(p - vec3(1e-4f, 0.0f, 0.0f));
        float above = perlin_noise(p + vec3(1e-4f, 0.0f, 0.0f));
        CHECK(std::abs(below - above) < 1e-3f);
    }
}

TEST_CASE("noise: the notes' brick pattern at known (u, v)", "[noise][brick]") {
    // 10 cells per unit, mortar 0.1 of a cell, as in the notes' torus.
    auto brick = [](float u, float v) { return brick_mortar(vec2(u, v), 10.0f, 0.1f); };
    CHECK(brick(0.15f, 0.55f) == 0.0f);  // inside a brick
    CHECK(brick(0.005f, 0.55f) == 0.0f); // column 0, row 5: parities differ, no joint
    CHECK(brick(0.105f, 0.55f) == 1.0f); // column 1, row 5: a vertical joint
    CHECK(brick(0.005f, 0.45f) == 1.0f); // column 0, row 4: the joint is offset a cell
    CHECK(brick(0.105f, 0.45f) == 0.0f);
    CHECK(brick(0.33f, 0.505f) == 1.0f); // a horizontal joint at the bottom of every row
    CHECK(brick(0.33f, 0.595f) == 0.0f);
    // The pattern repeats every two cells in u and v, also below zero.
    for (float u : {0.03f, 0.15f, 0.27f, 0.105f})
        for (float v : {0.04f, 0.15f, 0.55f, 0.45f}) {
            CHECK(brick(u, v) == brick(u + 0.2f, v));
            CHECK(brick(u, v) == brick(u, v - 0.4f));
            CHECK(brick(u, v) == brick(u - 1.0f, v - 1.0f));
        }
    CHECK(brick_mortar(vec2(0.5f, 0.5f), 10.0f, 0.0f) == 0.0f); // no mortar, no joints
}

TEST_CASE("noise: wood rings and the checkerboard", "[noise]") {
    // The notes' f(P) = (x² + z² + noise(P)) mod 1: the noise vanishes on the lattice.
    CHECK(wood_rings(vec3(1.0f, 5.0f, 2.0f), 1.0f) == 0.0f);
    std::mt19937 rng(3);
    for (int i = 0; i < 1000; ++i) {
        vec3 p = random_point(rng, 4.0f);
        float f = wood_rings(p, 2.0f);
        CHECK(f >= 0.0f);
        CHECK(f < 1.0f);
        float expected = p.x * p.x + p.z * p.z + fractal_noise(p, 2.0f);
        CHECK(f == Approx(expected - std::floor(expected)).margin(1e-4));
    }
    CHECK(checker(vec2(0.05f, 0.05f), 10.0f) == 0.0f);
    CHECK(checker(vec2(0.15f, 0.05f), 10.0f) == 1.0f);
    CHECK(checker(vec2(0.15f, 0.15f), 10.0f) == 0.0f);
    CHECK(checker(vec2(-0.05f, 0.05f), 10.0f) == 1.0f);
    CHECK(checker(vec2(-0.05f, -0.05f), 10.0f) == 0.0f);
}
