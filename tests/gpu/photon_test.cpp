// The GPU photon mapper (engine/gpu/photon_mapper.h) against its Embree twin: the same
// photons, maps that agree statistically region by region, images that agree, a map that
// outgrows its first allocation, closed rooms of known radiance and progressive
// convergence on the caustic scene.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "cpu/path_tracer.h"
#include "cpu/photon_mapper.h"
#include "gpu/photon_mapper.h"
#include "io/compare.h"
#include "scene/loader.h"

#include <cmath>
#include <set>

using namespace lantern;

namespace {

Scene load(const std::string& relative, uint32_t photons, uint32_t size) {
    Scene s = load_scene_file(test::source_path(relative));
    s.photon.photons = photons;
    s.film.width = s.film.height = size;
    return s;
}

// `scene` photon-mapped on `backend` with `passes` passes, through the registry.
Image render_photon(Backend backend, const Scene& scene, uint32_t passes) {
    Scene photon = scene;
    photon.integrator = "photon";
    return test::render_image(backend, photon, passes);
}

Image render_gpu_photon(const Scene& scene, uint32_t passes) {
    return render_photon(Backend::gpu, scene, passes);
}

// The GPU and Embree photon mappers' images of `scene` after `passes` passes: the same
// photons and gather, so the same image up to float rounding.
void check_gpu_matches_embree(const Scene& scene, uint32_t passes, const std::string& what) {
    ImageDiff d = compare_images(render_photon(Backend::gpu, scene, passes),
                                 render_photon(Backend::embree, scene, passes));
    INFO(what << ": relative MSE " << d.relative_mse << ", means " << d.mean_a << " "
              << d.mean_b);
    CHECK(d.mean_b > 0.01);
    CHECK(d.relative_mse < 1e-3);
    CHECK(std::abs(d.mean_a - d.mean_b) < 0.01 * d.mean_b);
}

// Photon counts and red power in the 4x4x4 boxes of `lo`..`hi`.
struct Regions {
    std::vector<double> count = std::vector<double>(64, 0.0);
    std::vector<double> power = std::vector<double>(64, 0.0);
};

Regions regions(const std::vector<shader::GpuPhoton>& photons, glm::vec3 lo, glm::vec3 hi) {
    Regions r;
    for (const auto& p : photons) {
        glm::ivec3 c =
            glm::clamp(glm::ivec3((glm::vec3(p.position) - lo) / (hi - lo) * 4.0f), 0, 3);
        int i = c.x + 4 * c.y + 16 * c.z;
        r.count[i] += 1.0;
        r.power[i] += p.power.x;
    }
    return r;
}

} // namespace

TEST_CASE("photon maps: GPU and Embree agree in counts and power region by region") {
    for (const char* file : {"scenes/caustic.json", "scenes/cornell-box.json"}) {
        Scene scene = load(file, 40000, 16);
        gpu::PreparedScene gs(test::gpu_context(), scene);
        cpu::PreparedScene cs(scene);
        PhotonMaps g = gpu::PhotonMapper(gs).trace(3);
        PhotonMaps c = cpu::PhotonMapper(cs).trace(3);
        CHECK(g.emitted.x == Approx(c.emitted.x));
        for (int m = 0; m < 2; ++m) {
            const auto& a = m == 0 ? g.global : g.caustic;
            const auto& b = m == 0 ? c.global : c.caustic;
            INFO(file << (m == 0 ? ", global map: " : ", caustic map: ") << a.size() << " GPU, "
                      << b.size() << " Embree photons");
            const double na = double(a.size()), nb = double(b.size());
            CHECK(std::abs(na - nb) <= 4.0 * std::sqrt(na + nb) + 1.0);
            if (b.empty()) continue;
            glm::vec3 lo(1e30f), hi(-1e30f);
            for (const auto& p : b) {
                lo = glm::min(lo, glm::vec3(p.position));
                hi = glm::max(hi, glm::vec3(p.position));
            }
            hi += 1e-3f * (hi - lo) + 1e-6f;
            Regions ra = regions(a, lo, hi), rb = regions(b, lo, hi);
            const double per_photon = b.front().power.x; // photons in a region have similar power
            for (int i = 0; i < 64; ++i) {
                INFO("region " << i << ": " << ra.count[i] << " vs " << rb.count[i] << " photons, "
                               << ra.power[i] << " vs " << rb.power[i] << " W");
                const double sigma = std::sqrt(ra.count[i] + rb.count[i]) + 1.0;
                CHECK(std::abs(ra.count[i] - rb.count[i]) <= 4.0 * sigma);
                CHECK(std::abs(ra.power[i] - rb.power[i]) <= 4.0 * sigma * per_photon);
            }
            // the same random numbers: nearly all photons are the same photons
            std::set<uint32_t> ids;
            for (const auto& p : b)
                ids.insert(shader::floatBitsToUint(p.position.w));
            size_t same = 0;
            for (const auto& p : a)
                same += ids.count(shader::floatBitsToUint(p.position.w));
            CHECK(double(same) >= 0.95 * nb);
        }
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("photon mapping: GPU and Embree images agree (caustic scene, Cornell box)") {
    for (const char* file : {"scenes/caustic.json", "scenes/cornell-box.json", "final gather"}) {
        const bool final_gather = std::string(file) == "final gather";
        Scene scene =
            load(final_gather ? "scenes/cornell-box.json" : file, 30000, final_gather ? 12 : 24);
        if (final_gather) scene.photon.final_gather = 4;
        check_gpu_matches_embree(scene, 3, file);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("photon mapping (GPU): closed spheres of known radiance, L = 1 within 2%") {
    for (const char* file :
         {"scenes/furnace/point-light-sphere.json", "scenes/furnace/emitting-sphere.json"}) {
        Scene scene = load(file, 50000, 16);
        glm::dvec3 m = mean_rgb(render_gpu_photon(scene, 8));
        INFO(file << ": mean " << m.x << " " << m.y << " " << m.z);
        CHECK(std::abs(m.x - 1.0) < 0.02);
        CHECK(std::abs(m.z - 1.0) < 0.02);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("photon mapping (GPU): a map that outgrows its buffers is grown and retraced") {
    // albedo 0.9: about 9 stored photons per emitted one, beyond the first allocation;
    // L = (0.9 / r²) / (1 - 0.9) = 9 for intensity π
    Scene scene = load("scenes/furnace/point-light-sphere.json", 20000, 16);
    for (auto& m : scene.materials)
        m.albedo = glm::vec3(0.9f);
    gpu::PreparedScene gs(test::gpu_context(), scene);
    cpu::PreparedScene cs(scene);
    PhotonMaps g = gpu::PhotonMapper(gs).trace(0);
    PhotonMaps c = cpu::PhotonMapper(cs).trace(0);
    INFO(g.global.size() << " GPU, " << c.global.size() << " Embree photons");
    CHECK(g.global.size() > 5 * 20000);
    const double na = double(g.global.size()), nb = double(c.global.size());
    CHECK(std::abs(na - nb) <= 4.0 * std::sqrt(na + nb));
    glm::dvec3 m = mean_rgb(render_gpu_photon(scene, 4));
    INFO("mean " << m.x);
    CHECK(std::abs(m.x - 9.0) < 0.03 * 9.0);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("progressive photon mapping (GPU) converges to the path-traced caustic") {
    Scene scene = load("scenes/caustic.json", 100000, 32);
    scene.film.seed = 1;
    cpu::PreparedScene path_scene(scene);
    cpu::PathTracer path(path_scene);
    RenderOptions o;
    o.spp = 4096;
    const Image reference = path.render(o);
    const double e1 = compare_images(render_gpu_photon(scene, 1), reference).relative_mse;
    const double e16 = compare_images(render_gpu_photon(scene, 16), reference).relative_mse;
    WARN("GPU, caustic.json 32x32, 100k photons per pass: relative MSE " << e1 << " (1 pass), "
                                                                         << e16 << " (16 passes)");
    CHECK(e16 < 0.5 * e1);
    CHECK_NO_VALIDATION_MESSAGES();
}

// The photon kernels are compiled with the scene's SDF functions (gpu/scene_kernel.h): an
// SDF scene's photons land on the SDF surfaces on both backends, so the images agree, and a
// build-time kernel (which sees no SDF object) would leave the objects out.
TEST_CASE("photon mapping: an SDF scene renders alike on the GPU and Embree") {
    Scene scene = load("scenes/sdf/csg.json", 20000, 24);
    REQUIRE_FALSE(scene.sdf_objects.empty());
    check_gpu_matches_embree(scene, 2, "csg");
    CHECK_NO_VALIDATION_MESSAGES();
}

// The sky as a photon light and the gather's direct sky term run the same on both backends
// (tests/cpu/photon_environment_test.cpp holds the analytic and path-traced checks).
TEST_CASE("photon mapping: a box lit by the sky renders alike on the GPU and Embree") {
    Scene scene = load_scene_file(test::source_path("tests/data/scenes/open-box-sky.json"));
    scene.photon.photons = 10000;
    scene.film.width = scene.film.height = 16;
    check_gpu_matches_embree(scene, 3, "open box");
    CHECK_NO_VALIDATION_MESSAGES();
}
