// Progressive photon mapping through the registry, written once and run on both backends:
// the power bookkeeping of the maps, scenes of known radiance (closed spheres, white spheres
// and the white furnace under a sky), an open box under a sky against the path tracer,
// convergence towards a path-traced caustic, and crops and sample offsets that equal the
// whole render. GPU-only checks of the driver (map growth, regions of the maps) are in
// tests/gpu/photon_test.cpp.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "cpu/photon_mapper.h"
#include "gpu/photon_mapper.h"
#include "io/compare.h"
#include "io/exr.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>

using namespace lantern;

namespace {


// The photons of pass `pass` as the backend's photon mapper stores them.
PhotonMaps trace_pass(Backend backend, const Scene& scene, uint32_t pass) {
    if (backend == Backend::gpu) {
        gpu::PreparedScene prepared(test::gpu_context(), scene);
        return gpu::PhotonMapper(prepared).trace(pass);
    }
    cpu::PreparedScene prepared(scene);
    return cpu::PhotonMapper(prepared).trace(pass);
}

uint32_t bounce_of(const shader::GpuPhoton& p) {
    return shader::floatBitsToUint(p.position.w) % shader::PHOTON_MAX_BOUNCES;
}

// Mean of each channel over the pixels that see a surface.
glm::dvec3 surface_rgb(const Image& image, const std::vector<uint8_t>& mask) {
    glm::dvec3 sum(0.0);
    size_t n = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x)
            if (mask[size_t(y) * image.width + x]) {
                sum += glm::dvec3(image.at(x, y));
                ++n;
            }
    return n ? sum / double(n) : sum;
}

void check_surface_radiance(Backend backend, const Scene& scene, uint32_t passes,
                            double expected, double tolerance, const std::string& what) {
    const std::vector<uint8_t> mask = test::surface_mask(scene);
    const glm::dvec3 m = surface_rgb(test::render_image(backend, scene, passes), mask);
    INFO(what << ": mean over the objects " << m.x << " " << m.y << " " << m.z << ", expected "
              << expected << " within " << tolerance * 100 << "%");
    for (int c = 0; c < 3; ++c) CHECK(std::abs(m[c] - expected) <= tolerance * expected);
}

std::string constant_sky_map(const std::string& dir) {
    Image env = make_image(32, 16);
    for (uint32_t y = 0; y < env.height; ++y)
        for (uint32_t x = 0; x < env.width; ++x) env.set(x, y, glm::vec3(1.0f));
    const std::string path = dir + "/sky.exr";
    write_exr(path, env, {}, ImageMetadata{});
    return path;
}

} // namespace

TEST_CASE("photon map power: no photon gains power, no bounce stores more than was emitted") {
    const Backend backend = test::each_backend();
    for (const char* file : {"scenes/caustic.json", "scenes/cornell-box.json"}) {
        INFO(file);
        Scene scene = test::load_photon_scene(file, 20000, 16);
        PhotonMaps maps = trace_pass(backend, scene, 0);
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
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("photon map power: in a closed grey room each bounce keeps albedo times the last") {
    const Backend backend = test::each_backend();
    // a point light of 4π² W inside a closed sphere of albedo 0.5: every photon hits the
    // wall; Russian roulette keeps half at each bounce, at full power
    const uint32_t n = 40000;
    Scene scene = test::load_photon_scene("scenes/furnace/point-light-sphere.json", n, 8);
    PhotonMaps maps = trace_pass(backend, scene, 0);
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
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("photon mapping: closed spheres of known radiance, L = 1 within 2%") {
    const Backend backend = test::each_backend();
    // ../shared/reference/analytic.md: a point light of intensity π in a sphere of albedo
    // 0.5, and a sphere of albedo 0.5 emitting 0.5: L = 1 with all bounces
    for (const char* file :
         {"scenes/furnace/point-light-sphere.json", "scenes/furnace/emitting-sphere.json"})
        check_surface_radiance(backend, test::load_photon_scene(file, 50000, 16), 8, 1.0, 0.02, file);
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("photon mapping: a white sphere under a uniform sky, constant or a map, has L = 1") {
    const Backend backend = test::each_backend();
    // The gather's direct sky term alone: nothing a convex sphere reflects comes back.
    const std::string dir = test::temp_dir("photon-sky");
    for (const std::string sky :
         {std::string(R"("background": [1, 1, 1])"),
          R"("environment": { "file": ")" + constant_sky_map(dir) + R"(" })"}) {
        const std::string json = R"({
          "camera": { "position": [0, 0, -3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40 },
          "film": { "width": 16, "height": 16, "spp": 8, "seed": 3 },
          "integrator": { "type": "photon", "photons": 20000, "max_depth": 16 },
          )" + sky + R"(,
          "materials": { "white": { "type": "diffuse", "albedo": [1, 1, 1] } },
          "shapes": [ { "type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "white" } ]
        })";
        check_surface_radiance(backend, load_scene_json(json, "sky.json", "."), 16, 1.0, 0.02, sky);
    }
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("photon mapping: the white furnace renders L = 1 on the objects within 1%") {
    const Backend backend = test::each_backend();
    // scenes/furnace/white-furnace.json: albedo-1 objects that shadow each other under a sky
    // of radiance 1; what one hides of the sky the others' photons bring back.
    check_surface_radiance(backend, test::load_photon_scene("scenes/furnace/white-furnace.json", 20000, 16), 8, 1.0,
                           0.01, "white furnace");
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("photon mapping: an open box under a sky matches the path tracer") {
    const Backend backend = test::each_backend();
    // tests/data/scenes/open-box-sky.json: the floor of a deep open box, lit by the sky
    // mostly by way of the walls (the global map's photons from the sky). Without the sky's
    // photons the floor rendered at 0.046 where the path tracer gives 0.256.
    Scene scene = load_scene_file(test::source_path("tests/data/scenes/open-box-sky.json"));
    const glm::dvec3 photon = mean_rgb(test::render_image(backend, scene, 16));
    Scene path_scene = scene;
    path_scene.integrator = "path";
    const glm::dvec3 path = mean_rgb(test::render_image(Backend::embree, path_scene, 512));
    INFO("photon " << photon.x << " " << photon.z << ", path " << path.x << " " << path.z);
    CHECK(path.x > 0.1);
    CHECK(std::abs(photon.x - path.x) < 0.03 * path.x);
    CHECK(std::abs(photon.z - path.z) < 0.03 * path.z);
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("progressive photon mapping converges to the path-traced caustic") {
    const Backend backend = test::each_backend();
    // 32x32 pixels; error = relative MSE to a 4096-spp path-traced image, averaged over three
    // seeds (docs/photon-mapping.md has the 64x64 table)
    Scene scene = test::load_photon_scene("scenes/caustic.json", 100000, 32);
    Scene path_scene = scene;
    path_scene.integrator = "path";
    const Image reference = test::render_image(Backend::embree, path_scene, 4096);
    double error[3] = {0, 0, 0};
    const uint32_t passes[3] = {1, 4, 16};
    for (uint32_t seed = 1; seed <= 3; ++seed) {
        scene.film.seed = seed;
        for (int k = 0; k < 3; ++k)
            error[k] += compare_images(test::render_image(backend, scene, passes[k]), reference)
                            .relative_mse / 3.0;
    }
    WARN(backend_name(backend) << ": caustic.json 32x32, 100k photons per pass, relative MSE "
                                  "to the path-traced image: "
                               << error[0] << " (1 pass), " << error[1] << " (4), " << error[2]
                               << " (16)");
    CHECK(error[1] < error[0]);
    CHECK(error[2] < error[1]);
    CHECK(error[2] < 0.4 * error[0]);
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("photon mapping: a crop and runs at sample offsets equal the whole render") {
    const Backend backend = test::each_backend();
    // pass i is sample i (its photons and its radius), so a render splits into crops and
    // sample ranges like the path tracer's
    Scene scene = test::load_photon_scene("scenes/caustic.json", 5000, 16);
    PreparedScene prepared(scene, backend, test::context_for(backend));
    auto mapper = make_integrator("photon", prepared);
    RenderOptions all;
    all.spp = 4;
    const Image whole = mapper->render(all).beauty;
    RenderOptions crop = all;
    crop.crop = PixelRect{3, 5, 8, 6};
    const Image part = mapper->render(crop).beauty;
    // The GPU's gather sums photons in the order its atomics stored them, so its pixels
    // agree to rounding; Embree's are identical.
    const float tol = backend == Backend::gpu ? 1e-5f : 0.0f;
    for (uint32_t y = 0; y < 6; ++y)
        for (uint32_t x = 0; x < 8; ++x)
            for (int c = 0; c < 3; ++c)
                CHECK(part.rgb[(size_t(y) * 8 + x) * 3 + c] ==
                      Approx(whole.rgb[(size_t(y + 5) * 16 + x + 3) * 3 + c]).epsilon(tol).margin(tol));
    RenderOptions first = all, second = all;
    first.spp = second.spp = 2;
    second.sample_offset = 2;
    const Image a = mapper->render(first).beauty, b = mapper->render(second).beauty;
    for (size_t i = 0; i < whole.rgb.size(); ++i)
        CHECK(0.5f * (a.rgb[i] + b.rgb[i]) == Approx(whole.rgb[i]).epsilon(1e-5).margin(1e-6));
    if (backend == Backend::gpu) CHECK_NO_VALIDATION_MESSAGES();
}
