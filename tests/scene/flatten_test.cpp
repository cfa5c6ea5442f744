// Flattening the Scene IR into the GPU's arrays: every material field, textures and their
// texels, per-triangle shading attributes, punctual lights and the frame parameters.
#include "image_fixtures.h"
#include "render/flat_scene.h"
#include "scene_test_util.h"

#include "io/exr.h"

#include <cmath>

using namespace lantern;
using lantern::test::temp_dir;
using lantern::test::write_file;

namespace {

uint32_t bits(float f) {
    return glm::floatBitsToUint(f);
}

} // namespace

TEST_CASE("flatten: every material field reaches the GPU struct", "[flatten]") {
    Scene s = load_scene_json(R"({
      "textures": {"a": {"type": "brick"}, "b": {"type": "wood"}},
      "materials": {
        "metal": {"type": "metal_rough", "albedo": [0.1, 0.2, 0.3], "emission": [4, 5, 6],
                  "two_sided": true, "roughness": 0.7, "metallic": 0.9, "ior": 2.5,
                  "transmission": 0.3, "anisotropy": 0.4, "normal_scale": 0.5,
                  "base_color_texture": "b", "metal_rough_texture": "a",
                  "normal_texture": "b", "emission_texture": "a"},
        "shiny": {"type": "phong", "exponent": 100, "ks": 0.25, "specular_color": [0.5, 0.6, 0.7]},
        "cartoon": {"type": "gooch", "cool": [0.1, 0.2, 0.3], "warm": [0.4, 0.5, 0.6],
                    "alpha": 0.7, "beta": 0.8}
      }})",
                              "f.json", "");
    FlatScene flat = flatten_scene(s);
    REQUIRE(flat.materials.size() == 3);
    const shader::GpuMaterial& metal = flat.materials[0];
    CHECK(glm::vec3(metal.base_color) == glm::vec3(0.1f, 0.2f, 0.3f));
    CHECK(bits(metal.base_color.w) == shader::MATERIAL_METAL_ROUGH);
    CHECK(metal.emission == glm::vec4(4, 5, 6, 1));
    CHECK(metal.params == glm::vec4(0.7f, 0.9f, 2.5f, 0.3f));
    CHECK(metal.params2.x == 0.4f);
    CHECK(metal.params2.w == 0.5f);
    CHECK(bits(metal.textures.x) == 1);
    CHECK(bits(metal.textures.y) == 0);
    CHECK(bits(metal.textures.z) == 1);
    CHECK(bits(metal.textures.w) == 0);

    const shader::GpuMaterial& shiny = flat.materials[1];
    CHECK(bits(shiny.base_color.w) == shader::MATERIAL_PHONG);
    CHECK(shiny.emission.w == 0.0f);
    CHECK(shiny.params2.y == 100.0f);
    CHECK(shiny.params2.z == 0.25f);
    CHECK(glm::vec3(shiny.specular_color) == glm::vec3(0.5f, 0.6f, 0.7f));
    for (int i = 0; i < 4; ++i)
        CHECK(bits(shiny.textures[i]) == shader::NO_TEXTURE);

    const shader::GpuMaterial& cartoon = flat.materials[2];
    CHECK(bits(cartoon.base_color.w) == shader::MATERIAL_GOOCH);
    CHECK(cartoon.gooch_cool == glm::vec4(0.1f, 0.2f, 0.3f, 0.7f));
    CHECK(cartoon.gooch_warm == glm::vec4(0.4f, 0.5f, 0.6f, 0.8f));

    // The material types are the GPU's numbers.
    CHECK(uint32_t(MaterialType::mirror) == shader::MATERIAL_MIRROR);
    CHECK(uint32_t(MaterialType::glass) == shader::MATERIAL_GLASS);
    CHECK(uint32_t(MaterialType::diffuse) == shader::MATERIAL_DIFFUSE);
    CHECK(uint32_t(TextureKind::checker) == shader::TEXTURE_CHECKER);
    CHECK(uint32_t(TextureKind::perlin) == shader::TEXTURE_PERLIN);
    CHECK(uint32_t(TextureKind::wood) == shader::TEXTURE_WOOD);
    CHECK(uint32_t(TextureKind::brick) == shader::TEXTURE_BRICK);
    CHECK(uint32_t(TextureKind::image) == shader::TEXTURE_IMAGE);
}

TEST_CASE("flatten: textures and their texels", "[flatten][textures]") {
    Scene s;
    Texture brick;
    brick.kind = TextureKind::brick;
    brick.color_a = glm::vec3(0.1f, 0.2f, 0.3f);
    brick.color_b = glm::vec3(0.4f, 0.5f, 0.6f);
    brick.scale = 8.0f;
    brick.param = 0.05f;
    Texture first;
    first.kind = TextureKind::image;
    first.width = 2;
    first.height = 1;
    first.texels = {glm::vec4(1), glm::vec4(2)};
    first.srgb_decoded = true;
    Texture second = first;
    second.width = 1;
    second.height = 3;
    second.texels = {glm::vec4(3), glm::vec4(4), glm::vec4(5)};
    second.srgb_decoded = false;
    s.textures = {first, brick, second};
    FlatScene flat = flatten_scene(s);
    REQUIRE(flat.textures.size() == 3);
    // Each image's texels, then its mip levels (2 x 1 -> 1 x 1; 1 x 3 -> 1 x 1).
    REQUIRE(flat.texels.size() == 2 + 1 + 3 + 1);
    CHECK(flat.texels[2] == glm::vec4(1.5f));
    CHECK(flat.texels[3] == glm::vec4(3));
    CHECK(flat.texels[6] == glm::vec4(4));
    const shader::GpuTexture& a = flat.textures[0];
    CHECK(bits(a.info.x) == shader::TEXTURE_IMAGE);
    CHECK(bits(a.info.y) == 0);
    CHECK(bits(a.info.z) == 2);
    CHECK(bits(a.info.w) == 1);
    CHECK(a.color_b.w == 1.0f); // sRGB-decoded
    const shader::GpuTexture& b = flat.textures[1];
    CHECK(bits(b.info.x) == shader::TEXTURE_BRICK);
    CHECK(bits(b.info.z) == 0);
    CHECK(b.color_a == glm::vec4(0.1f, 0.2f, 0.3f, 8.0f));
    CHECK(b.color_b == glm::vec4(0.4f, 0.5f, 0.6f, 0.05f));
    const shader::GpuTexture& c = flat.textures[2];
    CHECK(bits(c.info.y) == 3);
    CHECK(bits(c.info.z) == 1);
    CHECK(bits(c.info.w) == 3);
    CHECK(c.color_b.w == 0.0f);
}

TEST_CASE("flatten: per-triangle shading attributes by global id", "[flatten]") {
    Scene s = load_scene_json(R"({"materials": {"m": {"type": "diffuse"}},
      "shapes": [
        {"type": "sphere", "material": "m", "center": [0, 0, 0], "radius": 1},
        {"type": "quad", "material": "m", "corners": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]},
        {"type": "triangle", "material": "m", "vertices": [[0, 0, 1], [1, 0, 1], [0, 1, 1]]}
      ]})",
                              "f.json", "");
    TriangleMesh smooth;
    smooth.positions = {{0, 0, 2}, {1, 0, 2}, {0, 1, 2}};
    smooth.indices = {0, 1, 2};
    smooth.normals = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    s.meshes.push_back(smooth);
    FlatScene flat = flatten_scene(s);
    // Triangles (2 + 1 + 1) first, then the sphere.
    REQUIRE(flat.primitives.size() == 5);
    REQUIRE(flat.shading.size() == 5);
    // Quad triangle 1 is (c0, c2, c3): uvs (0,0), (1,1), (0,1).
    const shader::GpuTriangleShading& q1 = flat.shading[1];
    CHECK(bits(q1.uv.w) == 2u);
    CHECK(glm::vec2(q1.n0_u0.w, q1.n1_v0.w) == glm::vec2(0, 0));
    CHECK(glm::vec2(q1.n2_u1.w, q1.uv.x) == glm::vec2(1, 1));
    CHECK(glm::vec2(q1.uv.y, q1.uv.z) == glm::vec2(0, 1));
    const shader::GpuTriangleShading& q0 = flat.shading[0];
    CHECK(glm::vec2(q0.n2_u1.w, q0.uv.x) == glm::vec2(1, 0));
    CHECK(bits(flat.shading[2].uv.w) == 2u); // JSON triangles get uvs too
    const shader::GpuTriangleShading& n = flat.shading[3];
    CHECK(bits(n.uv.w) == 1u);
    CHECK(glm::vec3(n.n0_u0) == glm::vec3(1, 0, 0));
    CHECK(glm::vec3(n.n1_v0) == glm::vec3(0, 1, 0));
    CHECK(glm::vec3(n.n2_u1) == glm::vec3(0, 0, 1));
    CHECK(bits(flat.shading[4].uv.w) == 0u); // the sphere
}

TEST_CASE("flatten: punctual lights", "[flatten][lights]") {
    Scene s = load_scene_json(R"({"lights": [
        {"type": "point", "position": [1, 2, 3], "intensity": 4},
        {"type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "intensity": [1, 2, 3],
         "exponent": 16, "cone_angle": 60},
        {"type": "directional", "direction": [0, -1, 0], "irradiance": 3}]})",
                              "f.json", "");
    FlatScene flat = flatten_scene(s);
    REQUIRE(flat.point_lights.size() == 3);
    const shader::GpuPointLight& point = flat.point_lights[0];
    CHECK(point.position == glm::vec4(1, 2, 3, glm::uintBitsToFloat(shader::LIGHT_POINT)));
    CHECK(point.intensity == glm::vec4(4, 4, 4, 0));
    CHECK(point.direction.w == -1.0f);
    const shader::GpuPointLight& spot = flat.point_lights[1];
    CHECK(bits(spot.position.w) == shader::LIGHT_SPOT);
    CHECK(spot.intensity == glm::vec4(1, 2, 3, 16));
    CHECK(glm::vec3(spot.direction) == glm::vec3(0, -1, 0));
    CHECK(spot.direction.w == Approx(0.5f)); // cos 60°
    const shader::GpuPointLight& sun = flat.point_lights[2];
    CHECK(bits(sun.position.w) == shader::LIGHT_DIRECTIONAL);
    CHECK(glm::vec3(sun.intensity) == glm::vec3(3.0f));
    CHECK(glm::vec3(sun.direction) == glm::vec3(0, -1, 0));
    CHECK(sun.direction.w == -1.0f);
}

TEST_CASE("flatten: frame parameters for the integrator and the environment", "[flatten]") {
    Scene plain = load_scene_json(R"({"background": [0.1, 0.2, 0.3]})", "f.json", "");
    shader::FrameParams f = make_frame_params(plain, flatten_scene(plain));
    CHECK(f.integrator == shader::INTEGRATOR_PATH);
    CHECK(f.background == glm::vec4(0.1f, 0.2f, 0.3f, 0.1f)); // w: the default ambient
    CHECK(bits(f.environment.x) == shader::NO_TEXTURE);

    std::string dir = temp_dir("flatten-env");
    Image sky = make_image(4, 2);
    for (uint32_t x = 0; x < 4; ++x)
        sky.set(x, 0, glm::vec3(float(x + 1)));
    write_exr(dir + "/sky.exr", sky, {}, ImageMetadata{});
    write_file(dir + "/scene.json", R"({"integrator": {"type": "whitted", "ambient": 0.3},
        "textures": {"b": {"type": "brick"}},
        "environment": {"file": "sky.exr", "intensity": 2}})");
    Scene s = load_scene_file(dir + "/scene.json");
    FlatScene flat = flatten_scene(s);
    f = make_frame_params(s, flat);
    // The kernel's mode is the integrator object's to set (engine/integrator), not the scene's.
    CHECK(f.integrator == shader::INTEGRATOR_PATH);
    CHECK(s.integrator == "whitted");
    CHECK(s.integrator_place.json_path == "integrator.type");
    CHECK(s.integrator_place.line == 1);
    CHECK(s.integrator_place.column > 1);
    CHECK(f.background.w == 0.3f);
    CHECK(bits(f.environment.x) == 1); // after the brick texture
    CHECK(f.environment.y == 2.0f);
    CHECK(bits(f.environment.z) == 4);
    CHECK(bits(f.environment.w) == 2);
    CHECK(flat.env_cdf_width == 4);
    CHECK_FALSE(flat.env_cdf.empty());
    CHECK(flat.texels.size() == 8);
}
