// What both photon mappers derive from a scene (engine/render/photon_setup.h): settings
// checks, light powers and their pick probabilities, the progressive radius, and the
// integrator keys' errors in scene files.
#include "render/photon_setup.h"
#include "render/ao_settings.h"
#include "render/primitive_bounds.h"

#include "core/error.h"
#include "scene/loader.h"
#include "scene_test_util.h"

#include <cmath>

using namespace lantern;
using lantern::test::check_scene_error_at;

namespace {

const float kPi = 3.14159265358979f;

std::string scene_with(const std::string& integrator, const std::string& lights = "") {
    return R"({"materials": {"lamp": {"type": "diffuse", "emission": [2, 3, 4]}},
 "shapes": [{"type": "quad", "material": "lamp",
             "corners": [[0, 0, 0], [2, 0, 0], [2, 0, 3], [0, 0, 3]]}],
 "lights": [)" +
           lights + R"(],
 "integrator": )" +
           integrator + "}";
}

} // namespace

TEST_CASE("photon setup: settings out of range are InputErrors naming the key") {
    PhotonSettings ok;
    CHECK_NOTHROW(check_photon_settings(ok, "s.json"));
    auto expect = [](PhotonSettings s, const std::string& path) {
        try {
            check_photon_settings(s, "s.json");
            FAIL("no error for " << path);
        } catch (const InputError& e) {
            CHECK(e.json_path == path);
            CHECK(e.file == "s.json");
        }
    };
    PhotonSettings s = ok;
    s.photons = 0;
    expect(s, "integrator.photons");
    s = ok;
    s.radius = -0.5f;
    expect(s, "integrator.photon_radius");
    s.radius = std::nanf("");
    expect(s, "integrator.photon_radius");
    s = ok;
    s.alpha = 1.0f;
    expect(s, "integrator.photon_alpha");
    s.alpha = 0.0f;
    expect(s, "integrator.photon_alpha");
    s = ok;
    s.final_gather = 257;
    expect(s, "integrator.photon_final_gather");
}

TEST_CASE("photon setup: bad photon keys in a scene file name file, path and place") {
    check_scene_error_at(scene_with(R"({"type": "photon", "photons": 0})"), "integrator.photons",
                         "0}", "expected");
    check_scene_error_at(scene_with(R"({"type": "photon", "photon_radius": -1})"),
                         "integrator.photon_radius", "-1", "expected");
    check_scene_error_at(scene_with(R"({"type": "photon", "photon_alpha": 1})"),
                         "integrator.photon_alpha", "1}", "strictly between 0 and 1");
    Scene s =
        load_scene_json(scene_with(R"({"type": "photon", "photons": 1234, "photon_radius": 0.25,
        "photon_alpha": 0.5, "photon_final_gather": 8})"),
                        "good.json", "");
    CHECK(s.integrator == "photon");
    CHECK(s.photon.photons == 1234);
    CHECK(s.photon.radius == 0.25f);
    CHECK(s.photon.alpha == 0.5f);
    CHECK(s.photon.final_gather == 8);
}

TEST_CASE("photon setup: lights emit their power and are picked in proportion to it") {
    Scene scene = load_scene_json(
        scene_with(R"("photon")",
                   R"({"type": "point", "position": [0, 1, 0], "intensity": [1, 1, 1]},
            {"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "intensity": [2, 2, 2],
             "cone_angle": 60, "exponent": 0})"),
        "lights.json", "");
    FlatScene flat = flatten_scene(scene);
    auto lights = photon_lights(flat, scene_bounding_sphere(flat), make_frame_params(scene, flat));
    // the quad (as its triangles), the point light, the spot
    glm::vec3 area(0.0f), point(0.0f), spot(0.0f);
    float p_sum = 0.0f;
    for (const auto& l : lights) {
        uint32_t kind = shader::floatBitsToUint(l.info.x);
        uint32_t index = shader::floatBitsToUint(l.info.y);
        p_sum += l.power.w;
        if (kind == shader::PHOTON_LIGHT_EMITTER)
            area += glm::vec3(l.power);
        else if (index == 0)
            point = glm::vec3(l.power);
        else
            spot = glm::vec3(l.power);
    }
    // area × π × Le (one-sided); 4π I; a hard cone of half-angle 60°: 2π (1 − cos 60°) I
    CHECK(area.x == Approx(6.0f * kPi * 2.0f).epsilon(1e-5));
    CHECK(area.z == Approx(6.0f * kPi * 4.0f).epsilon(1e-5));
    CHECK(point.y == Approx(4.0f * kPi).epsilon(1e-5));
    CHECK(spot.x == Approx(2.0f * kPi * 0.5f * 2.0f).epsilon(1e-4));
    CHECK(p_sum == Approx(1.0f).epsilon(1e-5));
    CHECK(lights.back().info.z == 1.0f);
    const glm::vec3 total = total_photon_power(lights);
    CHECK(total.x == Approx(area.x + point.x + spot.x).epsilon(1e-5));
    for (const auto& l : lights) // probability ∝ summed power
        CHECK(l.power.w ==
              Approx((l.power.x + l.power.y + l.power.z) / (total.x + total.y + total.z))
                  .epsilon(1e-4));
}

TEST_CASE("photon setup: a constant background emits pi R^2 4 pi L from the bounding disc") {
    std::string json = scene_with(R"("photon")");
    json.insert(1, R"("background": [0.5, 1, 2], )");
    Scene scene = load_scene_json(json, "sky.json", "");
    FlatScene flat = flatten_scene(scene);
    const glm::vec4 bounds = scene_bounding_sphere(flat);
    const shader::FrameParams frame = make_frame_params(scene, flat);
    const glm::vec3 e = environment_integral(flat, frame);
    CHECK(e.y == Approx(4.0f * kPi).epsilon(1e-6));
    CHECK(e.z == Approx(8.0f * kPi).epsilon(1e-6));
    auto lights = photon_lights(flat, bounds, frame);
    REQUIRE(lights.size() == 3); // the quad's two triangles and the sky
    const auto& sky = lights.back();
    CHECK(shader::floatBitsToUint(sky.info.x) == shader::PHOTON_LIGHT_ENVIRONMENT);
    CHECK(sky.power.x == Approx(kPi * bounds.w * bounds.w * 4.0f * kPi * 0.5f).epsilon(1e-5));
    // without a background nothing but the quad emits
    scene.background = glm::vec3(0.0f);
    flat = flatten_scene(scene);
    CHECK(photon_lights(flat, bounds, make_frame_params(scene, flat)).size() == 2);
}

TEST_CASE("photon setup: the radius shrinks as r²(i+1) = r²(i) (i + alpha) / (i + 1)") {
    const float r0 = 0.3f, alpha = 2.0f / 3.0f;
    CHECK(progressive_radius(r0, alpha, 0) == Approx(r0));
    double r2 = double(r0) * r0;
    for (uint32_t i = 1; i < 200; ++i) {
        r2 *= (double(i) + alpha) / (double(i) + 1.0);
        CHECK(progressive_radius(r0, alpha, i) == Approx(std::sqrt(r2)).epsilon(1e-4));
    }
    // r² ~ i^(alpha - 1): the radius keeps shrinking, slower than 1/√i
    CHECK(progressive_radius(r0, alpha, 1000) < progressive_radius(r0, alpha, 100));
    CHECK(progressive_radius(r0, alpha, 1000) > r0 / std::sqrt(1000.0f));
}

TEST_CASE("photon setup: automatic radius and table size") {
    Scene scene =
        load_scene_json(scene_with(R"({"type": "photon", "photons": 1000})"), "r.json", "");
    FlatScene flat = flatten_scene(scene);
    // 50 photons in a disc when 1000 spread over the 6 m² quad: π r² = 50 × 6 / 1000
    CHECK(initial_photon_radius(scene.photon, flat) == Approx(std::sqrt(0.3 / kPi)).epsilon(1e-4));
    scene.photon.radius = 0.125f;
    CHECK(initial_photon_radius(scene.photon, flat) == 0.125f);
    CHECK(photon_table_size(1) == 1024);
    CHECK(photon_table_size(5000) == 8192);
    CHECK(photon_table_size(1u << 30) == (1u << 22));
}

TEST_CASE("photon setup: an SDF object far from the origin is bounded by its box alone") {
    // The photon bounds, the BVH and the automatic AO radius all take a primitive's extent
    // from render/primitive_bounds.h; an SDF object's box is p0..p1 (its p2 is no corner, and
    // once added a point near the origin to the photon bounds).
    Scene scene = load_scene_json(R"({"materials": {"m": {"type": "diffuse"}},
        "sdf": [{"material": "m", "root": {"type": "sphere", "radius": 2,
                 "transform": {"translate": [100, 200, 300]}}}]})",
                                  "far.json", ".");
    FlatScene flat = flatten_scene(scene);
    REQUIRE(flat.primitives.size() == 1);
    const glm::vec4 sphere = scene_bounding_sphere(flat);
    INFO("bounding sphere " << sphere.x << " " << sphere.y << " " << sphere.z << " r " << sphere.w);
    CHECK(glm::length(glm::vec3(sphere) - glm::vec3(100, 200, 300)) < 0.1f);
    // the box of a sphere of radius 2 (a little padded): half its diagonal is about 2√3
    CHECK(sphere.w == Approx(2.0f * std::sqrt(3.0f)).epsilon(0.05));
    const Aabb box = primitive_bounds(flat.primitives[0]);
    CHECK(box.min.x == Approx(98.0f).epsilon(0.01));
    CHECK(box.max.z == Approx(302.0f).epsilon(0.01));
    CHECK(resolve_ao_settings(scene.ao, flat).radius == Approx(0.1f * glm::length(box.extent())));
}
