// The Embree photon mapper (engine/cpu/photon_mapper.h): power bookkeeping of its maps, a
// closed room of known radiance, the hashed grid's lookups against brute force, and
// progressive convergence towards a path-traced reference on the caustic scene.
#include "support.h"

#include "cpu/path_tracer.h"
#include "experiments/photon_kdtree.h"
#include "cpu/photon_mapper.h"
#include "io/compare.h"
#include "scene/loader.h"
#include "shared/data/photon_grid.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace lantern;

namespace {

Scene load(const std::string& relative, uint32_t photons, uint32_t size) {
    Scene s = load_scene_file(test::source_path(relative));
    s.photon.photons = photons;
    s.film.width = s.film.height = size;
    return s;
}

uint32_t bounce_of(const shader::GpuPhoton& p) {
    return shader::floatBitsToUint(p.position.w) % shader::PHOTON_MAX_BOUNCES;
}

Image render_photon(const Scene& scene, uint32_t passes) {
    cpu::PreparedScene mapper_scene(scene);
    cpu::PhotonMapper mapper(mapper_scene);
    RenderOptions o;
    o.spp = passes;
    return mapper.render(o);
}

} // namespace

TEST_CASE("photon map power: no photon gains power, no bounce stores more than was emitted") {
    for (const char* file : {"scenes/caustic.json", "scenes/cornell-box.json"}) {
        INFO(file);
        Scene scene = load(file, 20000, 16);
        cpu::PreparedScene mapper_scene(scene);
        cpu::PhotonMapper mapper(mapper_scene);
        PhotonMaps maps = mapper.trace(0);
        // every emitter has one colour, so each photon leaves with emitted / N exactly
        const glm::vec3 per_photon = maps.emitted / float(scene.photon.photons);
        const float slack = 1.0f + 1e-5f;
        std::map<uint32_t, glm::dvec3> per_bounce;
        size_t stored = 0;
        for (const auto* m : {&maps.global, &maps.caustic})
            for (const auto& p : *m) {
                ++stored;
                CHECK(p.power.x <= per_photon.x * slack);
                CHECK(p.power.y <= per_photon.y * slack);
                CHECK(p.power.z <= per_photon.z * slack);
                CHECK(bounce_of(p) >= 1); // direct light is the gather's, never stored
                per_bounce[bounce_of(p)] += glm::dvec3(glm::vec3(p.power));
            }
        CHECK(stored > 500);
        if (std::string(file) == "scenes/caustic.json") CHECK(maps.caustic.size() > 100);
        for (const auto& [bounce, power] : per_bounce) {
            INFO("bounce " << bounce << ": " << power.x << " of " << maps.emitted.x);
            CHECK(power.x <= maps.emitted.x * slack);
            CHECK(power.y <= maps.emitted.y * slack);
            CHECK(power.z <= maps.emitted.z * slack);
        }
    }
}

TEST_CASE("photon map power: in a closed grey room each bounce keeps albedo times the last") {
    // a point light of 4π² W inside a closed sphere of albedo 0.5: every photon hits the
    // wall; Russian roulette keeps half at each bounce, at full power
    const uint32_t n = 40000;
    Scene scene = load("scenes/furnace/point-light-sphere.json", n, 8);
    cpu::PreparedScene mapper_scene(scene);
    cpu::PhotonMapper mapper(mapper_scene);
    PhotonMaps maps = mapper.trace(0);
    CHECK(maps.caustic.empty());
    const float per_photon = maps.emitted.x / float(n);
    CHECK(maps.emitted.x == Approx(4.0f * 3.14159265f * 3.14159265f).epsilon(1e-5));
    std::map<uint32_t, size_t> count;
    for (const auto& p : maps.global) {
        count[bounce_of(p)]++;
        CHECK(p.power.x == Approx(per_photon).epsilon(1e-5));
    }
    for (uint32_t b = 1; b <= 4; ++b) {
        const double expected = n * std::pow(0.5, b),
                     sigma = std::sqrt(expected * (1.0 - std::pow(0.5, b)));
        INFO("bounce " << b << ": " << count[b] << " stored, expected " << expected);
        CHECK(std::abs(double(count[b]) - expected) < 4.0 * sigma);
    }
}

TEST_CASE("photon mapping (Embree): closed spheres of known radiance, L = 1 within 2%") {
    // ../shared/reference/analytic.md: a point light of intensity π in a sphere of albedo
    // 0.5, and a sphere of albedo 0.5 emitting 0.5: L = 1 with all bounces
    for (const char* file :
         {"scenes/furnace/point-light-sphere.json", "scenes/furnace/emitting-sphere.json"}) {
        Scene scene = load(file, 50000, 16);
        glm::dvec3 m = mean_rgb(render_photon(scene, 8));
        INFO(file << ": mean " << m.x << " " << m.y << " " << m.z);
        CHECK(std::abs(m.x - 1.0) < 0.02);
        CHECK(std::abs(m.z - 1.0) < 0.02);
    }
}

TEST_CASE("photon grid and kd-tree: radius queries find exactly the photons brute force finds") {
    Scene scene = load("scenes/cornell-box.json", 20000, 16);
    cpu::PreparedScene mapper_scene(scene);
    cpu::PhotonMapper mapper(mapper_scene);
    PhotonMaps maps = mapper.trace(0);
    const auto& photons = maps.global;
    REQUIRE(photons.size() > 1000);
    const float r = mapper.initial_radius();
    cpu::PhotonGrid grid = cpu::build_photon_grid(photons, 2.0f * r);
    CHECK(grid.cells.back() == photons.size());
    cpu::PhotonKdTree tree(photons); // the alternative the bench measures
    std::mt19937 rng(7);
    std::uniform_int_distribution<size_t> pick(0, photons.size() - 1);
    std::uniform_real_distribution<float> jitter(-r, r);
    size_t found_total = 0;
    for (int q = 0; q < 300; ++q) {
        glm::vec3 p = glm::vec3(photons[pick(rng)].position) +
                      glm::vec3(jitter(rng), jitter(rng), jitter(rng));
        std::set<uint32_t> brute, grid_found;
        for (uint32_t i = 0; i < photons.size(); ++i) {
            glm::vec3 d = glm::vec3(photons[i].position) - p;
            if (glm::dot(d, d) < r * r) brute.insert(i);
        }
        shader::PhotonBuckets b = shader::photon_lookup_buckets(p, grid.cell_size, grid.table_size);
        for (uint32_t k = 0; k < b.count; ++k)
            for (uint32_t j = grid.cells[b.entry[k]]; j < grid.cells[b.entry[k] + 1]; ++j) {
                glm::vec3 d = glm::vec3(photons[grid.index[j]].position) - p;
                if (glm::dot(d, d) < r * r) CHECK(grid_found.insert(grid.index[j]).second);
            }
        CHECK(brute == grid_found);
        std::set<uint32_t> tree_found;
        tree.within(p, r, [&](uint32_t i) { CHECK(tree_found.insert(i).second); });
        CHECK(brute == tree_found);
        found_total += brute.size();
    }
    CHECK(found_total > 300);
}

TEST_CASE("progressive photon mapping (Embree) converges to the path-traced caustic") {
    // 32x32 pixels; error = relative MSE to a 4096-spp path-traced image, averaged over three
    // seeds (docs/photon-mapping.md has the 64x64 table)
    Scene scene = load("scenes/caustic.json", 100000, 32);
    cpu::PreparedScene path_scene(scene);
    cpu::PathTracer path(path_scene);
    RenderOptions o;
    o.spp = 4096;
    const Image reference = path.render(o);
    double error[3] = {0, 0, 0};
    const uint32_t passes[3] = {1, 4, 16};
    for (uint32_t seed = 1; seed <= 3; ++seed) {
        scene.film.seed = seed;
        for (int k = 0; k < 3; ++k)
            error[k] +=
                compare_images(render_photon(scene, passes[k]), reference).relative_mse / 3.0;
    }
    WARN("caustic.json 32x32, 100k photons per pass, relative MSE to the path-traced image: "
         << error[0] << " (1 pass), " << error[1] << " (4), " << error[2] << " (16)");
    CHECK(error[1] < error[0]);
    CHECK(error[2] < error[1]);
    CHECK(error[2] < 0.4 * error[0]);
}

TEST_CASE("photon mapping (Embree): a crop and runs at sample offsets equal the whole render") {
    // pass i is sample i (its photons and its radius), so a render splits into crops and
    // sample ranges like the path tracer's
    Scene scene = load("scenes/caustic.json", 5000, 16);
    cpu::PreparedScene mapper_scene(scene);
    cpu::PhotonMapper mapper(mapper_scene);
    RenderOptions all;
    all.spp = 4;
    const Image whole = mapper.render(all);
    RenderOptions crop = all;
    crop.crop = PixelRect{3, 5, 8, 6};
    const Image part = mapper.render(crop);
    for (uint32_t y = 0; y < 6; ++y)
        for (uint32_t x = 0; x < 8; ++x)
            for (int c = 0; c < 3; ++c)
                CHECK(part.rgb[(size_t(y) * 8 + x) * 3 + c] ==
                      whole.rgb[(size_t(y + 5) * 16 + x + 3) * 3 + c]);
    RenderOptions first = all, second = all;
    first.spp = second.spp = 2;
    second.sample_offset = 2;
    const Image a = mapper.render(first), b = mapper.render(second);
    for (size_t i = 0; i < whole.rgb.size(); ++i)
        CHECK(0.5f * (a.rgb[i] + b.rgb[i]) == Approx(whole.rgb[i]).epsilon(1e-5).margin(1e-6));
}
