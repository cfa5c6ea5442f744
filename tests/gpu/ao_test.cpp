// Ambient occlusion: the notes' A_p by Monte Carlo (ray-traced, GPU and Embree) against the
// analytic values of ../shared/reference/analytic.md, the two backends against each other,
// SSAO against ray-traced AO, the inverse projection SSAO uses, and the Whitted ambient's
// occlusion.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "cpu/ao.h"
#include "gpu/ao.h"
#include "render/ao_settings.h"
#include "scene/loader.h"
#include "shared/data/ao_data.h"
#include "shared/math/camera.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace lantern;

namespace {

Scene ao_scene(const std::string& name) {
    return load_scene_file(test::source_path("scenes/ao/" + name));
}

RenderOptions with_spp(uint32_t spp) {
    RenderOptions o;
    o.spp = spp;
    return o;
}

size_t hit_count(const AoFrame& f) { return size_t(std::count(f.hit.begin(), f.hit.end(), 1)); }

double mean_grey(const Image& image) {
    double sum = 0.0;
    for (size_t i = 0; i < image.rgb.size(); i += 3) sum += image.rgb[i + 1];
    return sum / double(image.pixel_count());
}

} // namespace

TEST_CASE("ao: project_to_film inverts the camera's pinhole rays") {
    Scene scene = builtin_cornell_box();
    scene.film.width = 96;
    scene.film.height = 64; // not square: the aspect ratio is part of the projection
    shader::FrameParams frame = make_frame_params(scene, flatten_scene(scene));
    for (glm::vec2 film :
         {glm::vec2(0.5f, 0.5f), glm::vec2(95.5f, 63.5f), glm::vec2(17.25f, 40.75f)}) {
        glm::vec3 o, d;
        shader::camera_ray(frame, film, glm::vec2(0.5f), o, d);
        glm::vec3 q = o + 700.0f * d;
        CHECK(shader::view_depth(frame, q) > 0.0f);
        glm::vec2 back = shader::project_to_film(frame, q);
        CHECK(back.x == Approx(film.x).margin(1e-3));
        CHECK(back.y == Approx(film.y).margin(1e-3));
    }
}

TEST_CASE("ao: the integrator object's AO keys and their automatic values") {
    Scene s = load_scene_json(R"({"integrator": {"type": "ssao", "ao_radius": 2, "ao_bias": 0.1,
        "ao_samples": 24, "ao_blur": 0, "ao_distance": 3}})", "test.json", ".");
    CHECK(s.ao.radius == 2.0f);
    CHECK(s.ao.bias == 0.1f);
    CHECK(s.ao.samples == 24);
    CHECK(s.ao.blur == 0);
    CHECK(s.ao.max_distance == 3.0f);
    CHECK_THROWS_WITH(load_scene_json(R"({"integrator": {"ao_samples": 0}})", "t.json", "."),
                      Catch::Contains("integrator.ao_samples"));
    CHECK_THROWS_WITH(load_scene_json(R"({"integrator": {"ao_radios": 1}})", "t.json", "."),
                      Catch::Contains("ao_radios"));
    // the Cornell box is about 960 mm across its diagonal: a tenth of it
    Scene box = builtin_cornell_box();
    AoSettings r = resolve_ao_settings(box.ao, flatten_scene(box));
    CHECK(r.radius == Approx(96.0f).epsilon(0.05));
    CHECK(r.max_distance == r.radius);
}

TEST_CASE("ao: an open plane is unoccluded (A = 1), by ray tracing and by SSAO") {
    Scene scene = ao_scene("open-plane.json");
    gpu::PreparedScene gpu_ao_scene(test::gpu_context(), scene);
    gpu::AmbientOcclusion gpu_ao(gpu_ao_scene);
    cpu::PreparedScene cpu_ao_scene(scene);
    cpu::AmbientOcclusion cpu_ao(cpu_ao_scene);
    for (const AoFrame& f : {gpu_ao.rtao(with_spp(2)), cpu_ao.rtao(with_spp(2)), gpu_ao.ssao()}) {
        REQUIRE(hit_count(f) > f.ao.size() / 2);
        CHECK(*std::min_element(f.ao.begin(), f.ao.end()) == 1.0f);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("ao: a floor at the foot of a wall gives A = 0.5") {
    // Every direction towards the (large) wall meets it, so the wall hides exactly the half of
    // the cosine-weighted hemisphere that faces it, at any distance from the corner.
    Scene scene = ao_scene("corner.json");
    gpu::PreparedScene gpu_ao_scene(test::gpu_context(), scene);
    gpu::AmbientOcclusion gpu_ao(gpu_ao_scene);
    cpu::PreparedScene cpu_ao_scene(scene);
    cpu::AmbientOcclusion cpu_ao(cpu_ao_scene);
    const uint32_t spp = 4; // 64 rays per pixel, 64² pixels: the mean's standard error is 0.001
    for (const AoFrame& f : {gpu_ao.rtao(with_spp(spp)), cpu_ao.rtao(with_spp(spp))}) {
        REQUIRE(hit_count(f) == f.ao.size());
        double mean = ao_mean(f);
        INFO("mean A " << mean);
        CHECK(mean == Approx(0.5).margin(0.01));
        // no pixel is far from it either (64 rays: standard deviation 0.0625)
        for (float a : f.ao) REQUIRE(std::abs(a - 0.5f) < 0.33f);
    }
    CHECK_NO_VALIDATION_MESSAGES();
}

namespace {

// Ray-traced AO (2 samples), the G-buffer and SSAO of `scene` on the GPU and in Embree: the
// same random numbers and shared code, so the same hits, AO within 2e-3, the same
// primitive at nearly every pixel. Returns the GPU's AO and Embree's G-buffer.
AoFrame check_ao_backends_agree(const Scene& scene,
                                std::vector<shader::GpuGBufferTexel>* embree_gbuffer = nullptr) {
    gpu::PreparedScene gpu_ao_scene(test::gpu_context(), scene);
    gpu::AmbientOcclusion gpu_ao(gpu_ao_scene);
    cpu::PreparedScene cpu_ao_scene(scene);
    cpu::AmbientOcclusion cpu_ao(cpu_ao_scene);
    AoFrame g = gpu_ao.rtao(with_spp(2));
    AoFrame c = cpu_ao.rtao(with_spp(2));
    REQUIRE(g.hit == c.hit);
    double mae = ao_mean_abs_error(g, c);
    INFO("mean |gpu - embree| " << mae << ", means " << ao_mean(g) << " / " << ao_mean(c));
    CHECK(mae < 2e-3);
    auto gg = gpu_ao.gbuffer();
    const auto& cg = cpu_ao.gbuffer();
    size_t same = 0;
    for (size_t i = 0; i < gg.size(); ++i)
        same += glm::floatBitsToUint(gg[i].normal.w) == glm::floatBitsToUint(cg[i].normal.w);
    CHECK(double(same) / double(gg.size()) > 0.99);
    CHECK(ao_mean_abs_error(gpu_ao.ssao(), cpu_ao.ssao()) < 2e-3);
    if (embree_gbuffer) *embree_gbuffer = cg;
    return g;
}

} // namespace

TEST_CASE("ao: ray-traced AO on the GPU and in Embree agree (same random numbers)") {
    Scene scene = builtin_cornell_box();
    scene.film.width = scene.film.height = 64;
    AoFrame g = check_ao_backends_agree(scene);
    // and it is a real image: the corners and the blocks' feet are darker than open walls
    CHECK(ao_mean(g) > 0.5);
    CHECK(ao_mean(g) < 0.98);
    CHECK(*std::min_element(g.ao.begin(), g.ao.end()) < 0.5f);
    CHECK_NO_VALIDATION_MESSAGES();
}

namespace {

// SSAO against converged ray-traced AO (256 rays per pixel) within the same radius.
double ssao_error(Scene scene, double& ssao_mean, double& rtao_mean) {
    scene.film.width = scene.film.height = 64;
    gpu::PreparedScene ao_scene(test::gpu_context(), scene);
    gpu::AmbientOcclusion ao(ao_scene);
    AoFrame ssao = ao.ssao();
    AoFrame rtao = ao.rtao(with_spp(16));
    ssao_mean = ao_mean(ssao);
    rtao_mean = ao_mean(rtao);
    return ao_mean_abs_error(ssao, rtao);
}

// The stated bound on SSAO's mean absolute error against ray-traced AO (a screen-space
// approximation: it misses occluders hidden from the camera and sees through thin ones).
// Measured at 64x64: 0.065 on the Cornell box, 0.063 on the bunny.
constexpr double kSsaoMaxError = 0.1;

} // namespace

TEST_CASE("ao: SSAO vs ray-traced AO on the Cornell box: error reported and bounded") {
    double s, r;
    double mae = ssao_error(builtin_cornell_box(), s, r);
    WARN("Cornell box 64x64: mean |SSAO - RTAO| = " << mae << " (SSAO mean " << s
                                                   << ", RTAO mean " << r << ")");
    CHECK(mae < kSsaoMaxError);
    CHECK(s < 0.99); // SSAO does find the occlusion
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("ao: SSAO vs ray-traced AO on the bunny: error reported and bounded") {
    std::string path = test::shared_data_path("meshes/bunny.glb");
    SKIP_WITHOUT(path);
    double s, r;
    double mae = ssao_error(load_model_scene(path), s, r);
    WARN("bunny 64x64: mean |SSAO - RTAO| = " << mae << " (SSAO mean " << s << ", RTAO mean "
                                             << r << ")");
    CHECK(mae < kSsaoMaxError);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("ao: the Whitted ambient term is AO-modulated, alike on both backends") {
    // No lights: the image is albedo × ambient × A, and A is 0.5 in the corner, 1 on the plane.
    Scene corner = ao_scene("corner.json");
    corner.integrator = "whitted";
    corner.film.width = corner.film.height = 32;
    double gpu_corner = mean_grey(test::render_image(Backend::gpu, corner, 8));
    double cpu_corner = mean_grey(test::render_image(Backend::embree, corner, 8));
    INFO("corner: gpu " << gpu_corner << ", embree " << cpu_corner);
    CHECK(gpu_corner == Approx(0.5).margin(0.02));
    CHECK(gpu_corner == Approx(cpu_corner).margin(2e-3));
    Scene plane = ao_scene("open-plane.json");
    plane.integrator = "whitted";
    plane.film.width = plane.film.height = 32;
    Image open = test::render_image(Backend::gpu, plane, 4);
    // the sky is 1 too, so every pixel is 1
    CHECK(mean_grey(open) == Approx(1.0).margin(1e-4));
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("ao: an SDF scene's AO and SSAO agree on the GPU and in Embree") {
    // The G-buffer and ray-traced AO kernels are compiled with the scene's SDF functions
    // (gpu/scene_kernel.h); Embree marches the same objects as user geometry. A kernel
    // that missed them would hit the floor where Embree hits the CSG object.
    Scene scene = load_scene_file(test::source_path("scenes/sdf/csg.json"));
    REQUIRE_FALSE(scene.sdf_objects.empty());
    scene.film.width = scene.film.height = 32;
    std::vector<shader::GpuGBufferTexel> cg;
    check_ao_backends_agree(scene, &cg);
    const uint32_t sdf_id = shader::prim_global_id(flatten_scene(scene).primitives.back());
    size_t sdf = 0;
    for (const auto& t : cg) sdf += glm::floatBitsToUint(t.normal.w) == sdf_id;
    INFO("pixels on the SDF object: " << sdf);
    CHECK(sdf > 50);
    CHECK_NO_VALIDATION_MESSAGES();
}
