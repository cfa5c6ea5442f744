// glTF as exporters write it, beyond positions, normals and one uv set: vertex colours
// (COLOR_0), a second uv set (TEXCOORD_1), sparse accessors and accessors without a
// bufferView, alphaMode and alphaCutoff; and the errors each of them can give. The models
// are GLBs built here.
#include "scene/gltf.h"
#include "scene/loader.h"

#include "image_fixtures.h"
#include "scene_test_util.h"

#include <cmath>
#include <cstring>

using namespace lantern;
using lantern::test::expect_input_error;
using lantern::test::make_glb;
using lantern::test::put;
using lantern::test::temp_dir;
using lantern::test::write_file;

namespace {

// The BIN chunk: a unit quad's 4 positions (bytes 0..47), 4 RGBA8 colours (48..63), 4
// TEXCOORD_1 pairs (64..95), 6 ushort indices (96..107), the sparse substitution's 2 ubyte
// indices (108..109, padded to 112) and its 2 positions (112..135).
std::string quad_bin(uint8_t first_sparse_index, uint8_t second_sparse_index) {
    std::string b;
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f})
        put(b, v);
    for (uint8_t c : {255, 128, 0, 255, 0, 255, 0, 51, 0, 0, 255, 255, 255, 255, 255, 0})
        put(b, c);
    for (float v : {0.5f, 0.5f, 0.75f, 0.5f, 0.75f, 0.25f, 0.5f, 0.25f})
        put(b, v);
    for (uint16_t i : {0, 1, 2, 0, 2, 3})
        put(b, i);
    put(b, first_sparse_index);
    put(b, second_sparse_index);
    b += std::string(2, '\0');
    for (float v : {2.f, 0.f, 0.f, 0.f, 2.f, 0.f})
        put(b, v);
    return b;
}

struct QuadModel {
    std::string alpha = R"("alphaMode": "MASK", "alphaCutoff": 0.25)";
    std::string position_accessor =
        R"({"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
            "sparse": {"count": 2, "indices": {"bufferView": 4, "componentType": 5121},
                       "values": {"bufferView": 5}}})";
    std::string sparse_values_view = R"({"buffer": 0, "byteOffset": 112, "byteLength": 24})";
    uint8_t sparse_indices[2] = {1, 3};
};

std::string quad_glb(const QuadModel& m) {
    std::string bin = quad_bin(m.sparse_indices[0], m.sparse_indices[1]);
    std::string json = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1, "TEXCOORD_1": 2},
                                  "indices": 3, "material": 0}]}],
      "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 0.75]}, )" +
                       m.alpha + R"(}],
      "accessors": [)" + m.position_accessor + R"(,
        {"bufferView": 1, "componentType": 5121, "normalized": true, "count": 4, "type": "VEC4"},
        {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
        {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}],
      "buffers": [{"byteLength": )" + std::to_string(bin.size()) + R"(}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                      {"buffer": 0, "byteOffset": 48, "byteLength": 16},
                      {"buffer": 0, "byteOffset": 64, "byteLength": 32},
                      {"buffer": 0, "byteOffset": 96, "byteLength": 12},
                      {"buffer": 0, "byteOffset": 108, "byteLength": 2},
                      )" + m.sparse_values_view + R"(]})";
    return make_glb(json, bin);
}

std::string write_quad(const std::string& name, const QuadModel& m = {}) {
    std::string path = temp_dir("gltf-attributes") + "/" + name + ".glb";
    write_file(path, quad_glb(m));
    return path;
}

} // namespace

TEST_CASE("gltf: vertex colours, a second uv set, sparse positions and alpha modes are read",
          "[gltf]") {
    GltfContent c = import_gltf(write_quad("good"));
    REQUIRE(c.meshes.size() == 1);
    const TriangleMesh& mesh = c.meshes[0];
    // Sparse: vertices 1 and 3 are replaced, 0 and 2 keep the view's values.
    REQUIRE(mesh.positions.size() == 4);
    CHECK(mesh.positions[0] == glm::vec3(0, 0, 0));
    CHECK(mesh.positions[1] == glm::vec3(2, 0, 0));
    CHECK(mesh.positions[2] == glm::vec3(1, 1, 0));
    CHECK(mesh.positions[3] == glm::vec3(0, 2, 0));
    // Normalized unsigned bytes: c / 255.
    REQUIRE(mesh.colors.size() == 4);
    CHECK(mesh.colors[0] == glm::vec4(1.0f, 128.0f / 255.0f, 0.0f, 1.0f));
    CHECK(mesh.colors[1] == glm::vec4(0.0f, 1.0f, 0.0f, 51.0f / 255.0f));
    CHECK(mesh.colors[3] == glm::vec4(1.0f, 1.0f, 1.0f, 0.0f));
    REQUIRE(mesh.uvs1.size() == 4);
    CHECK(mesh.uvs1[2] == glm::vec2(0.75f, 0.25f));
    CHECK(mesh.uvs.empty());
    REQUIRE(c.materials.size() == 1);
    CHECK(c.materials[0].alpha_mode == AlphaMode::mask);
    CHECK(c.materials[0].alpha_cutoff == 0.25f);
    CHECK(c.materials[0].alpha == 0.75f);

    QuadModel blend;
    blend.alpha = R"("alphaMode": "BLEND")";
    CHECK(import_gltf(write_quad("blend", blend)).materials[0].alpha_mode == AlphaMode::blend);
    QuadModel opaque;
    opaque.alpha = R"("alphaMode": "OPAQUE")";
    CHECK(import_gltf(write_quad("opaque", opaque)).materials[0].alpha_mode == AlphaMode::opaque);

    // An accessor without a bufferView is zeros, here with its sparse substitution on top.
    QuadModel zeros;
    zeros.position_accessor =
        R"({"componentType": 5126, "count": 4, "type": "VEC3",
            "sparse": {"count": 2, "indices": {"bufferView": 4, "componentType": 5121},
                       "values": {"bufferView": 5}}})";
    const TriangleMesh z = import_gltf(write_quad("zeros", zeros)).meshes[0];
    CHECK(z.positions[0] == glm::vec3(0.0f));
    CHECK(z.positions[1] == glm::vec3(2, 0, 0));
    CHECK(z.positions[2] == glm::vec3(0.0f));
}

TEST_CASE("gltf: broken sparse accessors and alpha modes are InputErrors naming the place",
          "[gltf][errors]") {
    const std::string at = "meshes[0].primitives[0].attributes.POSITION (accessor 0.sparse)";
    auto check = [](const std::string& path, const std::string& json_path,
                    const std::string& message) {
        InputError e = expect_input_error([&] { load_scene_file(path); });
        CHECK(e.file == path);
        CHECK(e.json_path == json_path);
        CHECK_THAT(e.what_is_wrong, Catch::Contains(message));
    };
    QuadModel m;
    m.sparse_indices[0] = 3;
    m.sparse_indices[1] = 1;
    check(write_quad("decreasing", m), at, "sparse index 1 is 1, not greater than the one before");
    m.sparse_indices[0] = 1;
    m.sparse_indices[1] = 9;
    check(write_quad("past", m), at, "sparse index 1 is 9, past the accessor's 4 elements");
    // Two VEC3 floats need 24 bytes; the values' view has 20.
    QuadModel short_values;
    short_values.sparse_values_view = R"({"buffer": 0, "byteOffset": 112, "byteLength": 20})";
    check(write_quad("short", short_values), at,
          "sparse values (2 of 12 bytes at offset 0) do not fit in bufferView 5 of 20 bytes");
    // The values' view itself past the buffer.
    QuadModel outside;
    outside.sparse_values_view = R"({"buffer": 0, "byteOffset": 112, "byteLength": 400})";
    check(write_quad("outside", outside), at, "bufferView 5 (bytes 112 + 400) lies outside its buffer");
    QuadModel no_view;
    no_view.position_accessor = R"({"componentType": 5126, "count": 4, "type": "VEC3"})";
    check(write_quad("no-view", no_view), "meshes[0].primitives[0].attributes.POSITION",
          "accessor 0 has no bufferView and is not sparse");
    // Zeros need no bytes in the file, so a huge count is charged to the memory budget.
    QuadModel huge;
    huge.position_accessor =
        R"({"componentType": 5126, "count": 4000000000, "type": "VEC3",
            "sparse": {"count": 2, "indices": {"bufferView": 4, "componentType": 5121},
                       "values": {"bufferView": 5}}})";
    check(write_quad("huge", huge), "meshes[0].primitives[0].attributes.POSITION",
          "more than the memory budget");
    QuadModel bad_mode;
    bad_mode.alpha = R"("alphaMode": "CUTOUT")";
    check(write_quad("mode", bad_mode), "materials[0].alphaMode",
          "unknown alphaMode 'CUTOUT' (expected OPAQUE, MASK or BLEND)");
    QuadModel bad_cutoff;
    bad_cutoff.alpha = R"("alphaMode": "MASK", "alphaCutoff": -1)";
    check(write_quad("cutoff", bad_cutoff), "materials[0].alphaCutoff",
          "alphaCutoff must be a number >= 0");
}

TEST_CASE("gltf: KHR_materials_volume attenuates inside thick glass, and KHR_materials_unlit emits "
          "its base colour", "[gltf]") {
    QuadModel volume;
    volume.alpha = R"("extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
        "KHR_materials_volume": {"thicknessFactor": 0.5, "attenuationDistance": 2,
                                 "attenuationColor": [0.5, 0.25, 1]}})";
    Material m = import_gltf(write_quad("volume", volume)).materials[0];
    CHECK(m.type == MaterialType::glass);
    CHECK(m.attenuation_distance == 2.0f);
    CHECK(m.attenuation_color == glm::vec3(0.5f, 0.25f, 1.0f));
    // A thickness of 0 is a thin wall: no volume.
    QuadModel thin = volume;
    thin.alpha = R"("extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
        "KHR_materials_volume": {"attenuationDistance": 2, "attenuationColor": [0.5, 0.25, 1]}})";
    CHECK(std::isinf(import_gltf(write_quad("thin", thin)).materials[0].attenuation_distance));
    QuadModel bad = volume;
    bad.alpha = R"("extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
        "KHR_materials_volume": {"thicknessFactor": 1, "attenuationColor": [0.5, 2, 1]}})";
    InputError e = expect_input_error([&] { import_gltf(write_quad("bad-volume", bad)); });
    CHECK(e.json_path == "materials[0].extensions.KHR_materials_volume.attenuationColor");

    QuadModel unlit;
    unlit.alpha = R"("extensions": {"KHR_materials_unlit": {}})";
    Material u = import_gltf(write_quad("unlit", unlit)).materials[0];
    CHECK(u.type == MaterialType::diffuse);
    CHECK(u.albedo == glm::vec3(0.0f));
    CHECK(u.emission == glm::vec3(1.0f, 0.5f, 0.25f)); // the base colour factor
}

TEST_CASE("gltf: KHR_materials_clearcoat, _sheen and _specular factors are read", "[gltf]") {
    QuadModel layered;
    layered.alpha = R"("extensions": {
        "KHR_materials_clearcoat": {"clearcoatFactor": 0.8, "clearcoatRoughnessFactor": 0.2},
        "KHR_materials_sheen": {"sheenColorFactor": [0.9, 0.5, 0.1], "sheenRoughnessFactor": 0.6},
        "KHR_materials_specular": {"specularFactor": 0.4, "specularColorFactor": [1, 2, 0.5]}})";
    std::vector<std::string> warnings;
    Material m = import_gltf(write_quad("layered", layered), &warnings).materials[0];
    CHECK(m.type == MaterialType::metal_rough);
    CHECK(m.clearcoat == 0.8f);
    CHECK(m.clearcoat_roughness == 0.2f);
    CHECK(m.sheen_color == glm::vec3(0.9f, 0.5f, 0.1f));
    CHECK(m.sheen_roughness == 0.6f);
    CHECK(m.specular == 0.4f);
    CHECK(m.specular_color == glm::vec3(1.0f, 2.0f, 0.5f));
    CHECK(warnings.empty());
    CHECK(m.clearcoat_texture == no_texture); // (textures: gltf_texture_test.cpp)
    // Defaults: no coat, no sheen, glTF's specular of 1 and white.
    Material d = import_gltf(write_quad("plain")).materials[0];
    CHECK(d.clearcoat == 0.0f);
    CHECK(d.sheen_color == glm::vec3(0.0f));
    CHECK(d.specular == 1.0f);
    CHECK(d.specular_color == glm::vec3(1.0f));
    QuadModel bad = layered;
    bad.alpha = R"("extensions": {"KHR_materials_sheen": {"sheenColorFactor": [0.9, 1.5, 0.1]}})";
    InputError e = expect_input_error([&] { import_gltf(write_quad("bad-sheen", bad)); });
    CHECK(e.json_path == "materials[0].extensions.KHR_materials_sheen.sheenColorFactor");
}
