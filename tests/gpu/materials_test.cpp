// The full path tracer on both backends: every material and light type in one scene, the
// Whitted integrator, environment maps (importance-sampled), and furnaces for MIS.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "io/compare.h"
#include "io/exr.h"
#include "gpu/path_tracer.h"
#include "scene/loader.h"

#include <filesystem>

using namespace lantern;

namespace {

const char* kMixedScene = R"({
  "camera": { "position": [0, 1.2, -4], "look_at": [0, 0.5, 0], "up": [0, 1, 0], "fov": 45 },
  "film": { "width": 48, "height": 48, "spp": 16, "seed": 5 },
  "integrator": { "type": "path", "max_depth": 8 },
  "textures": {
    "bricks": { "type": "brick", "color_a": [0.6, 0.15, 0.1], "color_b": [0.9, 0.9, 0.85], "scale": 4, "mortar": 0.08 },
    "grain": { "type": "wood", "color_a": [0.35, 0.2, 0.08], "color_b": [0.7, 0.5, 0.25], "scale": 3, "octaves": 3 }
  },
  "materials": {
    "floor": { "type": "phong", "albedo": [0.8, 0.8, 0.8], "base_color_texture": "bricks", "exponent": 40, "ks": 0.2 },
    "glass": { "type": "glass", "albedo": [1, 1, 1], "ior": 1.5, "roughness": 0 },
    "frosted": { "type": "glass", "albedo": [0.9, 1, 0.9], "ior": 1.45, "roughness": 0.3 },
    "gold": { "type": "metal_rough", "albedo": [1.0, 0.78, 0.34], "metallic": 1, "roughness": 0.3 },
    "brushed": { "type": "metal_rough", "albedo": [0.9, 0.9, 0.9], "metallic": 1, "roughness": 0.4, "anisotropy": 0.8 },
    "wood": { "type": "diffuse", "albedo": [1, 1, 1], "base_color_texture": "grain" },
    "mirror": { "type": "mirror", "albedo": [0.95, 0.95, 0.95] },
    "lamp": { "type": "diffuse", "albedo": [0.5, 0.5, 0.5], "emission": [12, 11, 10] }
  },
  "shapes": [
    { "type": "quad", "material": "floor", "corners": [[-3, 0, -3], [3, 0, -3], [3, 0, 3], [-3, 0, 3]] },
    { "type": "sphere", "center": [-1.1, 0.5, 0], "radius": 0.5, "material": "glass" },
    { "type": "sphere", "center": [0, 0.5, 0.4], "radius": 0.5, "material": "gold" },
    { "type": "sphere", "center": [1.1, 0.5, 0], "radius": 0.5, "material": "frosted" },
    { "type": "sphere", "center": [0.6, 0.3, -1.0], "radius": 0.3, "material": "brushed" },
    { "type": "sphere", "center": [-0.5, 0.25, -1.2], "radius": 0.25, "material": "wood" },
    { "type": "quad", "material": "mirror", "corners": [[-2, 0, 2], [2, 0, 2], [2, 2, 2], [-2, 2, 2]] },
    { "type": "quad", "material": "lamp", "corners": [[-0.5, 3, -0.5], [-0.5, 3, 0.5], [0.5, 3, 0.5], [0.5, 3, -0.5]] }
  ],
  "lights": [
    { "type": "spot", "position": [2, 3, -2], "direction": [-0.5, -0.7, 0.5], "intensity": [30, 30, 30], "exponent": 8 },
    { "type": "point", "position": [-2, 2.5, -1.5], "intensity": [3, 3, 4] }
  ]
})";

Scene mixed_scene() { return load_scene_json(kMixedScene, "mixed-scene", "."); }

} // namespace

TEST_CASE("glass, glossy, textured and spot-lit objects: GPU agrees with Embree") {
    Scene scene = mixed_scene();
    Image gpu = test::render_image(Backend::gpu, scene, 16);
    Image cpu = test::render_image(Backend::embree, scene, 16);
    CHECK_BACKENDS_AGREE(gpu, cpu);
    CHECK(mean_rgb(cpu).y > 0.05);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("the Whitted integrator: shadowed lights, reflection, refraction, ambient, GPU = Embree") {
    Scene scene = mixed_scene();
    scene.integrator = "whitted";
    Image gpu = test::render_image(Backend::gpu, scene, 4);
    Image cpu = test::render_image(Backend::embree, scene, 4);
    CHECK_BACKENDS_AGREE(gpu, cpu);
    CHECK(mean_rgb(cpu).y > 0.05);
    // without its ambient term, no interreflection: darker than the path tracer's full
    // transport; the ambient term adds albedo × ambient where the surface is diffuse
    scene.ambient = 0.0f;
    double no_ambient = mean_rgb(test::render_image(Backend::gpu, scene, 4)).y;
    CHECK(no_ambient < mean_rgb(test::render_image(Backend::gpu, mixed_scene(), 4)).y);
    CHECK(no_ambient < mean_rgb(gpu).y);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("AOVs: albedo, normal and depth of the first hit") {
    Scene scene = builtin_cornell_box();
    scene.film.width = scene.film.height = 16;
    gpu::PreparedScene tracer_scene(test::gpu_context(), scene);
    gpu::PathTracer tracer(tracer_scene);
    RenderOptions o;
    o.spp = 2;
    std::vector<ImageLayer> layers;
    tracer.render(o, nullptr, &layers);
    REQUIRE(layers.size() == 3);
    // the centre pixel sees the back wall (white, normal towards the camera, z = 559.2)
    size_t centre = 8 * 16 + 8;
    CHECK(layers[0].data[3 * centre] == Approx(0.885809f).margin(1e-4));
    CHECK(layers[1].data[3 * centre + 2] == Approx(-1.0f).margin(1e-3));
    CHECK(layers[2].data[centre] == Approx(559.2f + 800.0f).epsilon(0.01));
    CHECK_NO_VALIDATION_MESSAGES();
}

namespace {

// An equirectangular EXR of w × h texels: value(u, v) for the texel centre.
std::string write_environment(const std::string& dir, uint32_t w, uint32_t h,
                              glm::vec3 (*value)(float u, float v)) {
    Image env = make_image(w, h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) env.set(x, y, value((x + 0.5f) / w, (y + 0.5f) / h));
    std::string path = dir + "/sky.exr";
    write_exr(path, env, {}, ImageMetadata{});
    return path;
}

Scene environment_scene(const std::string& env_path, float albedo) {
    std::string json = R"({
      "camera": { "position": [0, 0, -3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 50 },
      "film": { "width": 32, "height": 32, "spp": 64, "seed": 8 },
      "integrator": { "type": "path", "max_depth": 64 },
      "environment": { "file": ")" + env_path + R"(" },
      "materials": { "m": { "type": "diffuse", "albedo": [)" + std::to_string(albedo) + "," +
                       std::to_string(albedo) + "," + std::to_string(albedo) + R"(] } },
      "shapes": [ { "type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "m" } ]
    })";
    return load_scene_json(json, "environment-scene", ".");
}

} // namespace

TEST_CASE("white furnace under an environment map: importance sampling + MIS keep L = 1") {
    std::string dir = test::temp_dir("env-furnace");
    Scene scene = environment_scene(
        write_environment(dir, 16, 8, [](float, float) { return glm::vec3(1.0f); }), 1.0f);
    glm::dvec3 g = mean_rgb(test::render_image(Backend::gpu, scene, 64));
    glm::dvec3 c = mean_rgb(test::render_image(Backend::embree, scene, 64));
    CHECK(g.x == Approx(1.0).epsilon(0.01));
    CHECK(c.x == Approx(1.0).epsilon(0.01));
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("a sky with a sun: GPU agrees with Embree, and NEE finds the sun") {
    std::string dir = test::temp_dir("env-sun");
    Scene scene = environment_scene(write_environment(dir, 64, 32, [](float u, float v) {
        bool sun = std::abs(u - 0.3f) < 0.03f && std::abs(v - 0.25f) < 0.05f;
        return sun ? glm::vec3(200.0f, 180.0f, 150.0f) : glm::vec3(0.2f, 0.3f, 0.5f) * (1.0f - v);
    }), 0.7f);
    scene.film.width = scene.film.height = 24;
    Image gpu = test::render_image(Backend::gpu, scene, 16);
    Image cpu = test::render_image(Backend::embree, scene, 16);
    // A sun 1000 times the sky: the few rays the two traversals decide differently near the
    // sphere's silhouette carry it, so this scene agrees to 5.5e-6 (means to 3.2e-4).
    CHECK_BACKENDS_AGREE(gpu, cpu, 1e-5, 5e-4);
    // the sphere's sunlit side is far brighter than the sky alone could make it
    float brightest = 0.0f;
    for (float v : gpu.rgb) brightest = std::max(brightest, v);
    CHECK(brightest > 2.0f);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("glTF's clearcoat, sheen and specular layers: GPU agrees with Embree, and they show") {
    // The layers compile into the kernels of the scenes that have them
    // (SCENE_LAYERED_MATERIALS); Embree always evaluates them.
    std::string text = kMixedScene;
    const std::string gold = R"("gold": { "type": "metal_rough", "albedo": [1.0, 0.78, 0.34], "metallic": 1, "roughness": 0.3 })";
    const std::string layered = R"("gold": { "type": "metal_rough", "albedo": [0.6, 0.1, 0.1], "roughness": 0.5, "clearcoat": 1, "clearcoat_roughness": 0.05, "sheen_color": [0.3, 0.9, 0.3], "sheen_roughness": 0.5, "specular": 0.5, "specular_color": [1, 0.5, 0.5] })";
    REQUIRE(text.find(gold) != std::string::npos);
    text.replace(text.find(gold), gold.size(), layered);
    Scene scene = load_scene_json(text, "layered", ".");
    Image gpu = test::render_image(Backend::gpu, scene, 16);
    Image cpu = test::render_image(Backend::embree, scene, 16);
    CHECK_BACKENDS_AGREE(gpu, cpu);
    // Without its layers the sphere looks different.
    for (Material& m : scene.materials)
        if (m.clearcoat > 0.0f) {
            m.clearcoat = 0.0f;
            m.sheen_color = glm::vec3(0.0f);
        }
    const double difference = test::backends_agree(cpu, test::render_image(Backend::embree, scene, 16)).relative_mse;
    INFO("relative MSE against the bare sphere: " << difference);
    CHECK(difference > 1e-3);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("The layers' textures: GPU agrees with Embree, a constant texture is its factor, the coat has its own normal") {
    // glTF's clearcoat, clearcoat roughness, specular, specular colour, sheen colour and
    // sheen roughness textures multiply their factors by the channels the extensions name
    // (R, G, A, rgb, rgb, A); the coat's normal map tilts the coat alone.
    std::string text = kMixedScene;
    const std::string gold = R"("gold": { "type": "metal_rough", "albedo": [1.0, 0.78, 0.34], "metallic": 1, "roughness": 0.3 })";
    const std::string layered = R"("gold": { "type": "metal_rough", "albedo": [0.6, 0.1, 0.1], "roughness": 0.5, "clearcoat": 1, "clearcoat_roughness": 0.2, "sheen_color": [0.3, 0.9, 0.3], "sheen_roughness": 0.5, "specular": 0.5, "specular_color": [1, 0.5, 0.5] })";
    const std::string textures = R"("textures": {)";
    REQUIRE(text.find(gold) != std::string::npos);
    text.replace(text.find(gold), gold.size(), layered);
    text.replace(text.find(textures), textures.size(), R"("textures": {
      "stripes": { "type": "checker", "color_a": [0.9, 0.3, 0.6], "color_b": [0.2, 0.8, 0.1], "scale": 4 },
      "tint": { "type": "checker", "color_a": [0.4, 0.9, 0.1], "color_b": [0.4, 0.9, 0.1] },
      "tilt": { "type": "checker", "color_a": [0.8, 0.5, 0.85], "color_b": [0.3, 0.65, 0.85], "scale": 4 },)");
    const Scene scene = load_scene_json(text, "layer-textures", ".");
    auto texture = [&](const std::string& name) {
        for (size_t i = 0; i < scene.textures.size(); ++i)
            if (scene.textures[i].name == name) return uint32_t(i);
        FAIL("no texture " << name);
        return no_texture;
    };
    auto coated = [](Scene& s) -> Material& {
        for (Material& m : s.materials)
            if (m.clearcoat > 0.0f) return m;
        throw std::logic_error("no coated material");
    };
    auto textured = [&](uint32_t t) {
        Scene s = scene;
        Material& m = coated(s);
        for (uint32_t* slot : {&m.clearcoat_texture, &m.clearcoat_roughness_texture,
                               &m.specular_texture, &m.specular_color_texture,
                               &m.sheen_color_texture, &m.sheen_roughness_texture})
            *slot = t;
        return s;
    };

    // Every slot textured, the coat on its own normal map: the backends agree.
    Scene all = textured(texture("stripes"));
    coated(all).clearcoat_normal_texture = texture("tilt");
    Image gpu = test::render_image(Backend::gpu, all, 16);
    Image cpu = test::render_image(Backend::embree, all, 16);
    CHECK_BACKENDS_AGREE(gpu, cpu);

    // A constant texture is its factor times the channel: the same image, sample for sample.
    Scene scaled = scene;
    Material& m = coated(scaled);
    const glm::vec3 tint(0.4f, 0.9f, 0.1f); // alpha 1
    m.clearcoat *= tint.r;
    m.clearcoat_roughness *= tint.g;
    m.specular_color *= tint;
    m.sheen_color *= tint;
    const Image tinted = test::render_image(Backend::embree, textured(texture("tint")), 16);
    const Image expected = test::render_image(Backend::embree, scaled, 16);
    const double same = test::backends_agree(tinted, expected).relative_mse;
    INFO("relative MSE of the tinted layers against the scaled factors: " << same);
    CHECK(same < 1e-12);
    const double untinted =
        test::backends_agree(expected, test::render_image(Backend::embree, scene, 16)).relative_mse;
    INFO("relative MSE of the scaled factors against the plain ones: " << untinted);
    CHECK(untinted > 1e-4);

    // The coat's normal map changes the coat; the base's normal map does not tilt it.
    Scene own = scene;
    coated(own).clearcoat_normal_texture = texture("tilt");
    Scene base_map = scene;
    coated(base_map).normal_texture = texture("tilt");
    Scene both = base_map;
    coated(both).clearcoat_normal_texture = texture("tilt");
    const Image plain = test::render_image(Backend::embree, scene, 16);
    const double coat_tilt =
        test::backends_agree(test::render_image(Backend::embree, own, 16), plain).relative_mse;
    const double base_only = test::backends_agree(test::render_image(Backend::embree, both, 16),
                                                  test::render_image(Backend::embree, base_map, 16))
                                 .relative_mse;
    INFO("the coat's map alone: " << coat_tilt << "; the coat's map over the base's: " << base_only);
    CHECK(coat_tilt > 1e-4);
    CHECK(base_only > 1e-4);
    CHECK_NO_VALIDATION_MESSAGES();
}
