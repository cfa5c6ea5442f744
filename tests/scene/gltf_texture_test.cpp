// glTF beyond geometry: vertex normals and texture coordinates, textured metallic-roughness
// materials with embedded PNG images, transmission and ior, spot and directional lights.
// The model is written by the test (PNG data URIs made with stb_image_write).
#include "image_fixtures.h"
#include "scene/gltf.h"
#include "scene/image_texture.h"
#include "scene_test_util.h"

#include <cmath>
#include <cstring>

using namespace lantern;
using lantern::test::check_near;
using lantern::test::put;
using lantern::test::base64;
using lantern::test::expect_input_error;
using lantern::test::png_bytes;
using lantern::test::png_data_uri;
using lantern::test::temp_dir;
using lantern::test::write_file;

namespace {

// One quad in the xy plane: 4 positions (48 bytes), 4 normals (48), 4 uvs (32), 6 ushort
// indices (12).
std::string quad_buffer() {
    std::string b;
    float positions[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    float s = float(std::sqrt(0.5));
    float normals[] = {s, 0, s, s, 0, s, 0, 0, 1, 0, 0, 1};
    float uvs[] = {0, 1, 1, 1, 1, 0, 0, 0};
    for (float v : positions)
        put(b, v);
    for (float v : normals)
        put(b, v);
    for (float v : uvs)
        put(b, v);
    for (uint16_t i : {0, 1, 2, 0, 2, 3})
        put(b, i);
    return b;
}

struct Model {
    std::string base_color_texture = R"({"index": 0})";
    std::string extra_images; // appended to "images"
    std::string extra_textures;
    std::string extra_members; // top-level members, each followed by a comma
};

std::string model_json(const Model& m) {
    std::string colour = png_bytes(2, 2, 3, {255, 0, 0, 0, 128, 0, 0, 0, 255, 255, 255, 255});
    std::string flat_normal = png_bytes(1, 1, 3, {128, 128, 255});
    std::string buffer = quad_buffer();
    return R"({
  )" + m.extra_members + R"(
  "asset": {"version": "2.0"},
  "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_transmission", "KHR_materials_ior",
                     "KHR_materials_emissive_strength", "KHR_texture_transform"],
  "extensions": {"KHR_lights_punctual": {"lights": [
    {"name": "torch", "type": "spot", "intensity": 5, "spot": {"outerConeAngle": 0.5}},
    {"name": "sun", "type": "directional", "color": [1, 0.5, 0.5], "intensity": 2}
  ]}},
  "scenes": [{"nodes": [0, 1, 2, 3]}],
  "nodes": [
    {"mesh": 0, "scale": [2, 1, 1]},
    {"mesh": 1, "translation": [0, 0, 5]},
    {"translation": [0, 3, 0], "rotation": [-0.70710678, 0, 0, 0.70710678],
     "extensions": {"KHR_lights_punctual": {"light": 0}}},
    {"rotation": [-0.70710678, 0, 0, 0.70710678],
     "extensions": {"KHR_lights_punctual": {"light": 1}}}
  ],
  "meshes": [
    {"name": "textured", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1,
                                                        "TEXCOORD_0": 2},
                                         "indices": 3, "material": 0}]},
    {"name": "pane", "primitives": [{"attributes": {"POSITION": 0}, "indices": 3,
                                     "material": 1}]}
  ],
  "materials": [
    {"name": "painted",
     "pbrMetallicRoughness": {"baseColorFactor": [0.5, 1, 1, 1], "metallicFactor": 0.5,
                              "roughnessFactor": 0.25,
                              "baseColorTexture": )" +
           m.base_color_texture + R"(,
                              "metallicRoughnessTexture": {"index": 0}},
     "normalTexture": {"index": 1, "scale": 0.5},
     "emissiveTexture": {"index": 0},
     "emissiveFactor": [1, 1, 1],
     "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 3},
                    "KHR_materials_ior": {"ior": 1.7},
                    "KHR_materials_transmission": {"transmissionFactor": 0.2}}},
    {"name": "glass",
     "pbrMetallicRoughness": {"baseColorFactor": [0.9, 1, 0.9, 1], "roughnessFactor": 0.1,
                              "metallicFactor": 0},
     "extensions": {"KHR_materials_transmission": {"transmissionFactor": 0.9}}}
  ],
  "textures": [{"source": 0}, {"source": 1})" +
           m.extra_textures + R"(],
  "images": [{"uri": ")" +
           png_data_uri(colour) + R"("}, {"uri": ")" + png_data_uri(flat_normal) + R"("})" +
           m.extra_images + R"(],
  "buffers": [{"byteLength": )" +
           std::to_string(buffer.size()) + R"(, "uri": "data:application/octet-stream;base64,)" +
           base64(buffer) + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 96, "byteLength": 32},
                  {"buffer": 0, "byteOffset": 128, "byteLength": 12}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
    {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
    {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}
  ]
})";
}

std::string write_model(const std::string& dir, const Model& m = {}) {
    std::string path = dir + "/textured.gltf";
    write_file(path, model_json(m));
    return path;
}

} // namespace

TEST_CASE("gltf: normals (by the inverse transpose) and texture coordinates", "[gltf]") {
    std::vector<std::string> warnings;
    GltfContent c = import_gltf(write_model(temp_dir("gltf-tex")), &warnings);
    CHECK(warnings.empty());
    REQUIRE(c.meshes.size() == 2);
    const TriangleMesh& quad = c.meshes[0];
    REQUIRE(quad.normals.size() == 4);
    REQUIRE(quad.uvs.size() == 4);
    // Scaling x by 2 scales a normal's x by 1/2: (s, 0, s) -> (1, 0, 2) / √5.
    check_near(quad.normals[0], glm::normalize(glm::vec3(0.5f, 0.0f, 1.0f)));
    check_near(quad.normals[2], {0, 0, 1});
    CHECK(quad.uvs[0] == glm::vec2(0, 1));
    CHECK(quad.uvs[2] == glm::vec2(1, 0));
    check_near(quad.positions[1], {2, 0, 0});
    // Without the attributes, none are made up.
    CHECK(c.meshes[1].normals.empty());
    CHECK(c.meshes[1].uvs.empty());
}

TEST_CASE("gltf: textured metallic-roughness materials, transmission and ior", "[gltf]") {
    std::vector<std::string> warnings;
    GltfContent c = import_gltf(write_model(temp_dir("gltf-tex")), &warnings);
    REQUIRE(c.materials.size() == 2);
    const Material& painted = c.materials[c.meshes[0].material];
    CHECK(painted.name == "textured.gltf/painted");
    CHECK(painted.type == MaterialType::metal_rough);
    CHECK(painted.albedo == glm::vec3(0.5f, 1.0f, 1.0f));
    CHECK(painted.metallic == 0.5f);
    CHECK(painted.roughness == 0.25f);
    CHECK(painted.ior == Approx(1.7f));
    CHECK(painted.transmission == Approx(0.2f)); // below 0.5: stays a parameter
    CHECK(painted.emission == glm::vec3(3.0f));
    CHECK(painted.normal_scale == 0.5f);

    // Image 0 is used as a colour (base colour, emission: one sRGB-decoded texture) and as
    // data (metallic-roughness: a linear one); image 1 is a normal map.
    REQUIRE(c.textures.size() == 3);
    REQUIRE(painted.base_color_texture < 3);
    CHECK(painted.emission_texture == painted.base_color_texture);
    CHECK(painted.metal_rough_texture != painted.base_color_texture);
    const Texture& colour = c.textures[painted.base_color_texture];
    const Texture& data = c.textures[painted.metal_rough_texture];
    const Texture& normal = c.textures[painted.normal_texture];
    CHECK(colour.srgb_decoded);
    CHECK_FALSE(data.srgb_decoded);
    CHECK_FALSE(normal.srgb_decoded);
    REQUIRE(colour.texels.size() == 4);
    CHECK(colour.width == 2);
    CHECK(colour.texels[0] == glm::vec4(1, 0, 0, 1));
    CHECK(colour.texels[1].y == Approx(srgb_to_linear(128.0f / 255.0f)));
    CHECK(data.texels[1].y == Approx(128.0f / 255.0f));
    REQUIRE(normal.texels.size() == 1);
    CHECK(normal.texels[0].z == 1.0f);

    const Material& glass = c.materials[c.meshes[1].material];
    CHECK(glass.type == MaterialType::glass);
    CHECK(glass.roughness == Approx(0.1f));
    CHECK(glass.albedo == glm::vec3(0.9f, 1.0f, 0.9f));
    CHECK(glass.transmission == Approx(0.9f));
    CHECK(glass.ior == 1.5f);
}

TEST_CASE("gltf: samplers and KHR_texture_transform give each use of an image its own texture",
          "[gltf]") {
    Model m;
    // Texture 2: image 0 through sampler 0; the base colour reads it scaled, turned a
    // quarter and moved; the emission reads image 0 plainly (texture 0).
    m.extra_textures = R"(, {"source": 0, "sampler": 0})";
    m.extra_members = R"("samplers": [{"wrapS": 33071, "wrapT": 33648, "magFilter": 9728,
                                       "minFilter": 9987}],)";
    m.base_color_texture = R"({"index": 2, "extensions": {"KHR_texture_transform":
        {"offset": [0.5, 0], "rotation": 1.5707963267948966, "scale": [2, 3]}}})";
    std::vector<std::string> warnings;
    GltfContent c = import_gltf(write_model(temp_dir("gltf-sampler"), m), &warnings);
    const Material& painted = c.materials[c.meshes[0].material];
    REQUIRE(painted.base_color_texture != painted.emission_texture);
    const Texture& sampled = c.textures[painted.base_color_texture];
    const Texture& plain = c.textures[painted.emission_texture];
    CHECK(sampled.texels == plain.texels);
    CHECK(sampled.srgb_decoded);
    CHECK(sampled.wrap_u == TextureWrap::clamp);
    CHECK(sampled.wrap_v == TextureWrap::mirror);
    CHECK(sampled.nearest);
    // u' = cos r sx u + sin r sy v + 0.5 = 3 v + 0.5; v' = -sin r sx u + cos r sy v = -2 u.
    const glm::vec2 uv = sampled.uv_matrix * glm::vec2(0.25f, 0.5f) + sampled.uv_offset;
    CHECK(uv.x == Approx(2.0f));
    CHECK(uv.y == Approx(-0.5f));
    CHECK(plain.wrap_u == TextureWrap::repeat);
    CHECK(plain.wrap_v == TextureWrap::repeat);
    CHECK_FALSE(plain.nearest);
    CHECK(plain.uv_matrix == glm::mat2(1.0f));
    CHECK(plain.uv_offset == glm::vec2(0.0f));
    // 3 textures before, plus the sampled variant.
    CHECK(c.textures.size() == 4);

    // A transform that switches to another coordinate set is read: TEXCOORD_1 is, a third
    // set is not (TEXCOORD_0 then, with a warning); an unknown wrap mode is an error at the
    // sampler.
    m.base_color_texture = R"({"index": 2, "extensions": {"KHR_texture_transform":
        {"texCoord": 1}}})";
    warnings.clear();
    c = import_gltf(write_model(temp_dir("gltf-sampler"), m), &warnings);
    CHECK(warnings.empty());
    CHECK(c.textures[c.materials[0].base_color_texture].uv_set == 1);
    m.base_color_texture = R"({"index": 2, "extensions": {"KHR_texture_transform":
        {"texCoord": 2}}})";
    c = import_gltf(write_model(temp_dir("gltf-sampler"), m), &warnings);
    REQUIRE(warnings.size() == 1);
    CHECK_THAT(warnings[0], Catch::Contains("uses TEXCOORD_2; only TEXCOORD_0 and TEXCOORD_1 are read"));
    CHECK(c.textures[c.materials[0].base_color_texture].uv_set == 0);
    m.extra_members = R"("samplers": [{"wrapS": 1234}],)";
    InputError e = expect_input_error(
        [&] { import_gltf(write_model(temp_dir("gltf-sampler"), m), &warnings); });
    CHECK(e.json_path == "samplers[0].wrapS");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("unknown wrap mode 1234"));
}

TEST_CASE("gltf: spot and directional lights shine down their node's -Z", "[gltf]") {
    std::vector<std::string> warnings;
    GltfContent c = import_gltf(write_model(temp_dir("gltf-tex")), &warnings);
    REQUIRE(c.point_lights.size() == 2);
    const PointLight& torch = c.point_lights[0];
    CHECK(torch.type == LightType::spot);
    check_near(torch.position, {0, 3, 0});
    // -90° about X turns -Z into -Y.
    check_near(torch.direction, {0, -1, 0});
    CHECK(torch.cone_cos == Approx(std::cos(0.5)));
    CHECK(torch.intensity == glm::vec3(5.0f));
    const PointLight& sun = c.point_lights[1];
    CHECK(sun.type == LightType::directional);
    check_near(sun.direction, {0, -1, 0});
    CHECK(sun.intensity == glm::vec3(2.0f, 1.0f, 1.0f));
}

TEST_CASE("gltf: textures inside a JSON scene keep pointing at their images", "[gltf]") {
    std::string dir = temp_dir("gltf-tex-json");
    write_model(dir);
    std::string scene = dir + "/scene.json";
    write_file(scene, R"({"textures": {"bricks": {"type": "brick"}},
        "materials": {"wall": {"type": "diffuse", "base_color_texture": "bricks"}},
        "shapes": [{"type": "mesh", "file": "textured.gltf"},
                   {"type": "mesh", "file": "textured.gltf", "name": "again"}],
        "lights": [{"type": "point", "position": [0, 5, 0]}]})");
    Scene s = load_scene_file(scene);
    // bricks, then the model's three textures, once for both shapes.
    REQUIRE(s.textures.size() == 4);
    CHECK(s.textures[0].name == "bricks");
    CHECK(s.materials[0].base_color_texture == 0);
    const Material& painted = s.materials[s.meshes[0].material];
    CHECK(painted.name == "textured.gltf/painted");
    REQUIRE(painted.base_color_texture >= 1);
    REQUIRE(painted.base_color_texture < 4);
    CHECK(s.textures[painted.base_color_texture].srgb_decoded);
    CHECK(s.textures[painted.normal_texture].texels.size() == 1);
    CHECK(s.meshes[2].material == s.meshes[0].material);
    CHECK(s.meshes[0].uvs.size() == 4);
}

TEST_CASE("gltf: broken or missing images fail only when used", "[gltf][errors]") {
    std::string dir = temp_dir("gltf-tex-bad");
    Model unused;
    unused.extra_images = R"(, {"uri": "data:image/png;base64,)" + base64("not an image") +
                          R"("}, {"uri": "missing.png"})";
    unused.extra_textures = R"(, {"source": 2}, {"source": 3})";
    std::vector<std::string> warnings;
    GltfContent fine = import_gltf(write_model(dir, unused), &warnings);
    CHECK(fine.textures.size() == 3);

    Model broken = unused;
    broken.base_color_texture = R"({"index": 2})";
    std::string path = write_model(dir, broken);
    InputError e = expect_input_error([&] { import_gltf(path, &warnings); });
    INFO(e.what());
    CHECK(e.file == path);
    CHECK(e.json_path == "images[2]");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("cannot decode image"));

    Model missing = unused;
    missing.base_color_texture = R"({"index": 3})";
    path = write_model(dir, missing);
    e = expect_input_error([&] { import_gltf(path, &warnings); });
    INFO(e.what());
    CHECK(e.json_path == "images[3]");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("could not be loaded (from 'missing.png')"));

    Model out_of_range;
    out_of_range.base_color_texture = R"({"index": 7})";
    path = write_model(dir, out_of_range);
    e = expect_input_error([&] { import_gltf(path, &warnings); });
    CHECK(e.json_path == "materials[0].pbrMetallicRoughness.baseColorTexture.index");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("texture 7 does not exist"));

    Model second_set;
    second_set.base_color_texture = R"({"index": 0, "texCoord": 1})";
    warnings.clear();
    GltfContent two = import_gltf(write_model(dir, second_set), &warnings);
    CHECK(warnings.empty());
    // The same image through the other set is a texture of its own.
    CHECK(two.textures[two.materials[0].base_color_texture].uv_set == 1);
    CHECK(two.textures[two.materials[0].emission_texture].uv_set == 0);
    CHECK(two.materials[0].base_color_texture != two.materials[0].emission_texture);
}

TEST_CASE("gltf: normals and texture coordinates are bounds-checked", "[gltf][errors]") {
    std::string dir = temp_dir("gltf-tex-attr");
    std::string text = model_json({});
    // Three normals for four positions.
    std::string bad = text;
    size_t at = bad.find(R"({"bufferView": 1, "componentType": 5126, "count": 4)");
    REQUIRE(at != std::string::npos);
    bad.replace(bad.find("\"count\": 4", at), 10, "\"count\": 3");
    write_file(dir + "/bad.gltf", bad);
    InputError e = expect_input_error([&] { import_gltf(dir + "/bad.gltf"); });
    CHECK(e.json_path == "meshes[0].primitives[0].attributes.NORMAL");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("3 normals for 4 positions"));
    // Texture coordinates of the wrong type.
    bad = text;
    at = bad.find(R"({"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"})");
    REQUIRE(at != std::string::npos);
    bad.replace(bad.find("\"VEC2\"", at), 6, "\"VEC3\"");
    write_file(dir + "/bad.gltf", bad);
    e = expect_input_error([&] { import_gltf(dir + "/bad.gltf"); });
    CHECK(e.json_path == "meshes[0].primitives[0].attributes.TEXCOORD_0");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("to have type VEC2"));
}

namespace {

// The model with KHR_materials_clearcoat, _specular and _sheen textures on "painted"
// (`layers` replaces the extensions' members).
std::string layered_model(const std::string& dir, const std::string& layers) {
    std::string text = model_json(Model{});
    const std::string anchor = R"("KHR_materials_ior": {"ior": 1.7},)";
    REQUIRE(text.find(anchor) != std::string::npos);
    text.insert(text.find(anchor) + anchor.size(), layers);
    std::string path = dir + "/layered.gltf";
    write_file(path, text);
    return path;
}

const char* kLayerTextures = R"(
    "KHR_materials_clearcoat": {"clearcoatFactor": 1, "clearcoatTexture": {"index": 0},
                                "clearcoatRoughnessTexture": {"index": 0},
                                "clearcoatNormalTexture": {"index": 1, "scale": 0.25}},
    "KHR_materials_specular": {"specularTexture": {"index": 0},
                               "specularColorTexture": {"index": 0}},
    "KHR_materials_sheen": {"sheenColorFactor": [1, 1, 1], "sheenColorTexture": {"index": 0},
                            "sheenRoughnessTexture": {"index": 0, "extensions": {
                                "KHR_texture_transform": {"offset": [0.5, 0]}}}},)";

} // namespace

TEST_CASE("gltf: the clearcoat, specular and sheen textures are read, colours as sRGB",
          "[gltf]") {
    std::string dir = temp_dir("gltf-layer-textures");
    std::vector<std::string> warnings;
    GltfContent c = import_gltf(layered_model(dir, kLayerTextures), &warnings);
    CHECK(warnings.empty());
    const Material& m = c.materials[c.meshes[0].material];
    REQUIRE(m.clearcoat_texture < c.textures.size());
    // Image 0 as data (clearcoat R, roughness G, specular A) and as colour (specular and
    // sheen rgb): the same two textures the base colour and metal-rough maps made.
    CHECK(m.clearcoat_texture == m.metal_rough_texture);
    CHECK(m.clearcoat_roughness_texture == m.metal_rough_texture);
    CHECK(m.specular_texture == m.metal_rough_texture);
    CHECK(m.specular_color_texture == m.base_color_texture);
    CHECK(m.sheen_color_texture == m.base_color_texture);
    CHECK(c.textures[m.specular_color_texture].srgb_decoded);
    CHECK_FALSE(c.textures[m.clearcoat_texture].srgb_decoded);
    CHECK(m.clearcoat_normal_texture == m.normal_texture);
    CHECK(m.clearcoat_normal_scale == 0.25f);
    // The sheen roughness reads its image through its own transform.
    REQUIRE(m.sheen_roughness_texture < c.textures.size());
    CHECK(c.textures[m.sheen_roughness_texture].uv_offset == glm::vec2(0.5f, 0.0f));
    CHECK_FALSE(c.textures[m.sheen_roughness_texture].srgb_decoded);
    CHECK(m.has_layers());

    // Inside a JSON scene the slots move with the model's textures.
    std::string scene = dir + "/scene.json";
    write_file(scene, R"({"textures": {"bricks": {"type": "brick"}},
        "shapes": [{"type": "mesh", "file": "layered.gltf"}],
        "lights": [{"type": "point", "position": [0, 5, 0]}]})");
    Scene s = load_scene_file(scene);
    const Material& placed = s.materials[s.meshes[0].material];
    CHECK(placed.clearcoat_texture == m.clearcoat_texture + 1);
    CHECK(placed.sheen_roughness_texture == m.sheen_roughness_texture + 1);
    CHECK(placed.clearcoat_normal_texture == m.clearcoat_normal_texture + 1);
}

TEST_CASE("gltf: broken layer textures name their place, and transmissionTexture is warned about",
          "[gltf][errors]") {
    std::string dir = temp_dir("gltf-layer-texture-errors");
    struct Case {
        const char* layers;
        const char* path;
        const char* message;
    };
    const Case cases[] = {
        {R"("KHR_materials_clearcoat": {"clearcoatTexture": {"index": 7}},)",
         "materials[0].extensions.KHR_materials_clearcoat.clearcoatTexture.index", "does not exist"},
        {R"("KHR_materials_sheen": {"sheenColorTexture": 3},)",
         "materials[0].extensions.KHR_materials_sheen.sheenColorTexture", "textureInfo"},
        {R"("KHR_materials_specular": {"specularTexture": {"texCoord": 0}},)",
         "materials[0].extensions.KHR_materials_specular.specularTexture", "no index"},
        {R"("KHR_materials_clearcoat": {"clearcoatNormalTexture": {"index": 1, "scale": "x"}},)",
         "materials[0].extensions.KHR_materials_clearcoat.clearcoatNormalTexture.scale", "finite"},
        {R"("KHR_materials_specular": {"specularColorTexture": {"index": -1}},)",
         "materials[0].extensions.KHR_materials_specular.specularColorTexture.index", "index >= 0"},
    };
    for (const Case& k : cases) {
        INFO(k.layers);
        InputError e = expect_input_error([&] { import_gltf(layered_model(dir, k.layers)); });
        CHECK(e.json_path == k.path);
        CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains(k.message));
    }
    std::string text = model_json(Model{});
    const std::string plain = R"({"transmissionFactor": 0.2})";
    REQUIRE(text.find(plain) != std::string::npos);
    text.replace(text.find(plain), plain.size(),
                 R"({"transmissionFactor": 0.2, "transmissionTexture": {"index": 0}})");
    write_file(dir + "/transmission.gltf", text);
    std::vector<std::string> warnings;
    import_gltf(dir + "/transmission.gltf", &warnings);
    bool warned = false;
    for (const std::string& w : warnings)
        warned = warned || w.find("transmissionTexture") != std::string::npos;
    CHECK(warned);
}
