// A textured glTF model reaches the renderer with its texture on every path into the scene
// IR — a .glb rendered directly, a .gltf whose buffer and image are files beside it, and the
// model as a mesh inside a JSON scene — on both backends: the first-hit albedo layer must
// show the texture times the base colour factor, quadrant by quadrant. (Rendering a glTF
// directly once dropped every texture, on both backends alike, and every other test passed.)
#include "image_fixtures.h"
#include "render_support.h"
#include "support.h"

#include "scene/image_texture.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>

using namespace lantern;
using lantern::test::put;

namespace {

// The unit square in the xy plane: positions (48 bytes), uvs with v down the image (32),
// six ushort indices (12).
std::string square_buffer() {
    std::string b;
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f})
        put(b, v);
    for (float v : {0.f, 1.f, 1.f, 1.f, 1.f, 0.f, 0.f, 0.f})
        put(b, v);
    for (uint16_t i : {0, 1, 2, 0, 2, 3})
        put(b, i);
    return b;
}

// 8×8 texels in four 4×4 blocks, so that the pixels inside a block see one colour whatever
// the filter: red, green (128 of 255) / blue, white.
const uint8_t kBlock[4][3] = {{255, 0, 0}, {0, 128, 0}, {0, 0, 255}, {255, 255, 255}};

std::string checker_png() {
    std::vector<uint8_t> pixels;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            for (int c = 0; c < 3; ++c)
                pixels.push_back(kBlock[(y / 4) * 2 + x / 4][c]);
    return test::png_bytes(8, 8, 3, pixels);
}

const glm::vec3 kFactor(0.5f, 1.0f, 0.25f); // baseColorFactor, multiplying the texture

// The glTF JSON; `buffer` and `image` are the buffer's and the image's JSON objects.
std::string model_json(const std::string& buffer, const std::string& image,
                       const std::string& extra_views) {
    return R"({"asset": {"version": "2.0"}, "scene": 0,
 "scenes": [{"nodes": [0, 1]}],
 "nodes": [{"mesh": 0},
           {"camera": 0, "translation": [0.5, 0.5, 2]}],
 "cameras": [{"type": "perspective",
              "perspective": {"yfov": 0.48995732625372837, "aspectRatio": 1, "znear": 0.01}}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2,
                             "material": 0}]}],
 "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 1, 0.25, 1],
                                         "metallicFactor": 0, "roughnessFactor": 1,
                                         "baseColorTexture": {"index": 0}}}],
 "textures": [{"source": 0, "sampler": 0}],
 "samplers": [{"wrapS": 33071, "wrapT": 33071}],
 "images": [)" + image + R"(],
 "buffers": [)" + buffer + R"(],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                 {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                 {"buffer": 0, "byteOffset": 80, "byteLength": 12})" + extra_views + R"(],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
               {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]})";
}

// model.glb: the buffer, then the PNG, in the binary chunk.
void write_glb(const std::filesystem::path& path) {
    std::string bin = square_buffer() + checker_png();
    const size_t png_size = bin.size() - 92;
    while (bin.size() % 4)
        bin += '\0';
    std::string json = model_json(R"({"byteLength": )" + std::to_string(bin.size()) + "}",
                                  R"({"bufferView": 3, "mimeType": "image/png"})",
                                  R"(, {"buffer": 0, "byteOffset": 92, "byteLength": )" +
                                      std::to_string(png_size) + "}");
    while (json.size() % 4)
        json += ' ';
    std::string glb = "glTF";
    put(glb, uint32_t(2));
    put(glb, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    put(glb, uint32_t(json.size()));
    glb += "JSON" + json;
    put(glb, uint32_t(bin.size()));
    glb += std::string("BIN\0", 4) + bin;
    test::write_file(path.string(), glb);
}

// model.gltf with model.bin and checker.png beside it.
void write_gltf_with_files(const std::filesystem::path& dir) {
    test::write_file((dir / "model.bin").string(), square_buffer());
    test::write_file((dir / "checker.png").string(), checker_png());
    test::write_file((dir / "model.gltf").string(),
                     model_json(R"({"byteLength": 92, "uri": "model.bin"})",
                                R"({"uri": "checker.png"})", ""));
}

// The albedo layer of a 16×16 path-traced render of the scene, at 2 spp.
const ImageLayer& albedo_of(const RenderOutput& out) {
    for (const ImageLayer& l : out.layers)
        if (l.name == "albedo") return l;
    FAIL("no albedo layer");
    static ImageLayer none;
    return none;
}

// Every pixel inside a block (the ring of pixels along the blocks' borders and the square's
// edge, which filtering may mix, left out) must show factor × the block's colour.
void check_blocks(const RenderOutput& out) {
    const ImageLayer& albedo = albedo_of(out);
    REQUIRE(out.beauty.width == 16);
    REQUIRE(albedo.channels.size() == 3);
    double worst = 0.0;
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x) {
            const uint32_t bx = x % 8, by = y % 8;
            if (bx == 0 || bx == 7 || by == 0 || by == 7) continue;
            const uint8_t* c = kBlock[(y / 8) * 2 + x / 8];
            for (int k = 0; k < 3; ++k) {
                const float expected = kFactor[k] * srgb_to_linear(float(c[k]) / 255.0f);
                const float got = albedo.data[(size_t(y) * 16 + x) * 3 + size_t(k)];
                worst = std::max(worst, double(std::abs(got - expected)));
            }
        }
    INFO("largest albedo difference inside the blocks: " << worst);
    CHECK(worst < 1e-4);
}

RenderOutput render_16(Backend backend, Scene scene) {
    scene.integrator = "path";
    scene.film.width = scene.film.height = 16;
    return test::render(backend, scene, 2);
}

} // namespace

TEST_CASE("gltf textures: a .glb rendered directly shows its texture in the albedo layer",
          "[gltf]") {
    const Backend backend = test::each_backend();
    const std::filesystem::path dir = test::temp_dir("gltf-textures-glb");
    write_glb(dir / "model.glb");
    check_blocks(render_16(backend, load_scene_file((dir / "model.glb").string())));
}

TEST_CASE("gltf textures: a .gltf with its buffer and image in files beside it", "[gltf]") {
    const Backend backend = test::each_backend();
    const std::filesystem::path dir = test::temp_dir("gltf-textures-files");
    write_gltf_with_files(dir);
    check_blocks(render_16(backend, load_scene_file((dir / "model.gltf").string())));
}

TEST_CASE("gltf textures: the model as a mesh inside a JSON scene", "[gltf]") {
    const Backend backend = test::each_backend();
    const std::filesystem::path dir = test::temp_dir("gltf-textures-json");
    write_glb(dir / "model.glb");
    // The scene's own camera, the same as the model's: plane distance 1 / tan(yfov / 2) = 4.
    test::write_file((dir / "scene.json").string(), R"({
  "camera": {"position": [0.5, 0.5, 2], "direction": [0, 0, -1], "up": [0, 1, 0],
             "plane_distance": 4},
  "background": [1, 1, 1],
  "shapes": [{"type": "mesh", "file": "model.glb"}]})");
    check_blocks(render_16(backend, load_scene_file((dir / "scene.json").string())));
}
