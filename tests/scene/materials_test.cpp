// JSON materials of every type, punctual lights and the Whitted settings: what they read
// into the Scene IR, their defaults, and the errors of bad values.
#include "scene_test_util.h"

#include <cmath>

using namespace lantern;
using lantern::test::check_scene_error_at;

namespace {

Scene load(const std::string& text) {
    return load_scene_json(text, "m.json", "");
}

const Material& named(const Scene& s, const std::string& name) {
    for (const Material& m : s.materials) {
        if (m.name == name) return m;
    }
    FAIL("no material " << name);
    return s.materials.front();
}

std::string material(const std::string& body) {
    return R"({"textures": {"bricks": {"type": "brick"}}, "materials": {"m": )" + body + "}}";
}

} // namespace

TEST_CASE("materials: every type reads its parameters", "[materials]") {
    Scene s = load(R"({
      "textures": {"bricks": {"type": "brick"}, "bumps": {"type": "perlin"}},
      "materials": {
        "matte":   {"type": "diffuse", "albedo": [0.5, 0.4, 0.3]},
        "plastic": {"type": "phong", "albedo": [0.4, 0.4, 0.4], "exponent": 64, "ks": 0.3,
                    "specular_color": [1, 0.9, 0.8]},
        "brushed": {"type": "metal_rough", "albedo": [0.9, 0.6, 0.2], "roughness": 0.3,
                    "metallic": 1, "anisotropy": -0.8, "ior": 1.4, "transmission": 0.2,
                    "metal_rough_texture": "bumps"},
        "silver":  {"type": "mirror"},
        "water":   {"type": "glass", "ior": 1.33},
        "frosted": {"type": "glass", "roughness": 0.2, "albedo": [0.9, 1, 0.9]},
        "sketch":  {"type": "gooch", "albedo": [0.2, 0.3, 0.4], "cool": [0, 0, 0.5],
                    "warm": [0.5, 0.5, 0], "alpha": 0.2, "beta": 0.6},
        "wall":    {"type": "diffuse", "base_color_texture": "bricks", "normal_texture": "bumps",
                    "normal_scale": 0.5, "emission_texture": "bricks", "emission": [1, 1, 1],
                    "two_sided": true}
      }})");
    REQUIRE(s.materials.size() == 8);

    const Material& matte = named(s, "matte");
    CHECK(matte.type == MaterialType::diffuse);
    CHECK(matte.albedo == glm::vec3(0.5f, 0.4f, 0.3f));
    CHECK(matte.base_color_texture == no_texture);
    CHECK(matte.normal_texture == no_texture);

    const Material& plastic = named(s, "plastic");
    CHECK(plastic.type == MaterialType::phong);
    CHECK(plastic.phong_exponent == 64.0f);
    CHECK(plastic.phong_ks == 0.3f);
    CHECK(plastic.specular_color == glm::vec3(1.0f, 0.9f, 0.8f));

    const Material& brushed = named(s, "brushed");
    CHECK(brushed.type == MaterialType::metal_rough);
    CHECK(brushed.roughness == 0.3f);
    CHECK(brushed.metallic == 1.0f);
    CHECK(brushed.anisotropy == -0.8f);
    CHECK(brushed.ior == 1.4f);
    CHECK(brushed.transmission == 0.2f);
    CHECK(brushed.metal_rough_texture == 1);

    // Mirrors and glass are clear unless tinted, and glass is smooth unless given roughness.
    const Material& silver = named(s, "silver");
    CHECK(silver.type == MaterialType::mirror);
    CHECK(silver.albedo == glm::vec3(1.0f));
    const Material& water = named(s, "water");
    CHECK(water.type == MaterialType::glass);
    CHECK(water.ior == 1.33f);
    CHECK(water.roughness == 0.0f);
    CHECK(water.albedo == glm::vec3(1.0f));
    CHECK(water.transmission == 1.0f);
    const Material& frosted = named(s, "frosted");
    CHECK(frosted.roughness == 0.2f);
    CHECK(frosted.ior == 1.5f);
    CHECK(frosted.albedo == glm::vec3(0.9f, 1.0f, 0.9f));

    const Material& sketch = named(s, "sketch");
    CHECK(sketch.type == MaterialType::gooch);
    CHECK(sketch.gooch_cool == glm::vec3(0.0f, 0.0f, 0.5f));
    CHECK(sketch.gooch_warm == glm::vec3(0.5f, 0.5f, 0.0f));
    CHECK(sketch.gooch_alpha == 0.2f);
    CHECK(sketch.gooch_beta == 0.6f);

    const Material& wall = named(s, "wall");
    CHECK(wall.base_color_texture == 0);
    CHECK(wall.normal_texture == 1);
    CHECK(wall.emission_texture == 0);
    CHECK(wall.normal_scale == 0.5f);
    CHECK(wall.two_sided);
}

TEST_CASE("materials: defaults follow the notes and glTF", "[materials]") {
    Scene s = load(R"({"materials": {
        "p": {"type": "phong"}, "g": {"type": "gooch"}, "r": {"type": "metal_rough"}}})");
    const Material& p = named(s, "p");
    CHECK(p.albedo == glm::vec3(0.8f));
    CHECK(p.phong_exponent == 32.0f);
    CHECK(p.phong_ks == 0.5f);
    CHECK(p.specular_color == glm::vec3(1.0f));
    // The notes' Gooch shader: Cool (0, 0, 0.6), Warm (0.6, 0, 0), DiffuseCool = DiffuseWarm
    // = 0.3.
    const Material& g = named(s, "g");
    CHECK(g.gooch_cool == glm::vec3(0.0f, 0.0f, 0.6f));
    CHECK(g.gooch_warm == glm::vec3(0.6f, 0.0f, 0.0f));
    CHECK(g.gooch_alpha == 0.3f);
    CHECK(g.gooch_beta == 0.3f);
    const Material& r = named(s, "r");
    CHECK(r.roughness == 0.5f);
    CHECK(r.metallic == 0.0f);
    CHECK(r.ior == 1.5f);
    CHECK(r.transmission == 0.0f);
    CHECK(r.anisotropy == 0.0f);
    CHECK(r.normal_scale == 1.0f);
}

TEST_CASE("materials: values out of range and keys of other types are errors", "[materials]") {
    check_scene_error_at(material(R"({"type": "metal_rough", "roughness": 1.5})"),
                         "materials.m.roughness", "1.5",
                         "expected a number in [0, 1] but found 1.5");
    check_scene_error_at(material(R"({"type": "glass", "ior": 0.5})"), "materials.m.ior", "0.5",
                         "expected a number in [1, 4] but found 0.5");
    check_scene_error_at(material(R"({"type": "metal_rough", "ior": 4.5})"), "materials.m.ior",
                         "4.5", "expected a number in [1, 4] but found 4.5");
    check_scene_error_at(material(R"({"type": "metal_rough", "anisotropy": -2})"),
                         "materials.m.anisotropy", "-2", "expected a number in [-1, 1]");
    check_scene_error_at(material(R"({"type": "metal_rough", "transmission": 2})"),
                         "materials.m.transmission", "2}", "expected a number in [0, 1]");
    check_scene_error_at(material(R"({"type": "metal_rough", "metallic": -0.1})"),
                         "materials.m.metallic", "-0.1", "expected a number in [0, 1]");
    check_scene_error_at(material(R"({"type": "phong", "ks": 1.2})"), "materials.m.ks", "1.2",
                         "expected a number in [0, 1]");
    check_scene_error_at(material(R"({"type": "phong", "exponent": -1})"), "materials.m.exponent",
                         "-1", "expected a number in [0, 100000]");
    check_scene_error_at(material(R"({"type": "gooch", "cool": [0, 0, 2]})"), "materials.m.cool[2]",
                         "2]", "expected a number in [0, 1]");
    check_scene_error_at(material(R"({"type": "diffuse", "normal_scale": -1})"),
                         "materials.m.normal_scale", "-1", "expected a number in [0, 10]");
    // Each type accepts its own keys only.
    check_scene_error_at(material(R"({"type": "diffuse", "roughness": 0.5})"),
                         "materials.m.roughness", "\"roughness\"", "unknown key 'roughness'");
    check_scene_error_at(material(R"({"type": "metal_rough", "exponent": 8})"),
                         "materials.m.exponent", "\"exponent\"", "unknown key 'exponent'");
    check_scene_error_at(material(R"({"type": "phong", "metal_rough_texture": "bricks"})"),
                         "materials.m.metal_rough_texture", "\"metal_rough_texture\"",
                         "unknown key 'metal_rough_texture'");
    check_scene_error_at(material(R"({"type": "glass", "metallic": 1})"), "materials.m.metallic",
                         "\"metallic\"", "unknown key 'metallic'");
    check_scene_error_at(material(R"({"type": "mirror", "roughnes": 0})"), "materials.m.roughnes",
                         "\"roughnes\"", "unknown key 'roughnes'");
}

TEST_CASE("materials: alpha_mode, opacity and alpha_cutoff, as glTF's alpha", "[materials]") {
    Scene s = load(R"({"materials": {
        "leaf": {"type": "diffuse", "alpha_mode": "mask", "alpha_cutoff": 0.3},
        "veil": {"type": "glass", "alpha_mode": "blend", "opacity": 0.25},
        "wall": {"type": "phong"}}})");
    CHECK(named(s, "leaf").alpha_mode == AlphaMode::mask);
    CHECK(named(s, "leaf").alpha_cutoff == 0.3f);
    CHECK(named(s, "leaf").alpha == 1.0f);
    CHECK(named(s, "veil").alpha_mode == AlphaMode::blend);
    CHECK(named(s, "veil").alpha == 0.25f);
    CHECK(named(s, "wall").alpha_mode == AlphaMode::opaque);
    CHECK(named(s, "wall").alpha_cutoff == 0.5f);
    check_scene_error_at(material(R"({"type": "diffuse", "alpha_mode": "cutout"})"),
                         "materials.m.alpha_mode", "\"cutout\"",
                         "unknown alpha_mode 'cutout' (expected one of: opaque, mask, blend)");
    check_scene_error_at(material(R"({"type": "diffuse", "opacity": 1.5})"), "materials.m.opacity",
                         "1.5", "expected a number in [0, 1]");
    check_scene_error_at(material(R"({"type": "diffuse", "alpha_cutoff": -0.5})"),
                         "materials.m.alpha_cutoff", "-0.5", "expected a number in [0, 1]");
}

TEST_CASE("materials: texture names must be defined", "[materials][textures]") {
    check_scene_error_at(material(R"({"type": "diffuse", "base_color_texture": "brick"})"),
                         "materials.m.base_color_texture", "\"brick\"}}}",
                         "unknown texture 'brick' (defined: bricks)");
    check_scene_error_at(R"({"materials": {"m": {"type": "diffuse", "normal_texture": "bumps"}}})",
                         "materials.m.normal_texture", "\"bumps\"",
                         "unknown texture 'bumps' (no textures are defined)");
    check_scene_error_at(material(R"({"type": "diffuse", "emission_texture": 3})"),
                         "materials.m.emission_texture", "3}", "expected a string");
}

TEST_CASE("lights: point, spot and directional", "[lights]") {
    Scene s = load(R"({"lights": [
        {"type": "point", "position": [1, 2, 3], "intensity": [1, 2, 3]},
        {"type": "spot", "position": [0, 4, 0], "direction": [0, -2, 0], "intensity": 10,
         "exponent": 8, "cone_angle": 30},
        {"type": "spot", "position": [0, 4, 0], "direction": [1, 0, 0]},
        {"type": "directional", "direction": [0, 0, 3], "irradiance": [2, 2, 2]},
        {"type": "directional", "direction": [1, -1, 0], "intensity": 4}
      ]})");
    REQUIRE(s.point_lights.size() == 5);
    const PointLight& point = s.point_lights[0];
    CHECK(point.type == LightType::point);
    CHECK(point.position == glm::vec3(1, 2, 3));
    CHECK(point.intensity == glm::vec3(1, 2, 3));
    CHECK(point.spot_exponent == 0.0f);
    CHECK(point.cone_cos == -1.0f);

    const PointLight& spot = s.point_lights[1];
    CHECK(spot.type == LightType::spot);
    CHECK(spot.direction == glm::vec3(0, -1, 0)); // normalized
    CHECK(spot.intensity == glm::vec3(10.0f));
    CHECK(spot.spot_exponent == 8.0f);
    CHECK(spot.cone_cos == Approx(std::sqrt(3.0) / 2.0)); // cos 30°
    // Neither falloff nor cone: a spot light is then a point light with an axis.
    CHECK(s.point_lights[2].spot_exponent == 0.0f);
    CHECK(s.point_lights[2].cone_cos == -1.0f);

    const PointLight& sun = s.point_lights[3];
    CHECK(sun.type == LightType::directional);
    CHECK(sun.direction == glm::vec3(0, 0, 1));
    CHECK(sun.intensity == glm::vec3(2.0f));
    CHECK(s.point_lights[4].intensity == glm::vec3(4.0f));
    CHECK(s.point_lights[4].direction.x == Approx(std::sqrt(0.5)));
    CHECK(s.has_emitters());
}

TEST_CASE("lights: bad spot and directional lights", "[lights][errors]") {
    check_scene_error_at(R"({"lights": [{"type": "spot", "position": [0, 0, 0]}]})", "lights[0]",
                         "{\"type\"", "missing required key 'direction'");
    check_scene_error_at(
        R"({"lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, 0, 0]}]})",
        "lights[0].direction", "[0, 0, 0]}", "expected a nonzero direction");
    check_scene_error_at(
        R"({"lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0], "cone_angle": 0}]})",
        "lights[0].cone_angle", "0}", "expected a number > 0");
    check_scene_error_at(
        R"({"lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0], "cone_angle": 200}]})",
        "lights[0].cone_angle", "200", "expected a half-angle in (0, 180] degrees");
    check_scene_error_at(
        R"({"lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0], "exponent": -1}]})",
        "lights[0].exponent", "-1}", "expected a number in [0, 10000]");
    check_scene_error_at(R"({"lights": [{"type": "directional", "position": [0, 0, 0]}]})",
                         "lights[0].position", "\"position\"", "unknown key 'position'");
    check_scene_error_at(
        R"({"lights": [{"type": "directional", "direction": [0, -1, 0], "irradiance": 1, "intensity": 1}]})",
        "lights[0].intensity", "\"intensity\": 1}", "cannot be combined with 'irradiance'");
    check_scene_error_at(
        R"({"lights": [{"type": "point", "position": [0, 0, 0], "direction": [0, -1, 0]}]})",
        "lights[0].direction", "\"direction\"", "unknown key 'direction'");
}

TEST_CASE("integrator: whitted and its ambient term", "[loader]") {
    Scene defaults = load("{}");
    CHECK(defaults.ambient == 0.1f);
    Scene s = load(R"({"integrator": {"type": "whitted", "max_depth": 5, "ambient": 0.25}})");
    CHECK(s.integrator == "whitted");
    CHECK(s.max_depth == 5);
    CHECK(s.ambient == 0.25f);
    check_scene_error_at(R"({"integrator": {"type": "whitted", "ambient": -1}})",
                         "integrator.ambient", "-1", "expected a number >= 0");
}
