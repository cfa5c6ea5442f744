// The GPU photon mapper (engine/gpu/photon_mapper.h) against its Embree twin: the same
// photons, maps that agree statistically region by region, images that agree, and a map that
// outgrows its first allocation. What both backends must get right alone (known radiances,
// convergence, crops) is tested once for each in tests/integrator/photon_test.cpp.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "cpu/photon_mapper.h"
#include "gpu/photon_mapper.h"
#include "io/compare.h"
#include "io/exr.h"
#include "scene/loader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

using namespace lantern;

namespace {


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
// Scenes with SDF objects agree less closely (`sdf` lifts the limits): a photon's march
// stops within the relative epsilon of the surface, differently on the two backends.
void check_gpu_matches_embree(const Scene& scene, uint32_t passes, const std::string& what,
                              bool sdf = false) {
    const Image gpu = render_photon(Backend::gpu, scene, passes);
    const Image cpu = render_photon(Backend::embree, scene, passes);
    INFO(what);
    // Measured: about 1e-11 on triangle scenes; 3.7e-5 (means 5.1e-4) on csg.json.
    CHECK_BACKENDS_AGREE(gpu, cpu, sdf ? 1e-4 : 1e-6, sdf ? 1e-3 : 1e-4);
    CHECK(mean_rgb(cpu).y > 0.01);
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
        Scene scene = test::load_photon_scene(file, 40000, 16);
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
            test::load_photon_scene(final_gather ? "scenes/cornell-box.json" : file, 30000, final_gather ? 12 : 24);
        if (final_gather) scene.photon.final_gather = 4;
        check_gpu_matches_embree(scene, 3, file);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("photon mapping (GPU): a map that outgrows its buffers is grown and retraced") {
    // albedo 0.9: about 9 stored photons per emitted one, beyond the first allocation;
    // L = (0.9 / r²) / (1 - 0.9) = 9 for intensity π
    Scene scene = test::load_photon_scene("scenes/furnace/point-light-sphere.json", 20000, 16);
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

// The photon kernels are compiled with the scene's SDF functions (gpu/scene_kernel.h): an
// SDF scene's photons land on the SDF surfaces on both backends, so the images agree, and a
// build-time kernel (which sees no SDF object) would leave the objects out.
TEST_CASE("photon mapping: an SDF scene renders alike on the GPU and Embree") {
    Scene scene = test::load_photon_scene("scenes/sdf/csg.json", 20000, 24);
    REQUIRE_FALSE(scene.sdf_objects.empty());
    check_gpu_matches_embree(scene, 2, "csg", true);
    CHECK_NO_VALIDATION_MESSAGES();
}

// The sky as a photon light and the gather's direct sky term run the same on both backends
// (tests/integrator/photon_test.cpp holds the analytic and path-traced checks).
TEST_CASE("photon mapping: a box lit by the sky renders alike on the GPU and Embree") {
    Scene scene = load_scene_file(test::source_path("tests/data/scenes/open-box-sky.json"));
    scene.photon.photons = 10000;
    scene.film.width = scene.film.height = 16;
    check_gpu_matches_embree(scene, 3, "open box");
    CHECK_NO_VALIDATION_MESSAGES();
}

// The README promises byte-identical files for every integrator: the GPU's photon order,
// left by atomics, is put back into photon-id order before the gather (photon_sort.comp).
TEST_CASE("photon mapping (GPU): the same scene and seed give byte-identical EXR files") {
    Scene scene = test::load_photon_scene("scenes/cornell-box.json", 30000, 32);
    const std::string dir = test::temp_dir("photon-repeat");
    std::string bytes[2];
    for (int run = 0; run < 2; ++run) {
        const Image image = render_photon(Backend::gpu, scene, 4);
        const std::string path = dir + "/run" + std::to_string(run) + ".exr";
        write_exr(path, image, {}, ImageMetadata{});
        std::ifstream f(path, std::ios::binary);
        bytes[run].assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    }
    REQUIRE(bytes[0].size() > 1000);
    CHECK(bytes[0] == bytes[1]);
    CHECK_NO_VALIDATION_MESSAGES();
}

namespace {

std::vector<shader::GpuPhoton> in_id_order(std::vector<shader::GpuPhoton> v) {
    auto id = [](const shader::GpuPhoton& p) { return glm::floatBitsToUint(p.position.w); };
    std::sort(v.begin(), v.end(), [&](const auto& a, const auto& b) { return id(a) < id(b); });
    return v;
}

void check_same_photons(const std::vector<shader::GpuPhoton>& a,
                        const std::vector<shader::GpuPhoton>& b) {
    REQUIRE(a.size() == b.size());
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i)
        differ += !(a[i].position == b[i].position && a[i].direction == b[i].direction &&
                    a[i].power == b[i].power);
    CHECK(differ == 0);
}

} // namespace

// The photon stages (--kernel wavefront: photon_stage_emit, _extend, _scatter per material
// type) run the photon tracer's own functions (photon_begin, photon_hit), so they store the
// same photons bit for bit, in another order, which the grid's sort by id undoes: the
// renders' sums are the same integers. Each scene brings something else through the
// stages: glass (caustic photons), six material types with glossy and Gooch ones, SDF
// objects, the sky as a photon light, instances. Tried: a scattering kernel passing bounce
// + 1 to photon_hit (the random numbers of the next bounce) changes the photons.
TEST_CASE("photon mapping (GPU): the photon stages store photon_trace's photons and give its sums bit for bit") {
    const char* files[] = {"scenes/caustic.json", "scenes/materials-showcase.json",
                           "scenes/sdf/csg.json", "tests/data/scenes/open-box-sky.json",
                           "tests/reference/gltf/instanced.gltf"};
    for (const char* file : files) {
        INFO(file);
        Scene scene = test::load_photon_scene(file, 20000, 16);
        gpu::PreparedScene gs(test::gpu_context(), scene);
        gpu::PhotonMapper mapper(gs);
        const PhotonMaps staged = mapper.trace(1, true);
        const PhotonMaps whole = mapper.trace(1);
        CHECK(staged.global.size() + staged.caustic.size() > 0);
        check_same_photons(in_id_order(staged.global), in_id_order(whole.global));
        check_same_photons(in_id_order(staged.caustic), in_id_order(whole.caustic));
        RenderOptions options;
        options.spp = 2;
        ExactFilm a, b;
        options.path_kernel = PathKernel::wavefront;
        mapper.render(options, nullptr, nullptr, &a);
        options.path_kernel = PathKernel::mega;
        mapper.render(options, nullptr, nullptr, &b);
        CHECK(a.sums == b.sums);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}
