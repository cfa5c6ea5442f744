#include "scene/gltf.h"
#include "scene/loader.h"

#include "scene_test_util.h"

#include <cmath>
#include <cstring>
#include <filesystem>

using namespace lantern;
using lantern::test::check_near;
using lantern::test::expect_input_error;
using lantern::test::read_file;
using lantern::test::scene_fixture;
using lantern::test::shared_data_path;
using lantern::test::write_file;

namespace {

// The framing rule for models without a camera, restated independently.
void check_framed(const Scene& s, glm::vec3 lo, glm::vec3 hi) {
    glm::vec3 centre = 0.5f * (lo + hi);
    float distance = 0.5f * glm::length(hi - lo) / std::sin(glm::radians(20.0f));
    glm::vec3 from = glm::normalize(glm::vec3(0.3f, 0.35f, 1.0f));
    check_near(s.camera.position, centre + from * distance, 1e-4f);
    check_near(s.camera.direction, -from);
    check_near(s.camera.up, {0, 1, 0});
    CHECK(camera_vfov_degrees(s.camera) == Approx(40.0f));
}

// A glTF whose only primitive is a line strip (mode 3), with the quad fixture's buffer.
const char* lines_only_gltf = R"({
  "asset": {"version": "2.0"},
  "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 3}]}],
  "buffers": [{"byteLength": 60, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAACAPwAAgD8AAAAAAAAAAAAAgD8AAAAAAAABAAIAAAACAAMA"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"}]
})";

} // namespace

TEST_CASE("gltf: node transforms, materials, lights and skipped primitives", "[gltf]") {
    std::vector<std::string> warnings;
    GltfContent c = import_gltf(scene_fixture("quad.gltf"), &warnings);
    REQUIRE(warnings.size() == 1);
    CHECK_THAT(warnings[0], Catch::Contains("skipping meshes[0].primitives[1] with mode 1"));
    // Mesh 0 has a triangle primitive and a line primitive (skipped with a warning);
    // mesh 1 is a non-indexed triangle under a mirroring matrix.
    REQUIRE(c.meshes.size() == 2);
    const TriangleMesh& quad = c.meshes[0];
    CHECK(quad.name == "quad.gltf/quad#0");
    REQUIRE(quad.positions.size() == 4);
    // parent translation (0,1,0) · child rotation 90° about Z · scale 2
    check_near(quad.positions[0], {0, 1, 0});
    check_near(quad.positions[1], {0, 3, 0});
    check_near(quad.positions[2], {-2, 3, 0});
    check_near(quad.positions[3], {-2, 1, 0});
    CHECK(quad.indices == std::vector<uint32_t>{0, 1, 2, 0, 2, 3});

    const TriangleMesh& mirrored = c.meshes[1];
    CHECK(mirrored.name == "quad.gltf/triangle");
    check_near(mirrored.positions[0], {10, 0, 0});
    check_near(mirrored.positions[1], {9, 0, 0});
    check_near(mirrored.positions[2], {9, 1, 0});
    CHECK(mirrored.indices == std::vector<uint32_t>{0, 2, 1}); // the front stays in front

    REQUIRE(c.materials.size() == 2);
    CHECK(c.materials[quad.material].name == "quad.gltf/glow");
    CHECK(c.materials[quad.material].albedo == glm::vec3(0.5f, 0.25f, 1.0f));  // clamped
    CHECK(c.materials[quad.material].emission == glm::vec3(4.0f, 2.0f, 0.0f)); // x emissiveStrength
    // glTF materials are metallic-roughness, with the spec's defaults (1, 1) when unset.
    CHECK(c.materials[quad.material].type == MaterialType::metal_rough);
    CHECK(c.materials[quad.material].metallic == 1.0f);
    CHECK(c.materials[quad.material].roughness == 1.0f);
    CHECK(c.materials[quad.material].base_color_texture == no_texture);
    CHECK(c.textures.empty());
    CHECK(c.materials[mirrored.material].name == "quad.gltf/default");
    CHECK(c.materials[mirrored.material].albedo == glm::vec3(0.8f));
    CHECK(c.materials[mirrored.material].emission == glm::vec3(0.0f));
    CHECK(c.materials[mirrored.material].type == MaterialType::diffuse);

    // The point light, and the spot light with glTF's default outer cone (pi/4), shining
    // down its node's -Z.
    REQUIRE(c.point_lights.size() == 2);
    CHECK(c.point_lights[0].type == LightType::point);
    check_near(c.point_lights[0].position, {0, 5, 0});
    check_near(c.point_lights[0].intensity, {8, 4, 2});
    CHECK(c.point_lights[1].type == LightType::spot);
    check_near(c.point_lights[1].position, {0, 6, 0});
    check_near(c.point_lights[1].direction, {0, 0, -1});
    CHECK(c.point_lights[1].cone_cos == Approx(std::cos(0.25 * 3.14159265358979)));
    CHECK(c.point_lights[1].spot_exponent == 0.0f);
    CHECK_FALSE(c.camera);
}

TEST_CASE("gltf: a .glb holds the same model as its .gltf twin", "[gltf]") {
    std::vector<std::string> quiet;
    GltfContent text = import_gltf(scene_fixture("quad.gltf"), &quiet);
    GltfContent binary = import_gltf(scene_fixture("quad.glb"), &quiet);
    REQUIRE(binary.meshes.size() == text.meshes.size());
    for (size_t i = 0; i < text.meshes.size(); ++i) {
        CHECK(binary.meshes[i].positions == text.meshes[i].positions);
        CHECK(binary.meshes[i].indices == text.meshes[i].indices);
    }
    CHECK(binary.materials[0].name == "quad.glb/glow");
}

TEST_CASE("gltf: a model as a whole scene gets a framing camera", "[gltf]") {
    Scene s = load_scene_file(scene_fixture("quad.gltf"));
    CHECK(s.source == scene_fixture("quad.gltf"));
    CHECK(s.triangle_count() == 3);
    check_framed(s, {-2, 0, 0}, {10, 3, 0});
    // It has a point light and an emitter, so no sky is added.
    CHECK(s.background == glm::vec3(0.0f));
    CHECK(s.point_lights.size() == 2);
}

TEST_CASE("gltf: Khronos Box sample", "[gltf][shared]") {
    std::string path = shared_data_path("gltf/Box.gltf");
    SKIP_WITHOUT(path);
    Scene s = load_model_scene(path);
    CHECK(s.meshes.size() == 1);
    CHECK(s.triangle_count() == 12);
    REQUIRE(s.materials.size() == 1);
    CHECK(s.materials[0].name == "Box.gltf/material0");
    check_near(s.materials[0].albedo, {0.8f, 0.0f, 0.0f});
    check_framed(s, glm::vec3(-0.5f), glm::vec3(0.5f));
    CHECK(s.background == glm::vec3(1.0f)); // nothing emits: a white sky
    CHECK(s.film.width == 256);
}

TEST_CASE("gltf: Khronos Cameras sample uses its perspective camera", "[gltf][shared]") {
    std::string path = shared_data_path("gltf/Cameras.gltf");
    SKIP_WITHOUT(path);
    Scene s = load_scene_file(path);
    CHECK(s.triangle_count() == 2);
    check_near(s.camera.position, {0.5f, 0.5f, 3.0f});
    check_near(s.camera.direction, {0, 0, -1});
    check_near(s.camera.up, {0, 1, 0});
    CHECK(s.camera.plane_distance == Approx(1.0 / std::tan(0.35)));
    CHECK(s.film.width == 256); // aspectRatio 1
    CHECK(s.film.height == 256);
    CHECK(s.background == glm::vec3(1.0f));
}

TEST_CASE("gltf: the Stanford bunny", "[gltf][shared]") {
    std::string path = shared_data_path("meshes/bunny.glb");
    SKIP_WITHOUT(path);
    Scene s = load_scene_file(path);
    CHECK(s.triangle_count() == 69451);
    REQUIRE(s.materials.size() == 1);
    check_near(s.materials[0].albedo, glm::vec3(0.8f));
    CHECK(s.background == glm::vec3(1.0f));
    check_framed(s, {-0.0946899f, 0.0329874f, -0.0618736f}, {0.0610091f, 0.187321f, 0.0587997f});
}

namespace {

// One triangle (three float positions at the start of the BIN chunk) and, when given, an
// image stored in bufferView 1.
std::string triangle_glb(const std::string& position_view, const std::string& image_view,
                         size_t bin_bytes) {
    std::string json = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                     "min": [0, 0, 0], "max": [1, 1, 0]}],
      "buffers": [{"byteLength": )" + std::to_string(bin_bytes) + R"(}],
      "bufferViews": [)" + position_view + (image_view.empty() ? "" : ", " + image_view) + "]" +
                       (image_view.empty() ? "" : R"(, "images": [{"bufferView": 1, "mimeType": "image/png"}])") +
                       "}";
    std::string bin(bin_bytes, '\0');
    const float corners[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::memcpy(bin.data(), corners, std::min(sizeof corners, bin.size()));
    return lantern::test::make_glb(json, bin);
}

} // namespace

TEST_CASE("gltf: a .glb whose image or accessor reaches past its data is refused, naming it",
          "[gltf][errors]") {
    const std::string dir = lantern::test::temp_dir("scene-glb-bounds");
    const std::string positions = R"({"buffer": 0, "byteOffset": 0, "byteLength": 36})";
    // The well-formed twin loads: the tests below differ from it by one number each.
    write_file(dir + "/good.glb", triangle_glb(positions, R"({"buffer": 0, "byteOffset": 36, "byteLength": 12})", 48));
    CHECK(load_scene_file(dir + "/good.glb").triangle_count() == 1);

    // An image view past the BIN chunk: tinygltf hands over &data[offset] and the view's
    // length unchecked; copying them read past the buffer (AddressSanitizer: READ of 69).
    for (const char* view : {R"({"buffer": 0, "byteOffset": 36, "byteLength": 69})",
                             R"({"buffer": 0, "byteOffset": 4000, "byteLength": 4})",
                             R"({"buffer": 0, "byteOffset": 40, "byteLength": 4294967295})"}) {
        INFO(view);
        write_file(dir + "/image.glb", triangle_glb(positions, view, 48));
        InputError e = expect_input_error([&] { load_scene_file(dir + "/image.glb"); });
        CHECK(e.file == dir + "/image.glb");
        CHECK(e.json_path == "images[0].bufferView");
        CHECK_THAT(e.what_is_wrong, Catch::Contains("reaches past the end of buffer 0 (48 bytes)"));
    }
    // An accessor past its view: three VEC3 floats need 36 bytes, the view has 24.
    write_file(dir + "/accessor.glb",
               triangle_glb(R"({"buffer": 0, "byteOffset": 0, "byteLength": 24})", "", 48));
    InputError e = expect_input_error([&] { load_scene_file(dir + "/accessor.glb"); });
    CHECK(e.json_path == "meshes[0].primitives[0].attributes.POSITION");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("does not fit in bufferView 0 of 24 bytes"));
}

TEST_CASE("gltf: extensions it does not implement get one warning, or an error when required",
          "[gltf][errors]") {
    std::string dir = lantern::test::temp_dir("scene-gltf-extensions");
    // Its first three points as one triangle, so the file has something to import.
    std::string model = lines_only_gltf;
    model.replace(model.find("\"mode\": 3"), 9, "\"mode\": 4");
    model.replace(model.find("\"count\": 4"), 10, "\"count\": 3");
    auto with = [&](const std::string& members) {
        std::string text = model;
        text.replace(text.find("\"asset\""), 0, members + ",\n  ");
        return text;
    };
    const std::string path = dir + "/model.gltf";

    write_file(path, with(R"("extensionsUsed": ["KHR_materials_iridescence", "KHR_lights_punctual",
                                                 "KHR_materials_dispersion", "KHR_materials_sheen"])"));
    std::vector<std::string> warnings;
    import_gltf(path, &warnings);
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0] == "ignoring extensions KHR_materials_dispersion, KHR_materials_iridescence "
                         "(not implemented; the model renders without them)");

    warnings.clear();
    write_file(path, with(R"("extensionsUsed": ["KHR_lights_punctual", "KHR_materials_ior",
                                                 "KHR_texture_transform"])"));
    import_gltf(path, &warnings);
    CHECK(warnings.empty());

    write_file(path, with(R"("extensionsUsed": ["KHR_lights_punctual", "KHR_draco_mesh_compression"],
  "extensionsRequired": ["KHR_lights_punctual", "KHR_draco_mesh_compression"])"));
    InputError e = expect_input_error([&] { load_scene_file(path); });
    CHECK(e.file == path);
    CHECK(e.json_path == "extensionsRequired[1]");
    CHECK_THAT(e.what_is_wrong,
               Catch::StartsWith("the model requires KHR_draco_mesh_compression, which Lantern "
                                 "does not implement"));
}

TEST_CASE("gltf: a GLB whose accessors point at bufferViews it lacks is an input error, not an abort",
          "[gltf][errors]") {
    // fuzz_gltf's input: "bufferViews" misspelled, so accessor 0's bufferView 0 is missing;
    // tinygltf threw std::out_of_range from inside its loader.
    const std::string path =
        lantern::test::source_path("fuzz/regressions/gltf/accessor-of-a-missing-buffer-view.glb");
    InputError e = expect_input_error([&] { load_scene_file(path); });
    INFO(e.what());
    CHECK(e.file == path);
    CHECK_THAT(e.what_is_wrong, Catch::StartsWith("cannot read glTF"));
}

TEST_CASE("gltf: a GLB whose chunks run past the file, or of another version, is refused before tinygltf reads it",
          "[gltf][errors]") {
    // fuzz_gltf's input (version 1282, BIN chunk 8 bytes longer than the file: tinygltf 2.7
    // copied past its buffer), and the same with version 2.
    for (auto [name, message] :
         {std::pair<const char*, const char*>{"glb-bin-chunk-past-end.glb", "version 1282 (expected 2)"},
          {"glb-v2-bin-chunk-past-end.glb",
           "the chunk after the JSON (248 bytes) runs past the end of the file"}}) {
        const std::string path =
            lantern::test::source_path(std::string("fuzz/regressions/gltf/") + name);
        InputError e = expect_input_error([&] { load_scene_file(path); });
        INFO(e.what());
        CHECK(e.file == path);
        CHECK_THAT(e.what_is_wrong, Catch::Contains(message));
    }
}

TEST_CASE("gltf: broken files give InputErrors naming the file", "[gltf][errors]") {
    std::string dir = lantern::test::temp_dir("scene-gltf");
    auto error_of = [](const std::string& path) {
        InputError e = expect_input_error([&] { load_scene_file(path); });
        CHECK(e.file == path);
        CHECK_THAT(std::string(e.what()), Catch::StartsWith(path + ": "));
        return e;
    };

    SECTION("an accessor larger than its bufferView") {
        InputError e = error_of(scene_fixture("bad-accessor.gltf"));
        CHECK(e.json_path == "meshes[0].primitives[0].attributes.POSITION");
        CHECK_THAT(e.what_is_wrong, Catch::Contains("accessor 0 (100 elements"));
        CHECK_THAT(e.what_is_wrong, Catch::Contains("does not fit in bufferView 0 of 48 bytes"));
    }
    SECTION("an index past the last vertex") {
        InputError e = error_of(scene_fixture("bad-index.gltf"));
        CHECK(e.json_path == "meshes[0].primitives[0].indices");
        CHECK_THAT(e.what_is_wrong, Catch::Contains("index 5 is 7, but there are only 4 vertices"));
    }
    SECTION("nothing but lines") {
        std::string path = dir + "/lines.gltf";
        write_file(path, lines_only_gltf);
        CHECK_THAT(error_of(path).what_is_wrong, Catch::Contains("no triangles to import"));
    }
    SECTION("a truncated .glb") {
        std::string glb = read_file(scene_fixture("quad.glb"));
        REQUIRE(glb.size() > 100);
        std::string path = dir + "/truncated.glb";
        // Cut anywhere, including inside the header and the chunks.
        for (size_t n = 0; n < glb.size(); n += (n < 40 ? 1 : 37)) {
            INFO("cut at " << n << " bytes");
            write_file(path, glb.substr(0, n));
            error_of(path);
        }
    }
    SECTION("garbage bytes") {
        std::string garbage;
        uint32_t x = 12345;
        for (int i = 0; i < 4096; ++i) {
            x = x * 1664525u + 1013904223u;
            garbage += char(x >> 24);
        }
        write_file(dir + "/garbage.glb", garbage);
        CHECK_THAT(error_of(dir + "/garbage.glb").what_is_wrong,
                   Catch::Contains("not a binary glTF"));
        write_file(dir + "/garbage.gltf", garbage);
        CHECK_THAT(error_of(dir + "/garbage.gltf").what_is_wrong,
                   Catch::Contains("cannot read glTF"));
        write_file(dir + "/magic.glb", "glTF" + garbage);
        error_of(dir + "/magic.glb");
        write_file(dir + "/empty.gltf", "");
        error_of(dir + "/empty.gltf");
    }
    SECTION("a missing file") {
        CHECK_THAT(error_of(dir + "/nothing.glb").what_is_wrong,
                   Catch::Contains("cannot open file"));
    }
    std::filesystem::remove_all(dir);
}

namespace {

// Imports a corrupted file: it must give a consistent model or an InputError, nothing else.
// Returns whether it loaded.
bool import_survives(const std::string& path, const std::string& bytes) {
    write_file(path, bytes);
    try {
        std::vector<std::string> warnings;
        GltfContent c = import_gltf(path, &warnings);
        for (const TriangleMesh& m : c.meshes) {
            REQUIRE(m.material < c.materials.size());
            REQUIRE(m.indices.size() % 3 == 0);
            for (uint32_t index : m.indices)
                REQUIRE(index < m.positions.size());
            for (glm::vec3 p : m.positions)
                REQUIRE(std::isfinite(p.x + p.y + p.z));
        }
        return true;
    } catch (const InputError&) {
        return false;
    }
}

struct Lcg {
    uint32_t x;
    uint32_t next() { return x = x * 1664525u + 1013904223u; }
};

} // namespace

TEST_CASE("gltf: corrupted files never crash the importer", "[gltf][errors]") {
    std::string dir = lantern::test::temp_dir("scene-fuzz");
    std::string glb = read_file(scene_fixture("quad.glb"));
    const size_t bin_size = 60; // the fixture's BIN chunk: positions, then indices
    REQUIRE(glb.size() > bin_size + 20);
    Lcg rng{777};

    SECTION("bytes flipped anywhere after the magic") {
        for (int i = 0; i < 200; ++i) {
            std::string bytes = glb;
            for (int k = 0; k < 3; ++k)
                bytes[12 + rng.next() % (bytes.size() - 12)] = char(rng.next() >> 24);
            import_survives(dir + "/any.glb", bytes);
        }
    }
    SECTION("bytes flipped in the vertex and index data") {
        int loaded = 0;
        for (int i = 0; i < 200; ++i) {
            std::string bytes = glb;
            bytes[bytes.size() - bin_size + rng.next() % bin_size] = char(rng.next() >> 24);
            loaded += import_survives(dir + "/bin.glb", bytes);
        }
        CHECK(loaded > 0);
        CHECK(loaded < 200);
    }
    SECTION("every number in the JSON replaced by awkward values") {
        // Counts, offsets, strides, indices and enums set to values around the limits.
        const char* values[] = {"0",  "1",  "3",    "-1",   "47",
                                "49", "61", "5121", "5125", "4294967295"};
        std::string text = read_file(scene_fixture("quad.gltf"));
        std::string path = dir + "/numbers.gltf";
        int loaded = 0, rejected = 0;
        for (size_t i = 0; i < text.size(); ++i) {
            bool starts = (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '-') &&
                          i > 0 && (text[i - 1] == ' ' || text[i - 1] == '[');
            if (!starts) continue;
            size_t end = i;
            while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) ||
                                         text[end] == '.' || text[end] == '-'))
                ++end;
            for (const char* v : values) {
                INFO("number at offset " << i << " set to " << v);
                bool ok = import_survives(path, text.substr(0, i) + v + text.substr(end));
                (ok ? loaded : rejected) += 1;
            }
        }
        CHECK(loaded > 0);
        CHECK(rejected > 0);
    }
    std::filesystem::remove_all(dir);
}
