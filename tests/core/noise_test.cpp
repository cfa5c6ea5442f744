// The notes' procedural textures (shaders/shared/math/noise.h) on the CPU, against what
// Appendix B's definition gives independently: Perlin noise as written out here from the
// notes (corner dot products blended by the ease curve S(t) = 3t² − 2t³), zero on the
// lattice with the lattice gradient as its gradient there, bounded, continuous, coherent at
// short range and decorrelated beyond a cell; uniform, decorrelated unit gradients; and the
// brick, wood and checker patterns at hand-computed points.
#include "statistics.h"
#include "shared/math/noise.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using namespace lantern::shader;

using lantern::test::chi_square_critical;
using lantern::test::chi_square_uniform;
using lantern::test::correlation;
using lantern::test::decorrelation_bound;

namespace {

vec3 random_point(std::mt19937& rng, float extent) {
    std::uniform_real_distribution<float> d(-extent, extent);
    return vec3(d(rng), d(rng), d(rng));
}

double ease(double t) { return 3.0 * t * t - 2.0 * t * t * t; }

// Perlin noise as the notes define it, written independently of noise.h: the sum over the
// cell's eight corners c of dot(g_c, p − c) weighted by the product over the axes of S(f) at
// the far corner and 1 − S(f) at the near one (the nested interpolation expanded), in
// double precision, with the same gradients.
double reference_noise(vec3 p) {
    const double cell[3] = {std::floor(double(p.x)), std::floor(double(p.y)), std::floor(double(p.z))};
    const double f[3] = {p.x - cell[0], p.y - cell[1], p.z - cell[2]};
    double sum = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        int o[3] = {corner & 1, (corner >> 1) & 1, (corner >> 2) & 1};
        vec3 g = lattice_gradient(int(cell[0]) + o[0], int(cell[1]) + o[1], int(cell[2]) + o[2]);
        double weight = 1.0, dot = 0.0;
        for (int a = 0; a < 3; ++a) {
            weight *= o[a] ? ease(f[a]) : 1.0 - ease(f[a]);
            dot += double(g[a]) * (f[a] - o[a]);
        }
        sum += weight * dot;
    }
    return sum;
}

// The notes' two-dimensional recipe (LL, LR, UL, UR; L and U along x, then along y), at
// z = 0 where the 3D noise reduces to it with the z = 0 corners' gradients.
double notes_noise_2d(double x, double y) {
    const int s = int(std::floor(x)), t = int(std::floor(y));
    const double fx = x - s, fy = y - t;
    auto corner = [&](int i, int j) {
        vec3 g = lattice_gradient(s + i, t + j, 0);
        return double(g.x) * (fx - i) + double(g.y) * (fy - j);
    };
    const double LL = corner(0, 0), LR = corner(1, 0), UL = corner(0, 1), UR = corner(1, 1);
    const double L = LL + ease(fx) * (LR - LL);
    const double U = UL + ease(fx) * (UR - UL);
    return L + ease(fy) * (U - L);
}

vec3 numerical_gradient(vec3 p, float h) {
    return vec3((perlin_noise(p + vec3(h, 0, 0)) - perlin_noise(p - vec3(h, 0, 0))) / (2 * h),
                (perlin_noise(p + vec3(0, h, 0)) - perlin_noise(p - vec3(0, h, 0))) / (2 * h),
                (perlin_noise(p + vec3(0, 0, h)) - perlin_noise(p - vec3(0, 0, h))) / (2 * h));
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
    // S'(t) = 6t(1 − t): 1.125 at 1/4, 1.5 at 1/2; and S(1 − t) = 1 − S(t).
    const float d = 1e-3f;
    CHECK((noise_ease(0.25f + d) - noise_ease(0.25f - d)) / (2 * d) == Approx(1.125f).epsilon(1e-3));
    CHECK((noise_ease(0.5f + d) - noise_ease(0.5f - d)) / (2 * d) == Approx(1.5f).epsilon(1e-3));
    for (float t : {0.1f, 0.3f, 0.45f, 0.8f})
        CHECK(noise_ease(1.0f - t) == Approx(1.0f - noise_ease(t)).margin(1e-6));
}

TEST_CASE("noise: lattice gradients are unit vectors, uniform on the sphere and decorrelated", "[noise]") {
    // A uniform direction has z uniform on [-1, 1] (Archimedes) and an independent azimuth
    // uniform on [0, 2π): chi-square over 40 bins of each and 8 × 8 of both at p = 0.001;
    // the components of gradients at neighbouring lattice points (and at swapped
    // coordinates) are uncorrelated (p = 1e-5).
    const int bins = 40, side = 8;
    std::vector<int> by_z(bins, 0), by_phi(bins, 0), joint(side * side, 0);
    std::vector<double> gx, gx_next_x, gy, gy_next_y, gz, gz_next_z, gx_swapped;
    for (int i = -20; i < 20; ++i)
        for (int j = -20; j < 20; ++j)
            for (int k = -20; k < 20; ++k) {
                vec3 g = lattice_gradient(i, j, k);
                REQUIRE(length(g) == Approx(1.0f).epsilon(1e-5));
                by_z[std::min(bins - 1, int((g.z + 1.0f) * 0.5f * bins))]++;
                double phi = std::atan2(double(g.y), double(g.x));
                if (phi < 0.0) phi += 2.0 * M_PI;
                by_phi[std::min(bins - 1, int(phi / (2.0 * M_PI) * bins))]++;
                joint[std::min(side - 1, int((g.z + 1.0f) * 0.5f * side)) * side +
                      std::min(side - 1, int(phi / (2.0 * M_PI) * side))]++;
                gx.push_back(g.x);
                gy.push_back(g.y);
                gz.push_back(g.z);
                gx_next_x.push_back(lattice_gradient(i + 1, j, k).x);
                gy_next_y.push_back(lattice_gradient(i, j + 1, k).y);
                gz_next_z.push_back(lattice_gradient(i, j, k + 1).z);
                gx_swapped.push_back(lattice_gradient(j, i, k).x);
            }
    const double expected = double(gx.size()) / bins;
    CHECK(chi_square_uniform(by_z, expected) < chi_square_critical(bins - 1, 3.09));
    CHECK(chi_square_uniform(by_phi, expected) < chi_square_critical(bins - 1, 3.09));
    CHECK(chi_square_uniform(joint, double(gx.size()) / (side * side)) <
          chi_square_critical(side * side - 1, 3.09));
    const double bound = decorrelation_bound(gx.size());
    CHECK(std::abs(correlation(gx, gx_next_x)) < bound);
    CHECK(std::abs(correlation(gy, gy_next_y)) < bound);
    CHECK(std::abs(correlation(gz, gz_next_z)) < bound);
    CHECK(std::abs(correlation(gx, gy)) < bound); // components of one gradient
    CHECK(std::abs(correlation(gz, gx)) < bound);
    // A hash symmetric in the coordinates would give g(j, i, k) = g(i, j, k).
    CHECK(std::abs(correlation(gx, gx_swapped)) < 0.05);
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

TEST_CASE("noise: Perlin noise is the notes' ease-weighted blend of corner dot products", "[noise]") {
    std::mt19937 rng(5);
    for (int i = 0; i < 20000; ++i) {
        vec3 p = random_point(rng, 50.0f);
        INFO("p (" << p.x << ", " << p.y << ", " << p.z << ")");
        REQUIRE(perlin_noise(p) == Approx(reference_noise(p)).margin(2e-5));
    }
    // At z = 0 it is the notes' 2D recipe, literally.
    for (int i = 0; i < 5000; ++i) {
        vec3 p = random_point(rng, 50.0f);
        p.z = 0.0f;
        REQUIRE(perlin_noise(p) == Approx(notes_noise_2d(p.x, p.y)).margin(2e-5));
    }
    // At the centre of a cell every corner weighs 1/8 and is √3/2 away along (±1/2)³.
    vec3 g[8];
    double by_hand = 0.0;
    for (int c = 0; c < 8; ++c) {
        int ox = c & 1, oy = (c >> 1) & 1, oz = (c >> 2) & 1;
        g[c] = lattice_gradient(3 + ox, -2 + oy, 7 + oz);
        by_hand += 0.125 * (g[c].x * (0.5 - ox) + g[c].y * (0.5 - oy) + g[c].z * (0.5 - oz));
    }
    CHECK(perlin_noise(vec3(3.5f, -1.5f, 7.5f)) == Approx(by_hand).margin(1e-6));
}

TEST_CASE("noise: at a lattice point the noise's gradient is that point's gradient vector", "[noise]") {
    // S(0) = 1 − S(1) = 0 and S'(0) = S'(1) = 0: near corner c only dot(g_c, p − c) is first
    // order, on both sides of every cell face. A central difference there is off by
    // −(3/2)·h·(g₊ + g₋) (the neighbours' weights S(h) ≈ 3h²), which Richardson's
    // 2·D(h) − D(2h) cancels; h = 2⁻¹² keeps p ± h exact in float.
    const float h = 1.0f / 4096.0f;
    for (int x = -4; x <= 4; ++x)
        for (int y = -4; y <= 4; ++y)
            for (int z = -2; z <= 2; ++z) {
                vec3 p{float(x), float(y), float(z)};
                vec3 expected = lattice_gradient(x, y, z);
                vec3 measured = 2.0f * numerical_gradient(p, h) - numerical_gradient(p, 2.0f * h);
                INFO("lattice point (" << x << ", " << y << ", " << z << ")");
                CHECK(distance(measured, expected) < 1e-4f);
            }
}

TEST_CASE("noise: the gradient stays below the Lipschitz bound displacement relies on", "[noise]") {
    // engine/scene/sdf_tree.cpp bounds a displaced SDF's Lipschitz factor with |∇noise| < 3;
    // the lattice points, where |∇noise| = 1, show the bound is not vacuous.
    std::mt19937 rng(13);
    float worst = 0.0f;
    for (int i = 0; i < 200000; ++i)
        worst = std::max(worst, length(numerical_gradient(random_point(rng, 40.0f), 1e-3f)));
    INFO("steepest sampled gradient " << worst);
    CHECK(worst < 3.0f);
    CHECK(worst > 1.0f);
}

TEST_CASE("noise: coherent within a cell, decorrelated beyond one (Pearson's r)", "[noise]") {
    // Points 2 apart along an axis share no lattice corner, so with independent gradients
    // their values are independent (|r| < 4.42/√n, p = 1e-5); points 0.05 apart are nearly
    // equal (the notes' band-limited noise, not white noise).
    std::mt19937 rng(17);
    const size_t n = 20000;
    std::vector<double> v(n), far_x(n), far_y(n), far_z(n), near(n);
    for (size_t i = 0; i < n; ++i) {
        vec3 p = random_point(rng, 100.0f);
        v[i] = perlin_noise(p);
        far_x[i] = perlin_noise(p + vec3(2.0f, 0.0f, 0.0f));
        far_y[i] = perlin_noise(p + vec3(0.0f, 2.0f, 0.0f));
        far_z[i] = perlin_noise(p + vec3(0.0f, 0.0f, 2.0f));
        near[i] = perlin_noise(p + vec3(0.05f, 0.0f, 0.0f));
    }
    INFO("r at 2 along x, y, z: " << correlation(v, far_x) << ", " << correlation(v, far_y)
                                  << ", " << correlation(v, far_z) << "; at 0.05: "
                                  << correlation(v, near));
    CHECK(std::abs(correlation(v, far_x)) < decorrelation_bound(n));
    CHECK(std::abs(correlation(v, far_y)) < decorrelation_bound(n));
    CHECK(std::abs(correlation(v, far_z)) < decorrelation_bound(n));
    CHECK(correlation(v, near) > 0.9);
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
    // 1 to 8 octaves: fewer or more are clamped.
    CHECK(fractal_noise(p, 0.0f) == perlin_noise(p));
    CHECK(fractal_noise(p, 20.0f) == fractal_noise(p, 8.0f));
    CHECK(fractal_noise(p, 8.0f) != fractal_noise(p, 7.0f));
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
