// Hostile sizes: small files that declare huge contents, and inputs that are huge. Each must
// be refused with exit 2 and a message naming the file and what was too large, before
// Lantern allocates beyond the memory budget (core/memory_budget.h) — measured here as the
// run's peak resident memory — and without writing an output. The small cases are named
// "cli: absurd sizes" so that the sanitizer job (tools/sanitize-check.sh) runs them too.
#include "cli_support.h"
#include "support.h"

#include "io/exr.h"
#include "scene/sdf_tree.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace lantern;
using test::quoted;
using test::run_lantern;
using test::RunResult;
using test::write_file;

namespace {

// Far below what the hostile inputs claim (gigabytes to terabytes), far above what Lantern
// needs to refuse them: the peak of `lantern render` refusing a small file is about 15 MiB
// in a release build and 60 MiB under AddressSanitizer.
constexpr long kRefusalPeakKiB = 200 * 1024;

const char* kScenePrefix = R"({"camera": {"position": [0, 0, -4], "look_at": [0, 0, 0]},
 "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
)";

RunResult render_refused(const fs::path& dir, const fs::path& scene, const std::string& env = "") {
    const fs::path out = dir / "out.exr";
    RunResult r = run_lantern("render " + quoted(scene) + " -q --res 8x8 --spp 1 -o " + quoted(out),
                              env);
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, !Catch::Contains("internal error"));
    CHECK_FALSE(fs::exists(out));
    CHECK_FALSE(fs::exists(dir / "out.png"));
    return r;
}

// A PNG signature and IHDR chunk claiming width × height RGBA pixels, and a few bytes of
// image data: what a 60000×60000 "image" of 69 bytes looks like.
std::string png_claiming(uint32_t width, uint32_t height) {
    auto be32 = [](uint32_t v) {
        return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    };
    std::string ihdr = "IHDR" + be32(width) + be32(height) + std::string("\x08\x06\x00\x00\x00", 5);
    // Decoders stop before the CRCs matter; they are zero.
    return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(0) + be32(2) + "IDAT" +
           std::string("\x78\x9c", 2) + be32(0) + be32(0) + "IEND" + be32(0);
}

} // namespace

TEST_CASE("cli: absurd sizes: a 2 KB glTF that declares 10^9 vertices is refused") {
    fs::path dir = test::temp_dir("hostile-gltf");
    // Three vertices of data; the accessor claims 10^9 of them.
    const std::string buffer =
        "data:application/octet-stream;base64,"
        "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
    const std::string gltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "buffers": [{"byteLength": 36, "uri": ")" + buffer + R"("}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 1000000000, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0]}]})";
    REQUIRE(gltf.size() < 2048);
    write_file(dir / "billion.gltf", gltf);
    RunResult r = render_refused(dir, dir / "billion.gltf");
    CHECK_THAT(r.output, Catch::Contains("billion.gltf") &&
                             Catch::Contains("meshes[0].primitives[0].attributes.POSITION") &&
                             Catch::Contains("1000000000 elements"));
    CHECK(r.max_rss_kib < kRefusalPeakKiB);

    // The same as a .glb whose JSON declares a 12 GB buffer and view around 36 bytes.
    std::string json = gltf;
    json.replace(json.find("\"byteLength\": 36, \"uri\": \"" + buffer + "\""),
                 std::string("\"byteLength\": 36, \"uri\": \"" + buffer + "\"").size(),
                 "\"byteLength\": 12000000000");
    json.replace(json.find("\"byteLength\": 36}"), 17, "\"byteLength\": 12000000000}");
    while (json.size() % 4)
        json += ' ';
    std::string bin(36, '\0');
    auto le32 = [](uint32_t v) {
        return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)};
    };
    const std::string glb = "glTF" + le32(2) + le32(uint32_t(12 + 8 + json.size() + 8 + bin.size())) +
                            le32(uint32_t(json.size())) + "JSON" + json + le32(uint32_t(bin.size())) +
                            std::string("BIN\0", 4) + bin;
    REQUIRE(glb.size() < 2048);
    write_file(dir / "billion.glb", glb);
    r = render_refused(dir, dir / "billion.glb");
    CHECK_THAT(r.output, Catch::Contains("billion.glb") && Catch::Contains("12000000000"));
    CHECK(r.max_rss_kib < kRefusalPeakKiB);
}

TEST_CASE("cli: absurd sizes: a PNG that claims 60000 x 60000 pixels is refused from its header") {
    fs::path dir = test::temp_dir("hostile-png");
    write_file(dir / "huge.png", png_claiming(60000, 60000));
    write_file(dir / "large.png", png_claiming(4096, 4096));
    auto scene = [&](const char* png) {
        const std::string name = std::string(png) + ".json";
        write_file(dir / name, std::string(kScenePrefix) +
                                   R"( "textures": {"t": {"type": "image", "file": ")" + png +
                                   R"("}},
 "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]})");
        // The material takes the texture in a second step, so a typo fails differently.
        std::string text = test::read_file(dir / name);
        text.replace(text.find("\"albedo\": [0.5, 0.5, 0.5]"), 25,
                     "\"albedo\": [1, 1, 1], \"base_color_texture\": \"t\"");
        write_file(dir / name, text);
        return dir / name;
    };
    RunResult r = render_refused(dir, scene("huge.png"));
    CHECK_THAT(r.output, Catch::Contains("huge.png.json") && Catch::Contains("textures.t.file") &&
                             Catch::Contains("60000×60000") &&
                             Catch::Contains("larger than textures may be"));
    CHECK(r.max_rss_kib < kRefusalPeakKiB);

    // Within the texture limits (4096 × 4096) but not within a 64 MiB budget: 384 MiB to
    // decode (8 bytes a pixel from the decoder, 16 for the float texels).
    r = render_refused(dir, scene("large.png"), "LANTERN_MEMORY_BUDGET=64M");
    CHECK_THAT(r.output, Catch::Contains("large.png") &&
                             Catch::Contains("decoding the 4096×4096 image needs 384 MiB") &&
                             Catch::Contains("memory budget of 64 MiB") &&
                             Catch::Contains("LANTERN_MEMORY_BUDGET"));
    CHECK(r.max_rss_kib < kRefusalPeakKiB);
    // --help tells how to change it.
    CHECK_THAT(run_lantern("--help").output, Catch::Contains("LANTERN_MEMORY_BUDGET=SIZE"));
}

TEST_CASE("cli: absurd sizes: assemble refuses a part whose frame exceeds the memory budget") {
    fs::path dir = test::temp_dir("hostile-assemble");
    // One pixel placed in a 2^20 × 2^20 frame: 16 TiB to assemble.
    Image one = make_image(1, 1);
    FramePlacement placement;
    placement.frame_width = placement.frame_height = 1u << 20;
    write_exr((dir / "part.exr").string(), one, {}, {}, placement);
    const fs::path out = dir / "frame.exr";
    RunResult r = run_lantern("assemble " + quoted(dir / "part.exr") + " -o " + quoted(out));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("part.exr") &&
                             Catch::Contains("assembling its 1048576x1048576 frame needs") &&
                             Catch::Contains("more than the memory budget"));
    CHECK_FALSE(fs::exists(out));
    CHECK(r.max_rss_kib < kRefusalPeakKiB);
}

TEST_CASE("cli: absurd sizes: an SDF tree 10^5 nodes deep, or wider than the node limit, is "
          "refused when read") {
    fs::path dir = test::temp_dir("hostile-sdf");
    const int depth = 100000;
    std::string deep = std::string(kScenePrefix) + R"( "sdf": [{"material": "m", "root": )";
    for (int i = 0; i < depth; ++i)
        deep += R"({"type": "round", "radius": 0.01, "child": )";
    deep += R"({"type": "sphere", "radius": 1})";
    deep += std::string(depth, '}') + "}]}";
    write_file(dir / "deep.json", deep);
    RunResult r = render_refused(dir, dir / "deep.json");
    CHECK_THAT(r.output, Catch::Contains("deep.json:3:") &&
                             Catch::Contains("at most 256 nested arrays/objects"));
    CHECK(r.max_rss_kib < kRefusalPeakKiB);
    CHECK(r.seconds < 30.0); // no kernel compiled (one takes minutes at this size)

    // A union of one node more than the limit allows (the union itself counts).
    std::string wide = std::string(kScenePrefix) +
                       R"( "sdf": [{"material": "m", "root": {"type": "union", "children": [)";
    for (uint32_t i = 0; i < max_sdf_nodes; ++i)
        wide += std::string(i ? ", " : "") + R"({"type": "sphere", "radius": 0.1, "transform": {"translate": [)" +
                std::to_string(i) + ", 0, 0]}}";
    wide += "]}}]}";
    write_file(dir / "wide.json", wide);
    r = render_refused(dir, dir / "wide.json");
    CHECK_THAT(r.output, Catch::Contains("wide.json:3:") &&
                             Catch::Contains("sdf[0].root.children[" +
                                             std::to_string(max_sdf_nodes - 1) + "]") &&
                             Catch::Contains("more than " + std::to_string(max_sdf_nodes) +
                                             " SDF nodes"));
    CHECK(r.max_rss_kib < kRefusalPeakKiB);
}

TEST_CASE("cli: hostile sizes: a JSON scene of 10^7 shapes is refused within the memory budget") {
    fs::path dir = test::temp_dir("hostile-json");
    const fs::path scene = dir / "ten-million.json";
    {
        std::ofstream f(scene, std::ios::binary);
        f << kScenePrefix << R"( "shapes": [)";
        const std::string sphere =
            R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"})";
        for (int i = 0; i < 10000000; ++i)
            f << (i ? "," : "") << sphere;
        f << "]}\n";
        REQUIRE(f.good());
    }
    // The document tree costs about 1 KiB a sphere (14 times its text): the whole file would
    // take some 10 GiB to read. With a 1 GiB budget the reader stops at about a third of it.
    RunResult r = render_refused(dir, scene, "LANTERN_MEMORY_BUDGET=1G");
    CHECK_THAT(r.output, Catch::Contains("ten-million.json:") &&
                             Catch::Contains("the document needs more than the memory budget of "
                                             "1.0 GiB to read") &&
                             Catch::Contains("LANTERN_MEMORY_BUDGET"));
    CHECK(r.max_rss_kib < 1024 * 1024 + kRefusalPeakKiB);
    fs::remove(scene);
}
