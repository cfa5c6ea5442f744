// Every kind of bad input the CLI can be given: each must exit 2 with a message naming the
// place and what was expected, and leave an existing output file untouched (and no
// temporary files behind). The list doubles as the record of what was tried.
#include "cli_support.h"
#include "support.h"

#include "io/exr.h"

#include <catch2/catch.hpp>

#include <filesystem>

namespace fs = std::filesystem;
using namespace lantern;
using test::quoted;
using test::run_lantern;
using test::RunResult;
using test::write_file;

namespace {

const char* kPrevious = "previous render";

struct BadRender {
    const char* what;
    std::string scene_text; // written to scene.<ext> and passed as the scene, unless empty
    const char* ext;
    std::string args; // more arguments
    std::vector<std::string> expected;
};

// A triangle whose second vertex is NaN, in an embedded buffer (JSON has no NaN, so this is
// how a NaN reaches a transform or a mesh in practice).
const char* kNanTriangle = R"({"asset": {"version": "2.0"},
 "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAADAfwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";

void check_render_rejected(const BadRender& c, const fs::path& dir) {
    INFO(c.what);
    fs::path out = dir / "out.exr";
    write_file(out, kPrevious);
    std::string scene;
    if (!c.scene_text.empty()) {
        fs::path p = dir / (std::string("scene") + c.ext);
        write_file(p, c.scene_text);
        scene = quoted(p) + " ";
    }
    // Defaults only where the case does not set them (CLI11 refuses an option twice).
    std::string defaults = "-q ";
    if (c.args.find("--res") == std::string::npos) defaults += "--res 8x8 ";
    if (c.args.find("--spp") == std::string::npos) defaults += "--spp 1 ";
    RunResult r = run_lantern("render " + scene + defaults + c.args + " -o " + quoted(out));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    for (const auto& s : c.expected)
        CHECK_THAT(r.output, Catch::Contains(s));
    CHECK_THAT(r.output, !Catch::Contains("internal error"));
    CHECK(test::read_file(out) == kPrevious);
    CHECK_FALSE(fs::exists(dir / "out.png"));
    CHECK(test::temporary_files(dir).empty());
}

} // namespace

std::string textured_scene(const std::string& texture_file) {
    return "{ \"textures\": { \"t\": { \"type\": \"image\", \"file\": \"" + texture_file +
           "\" } },\n  \"materials\": { \"m\": { \"type\": \"diffuse\", \"albedo\": [1,1,1], "
           "\"base_color_texture\": \"t\" } },\n  \"shapes\": [ { \"type\": \"sphere\", "
           "\"center\": [0,0,5], \"radius\": 1, \"material\": \"m\" } ] }\n";
}

TEST_CASE("cli: malformed scenes and models exit 2 and name the place") {
    fs::path dir = test::temp_dir("cli-bad-scenes");
    write_file(dir / "broken.png", "not a png\n");
    write_file(dir / "truncated.exr", std::string("\x76\x2f\x31\x01\x02\0\0\0channels", 16));
    const std::vector<BadRender> cases = {
        {"JSON syntax: trailing comma",
         "{\n  \"film\": { \"width\": 16, }\n}\n",
         ".json",
         "",
         {"scene.json:2:", "expected"}},
        {"JSON syntax: unterminated string",
         "{ \"film\": { \"width\": \"16 } }",
         ".json",
         "",
         {"scene.json:1:"}},
        {"empty file", " ", ".json", "", {"scene.json"}},
        {"binary garbage as JSON",
         std::string("\x89PNG\r\n\x1a\n\0\0", 10),
         ".json",
         "",
         {"scene.json:1:1"}},
        {"schema: unknown key", "{ \"flim\": { \"width\": 16 } }", ".json", "", {"flim", "film"}},
        {"schema: wrong type",
         "{ \"film\": { \"spp\": \"many\" } }",
         ".json",
         "",
         {"film.spp", "expected a number"}},
        {"zero resolution in the scene",
         "{ \"film\": { \"width\": 0 } }",
         ".json",
         "",
         {"film.width", "[1, 16384]"}},
        {"negative spp in the scene",
         "{ \"film\": { \"spp\": -4 } }",
         ".json",
         "",
         {"film.spp", "-4"}},
        {"overflowing number in a transform",
         "{ \"materials\": { \"m\": { \"type\": \"diffuse\", \"albedo\": [1,1,1] } },\n"
         "  \"shapes\": [ { \"type\": \"sphere\", \"center\": [0,0,5], \"radius\": 1,\n"
         "    \"material\": \"m\", \"transform\": { \"scale\": [1e999, 1, 1] } } ] }",
         ".json",
         "",
         {"scene.json:3:", "1e999"}},
        {"unknown material type",
         "{ \"materials\": { \"m\": { \"type\": \"velvet\", \"albedo\": [1,1,1] } } }",
         ".json",
         "",
         {"materials.m.type", "velvet"}},
        {"missing glTF referenced from a scene",
         "{ \"shapes\": [ { \"type\": \"mesh\", \"file\": \"nowhere.glb\" } ] }",
         ".json",
         "",
         {"nowhere.glb"}},
        {"broken binary glTF", std::string("glTF\x02\0\0\0garbage", 15), ".glb", "", {"scene.glb"}},
        {"glTF accessor out of range",
         test::read_file(test::source_path("tests/data/scenes/bad-accessor.gltf")),
         ".gltf",
         "",
         {"scene.gltf"}},
        {"NaN vertex in a glTF buffer", kNanTriangle, ".gltf", "", {"scene.gltf", "not finite"}},
        {"texture that is not an image",
         textured_scene("broken.png"),
         ".json",
         "",
         {"scene.json:1:", "textures.t.file", "broken.png"}},
        {"truncated EXR texture",
         textured_scene("truncated.exr"),
         ".json",
         "",
         {"textures.t.file", "truncated.exr"}},
        {"missing texture file",
         textured_scene("nowhere.png"),
         ".json",
         "",
         {"textures.t.file", "nowhere.png"}},
        {"a directory as the scene", "", "", quoted(dir), {"lantern: error:"}},
        {"a missing scene file", "", "", quoted(dir / "missing.json"), {"missing.json"}},
    };
    for (const BadRender& c : cases)
        check_render_rejected(c, dir);
}

TEST_CASE("cli: absurd render parameters exit 2 and name the option") {
    fs::path dir = test::temp_dir("cli-bad-params");
    const std::vector<BadRender> cases = {
        {"zero width", "", "", "--res 0x16", {"--res"}},
        {"zero height", "", "", "--res 16x0", {"--res"}},
        {"huge resolution", "", "", "--res 99999x16", {"--res", "16384"}},
        {"not a resolution", "", "", "--res banana", {"--res", "WIDTHxHEIGHT"}},
        {"zero spp", "", "", "--spp 0", {"--spp"}},
        {"negative spp", "", "", "--spp -3", {"--spp"}},
        {"negative time", "", "", "--time -1", {"--time"}},
        {"NaN time", "", "", "--time nan", {"--time"}},
        {"zero time", "", "", "--time 0", {"--time '0'", "positive number of seconds"}},
        {"time that is not a number", "", "", "--time soon", {"--time 'soon'"}},
        {"negative seed offset", "", "", "--seed-offset -1", {"--seed-offset"}},
        {"seed offset past the last sample",
         "",
         "",
         "--seed-offset 4294967295 --spp 2",
         {"--seed-offset", "last sample"}},
        {"empty crop", "", "", "--crop 0,0,0,4", {"--crop", "at least 1"}},
        {"crop outside the frame", "", "", "--crop 4,4,8,8", {"--crop", "outside the 8x8 frame"}},
        {"malformed crop", "", "", "--crop 1,2,3", {"--crop", "X,Y,WIDTH,HEIGHT"}},
        {"tile index 0", "", "", "--tile 0/4", {"--tile", "1 to COUNT"}},
        {"tile index past count", "", "", "--tile 5/4", {"--tile"}},
        {"more tiles than rows", "", "", "--tile 1/9", {"--tile", "8 rows"}},
        {"crop and tile together", "", "", "--tile 1/2 --crop 0,0,2,2", {"cannot be combined"}},
        {"NaN exposure", "", "", "--exposure nan", {"--exposure"}},
        {"unknown tone map", "", "", "--tonemap reinhardt", {"--tonemap"}},
        {"unknown integrator", "", "", "--integrator bogus", {"bogus", "path"}},
        {"unknown backend", "", "", "--backend warp", {"--backend"}},
        {"unknown device", "", "", "--device 'no such gpu'", {"no such gpu", "available"}},
        {"zero samples per pass", "", "", "--samples-per-pass 0", {"--samples-per-pass"}},
        {"unknown progress mode", "", "", "--progress loud", {"--progress"}},
    };
    for (const BadRender& c : cases)
        check_render_rejected(c, dir);

    // The output name itself.
    RunResult r = run_lantern("render -q --res 8x8 --spp 1 -o " + quoted(dir / "out.txt"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains(".exr"));
    r = run_lantern("render -q --res 8x8 --spp 1 -o " + quoted(dir / "nodir" / "x.exr"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("does not exist"));
    r = run_lantern("render -q --res 8x8 --spp 1 -o " + quoted(dir / "x.exr"),
                    "LANTERN_INJECT_FAULT=sometimes");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("LANTERN_INJECT_FAULT"));
}

TEST_CASE("cli: bad inputs to merge, assemble and diff exit 2 and leave the output alone") {
    fs::path dir = test::temp_dir("cli-bad-images");
    auto render = [&](const std::string& name, const std::string& args) {
        RunResult r = run_lantern("render --backend embree -q --no-png --spp 1 " + args + " -o " +
                                  quoted(dir / name));
        REQUIRE(r.exit_code == 0);
    };
    render("a.exr", "--res 8x8");
    render("b.exr", "--res 8x8 --seed-offset 1");
    render("small.exr", "--res 4x4");
    render("top.exr", "--res 8x8 --crop 0,0,8,5");
    render("bottom.exr", "--res 8x8 --crop 0,4,8,4");
    {
        Image img = make_image(8, 8);
        write_exr((dir / "nospp.exr").string(), img, {}, {});
    }
    write_file(dir / "text.exr", "not an image\n");
    {
        std::string bytes = test::read_file(dir / "a.exr");
        write_file(dir / "cut.exr", bytes.substr(0, bytes.size() / 2));
    }
    struct BadTool {
        const char* what;
        std::string args;
        std::vector<std::string> expected;
    };
    const fs::path out = dir / "out.exr";
    const std::string o = " -o " + quoted(out);
    auto in = [&](const char* name) { return quoted(dir / name) + " "; };
    const std::vector<BadTool> cases = {
        {"merge of one file", "merge " + in("a.exr") + o, {"inputs", "At least 2"}},
        {"merge of a missing file",
         "merge " + in("a.exr") + in("gone.exr") + o,
         {"gone.exr", "does not exist"}},
        {"merge of a text file",
         "merge " + in("a.exr") + in("text.exr") + o,
         {"text.exr", "not an OpenEXR file"}},
        {"merge of a truncated EXR", "merge " + in("a.exr") + in("cut.exr") + o, {"cut.exr"}},
        {"merge without a sample count",
         "merge " + in("a.exr") + in("nospp.exr") + o,
         {"nospp.exr", "lantern:spp"}},
        {"merge of different sizes",
         "merge " + in("a.exr") + in("small.exr") + o,
         {"small.exr", "4x4"}},
        {"merge into a PNG",
         "merge " + in("a.exr") + in("b.exr") + "-o " + quoted(dir / "m.png"),
         {".exr"}},
        {"assemble of overlapping parts",
         "assemble " + in("top.exr") + in("bottom.exr") + o,
         {"overlaps"}},
        {"assemble with a gap", "assemble " + in("top.exr") + o, {"uncovered", "--allow-gaps"}},
        {"assemble of parts of other frames",
         "assemble " + in("top.exr") + in("small.exr") + o,
         {"small.exr", "frame"}},
        {"diff of different sizes", "diff " + in("a.exr") + in("small.exr"), {"small.exr", "4x4"}},
        {"diff of a truncated EXR", "diff " + in("cut.exr") + in("a.exr"), {"cut.exr"}},
        {"diff heat map that is not a PNG",
         "diff " + in("a.exr") + in("b.exr") + "--heatmap " + quoted(out),
         {"--heatmap", ".png"}},
        {"diff with a negative threshold",
         "diff " + in("a.exr") + in("b.exr") + "--max-flip -1",
         {"--max-flip"}},
    };
    for (const BadTool& c : cases) {
        INFO(c.what);
        write_file(out, kPrevious);
        RunResult r = run_lantern(c.args);
        INFO(r.output);
        CHECK(r.exit_code == 2);
        for (const auto& s : c.expected)
            CHECK_THAT(r.output, Catch::Contains(s));
        CHECK_THAT(r.output, !Catch::Contains("internal error"));
        CHECK(test::read_file(out) == kPrevious);
        CHECK(test::temporary_files(dir).empty());
    }
}
