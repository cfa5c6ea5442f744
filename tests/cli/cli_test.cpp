// The `lantern` binary end to end: exit codes, messages, and what it writes (or not).
#include "cli_support.h"
#include "support.h"

#include "io/exr.h"

#include <catch2/catch.hpp>

#include <filesystem>

namespace fs = std::filesystem;

using lantern::test::read_file;
using lantern::test::run_lantern;
using lantern::test::RunResult;
using lantern::test::write_file;

namespace {

// A bad input must exit 2 with a message naming the problem and leave the output alone.
void check_rejected(const std::string& scene_arg, const fs::path& dir,
                    const std::vector<std::string>& expected_in_message) {
    fs::path out = dir / "out.exr";
    write_file(out, "previous render");
    RunResult r = run_lantern("render " + scene_arg + " --res 8x8 --spp 1 -q -o \"" + out.string() + "\"");
    INFO(r.output);
    CHECK(r.exit_code == 2);
    for (const auto& s : expected_in_message) CHECK_THAT(r.output, Catch::Contains(s));
    CHECK(read_file(out) == "previous render");
    CHECK_FALSE(fs::exists(dir / "out.png"));
    for (const auto& e : fs::directory_iterator(dir))
        CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
}

} // namespace

TEST_CASE("cli: render with no scene writes the Cornell box as EXR and PNG") {
    fs::path dir = lantern::test::temp_dir("cli-default");
    fs::path out = dir / "box.exr";
    RunResult r = run_lantern("render --res 16x16 --spp 2 -o \"" + out.string() + "\"");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(fs::exists(dir / "box.png"));
    lantern::ExrFile exr = lantern::read_exr(out.string());
    CHECK(exr.rgb.width == 16);
    CHECK(lantern::find_int(exr.meta, "lantern:spp").value_or(0) == 2);
    CHECK_THAT(r.output, Catch::Contains("wrote"));
}

TEST_CASE("cli: the embree backend renders too") {
    fs::path dir = lantern::test::temp_dir("cli-embree");
    RunResult r = run_lantern("render --backend embree --res 16x16 --spp 2 --no-png -o \"" +
                              (dir / "e.exr").string() + "\"");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(fs::exists(dir / "e.exr"));
    CHECK_FALSE(fs::exists(dir / "e.png"));
}

TEST_CASE("cli: --help describes every render option") {
    RunResult r = run_lantern("render --help");
    CHECK(r.exit_code == 0);
    for (const char* opt : {"--output", "--spp", "--res", "--seed", "--device", "--backend",
                            "--integrator", "--max-depth", "--validate"})
        CHECK_THAT(r.output, Catch::Contains(opt));
}

TEST_CASE("cli: devices lists the Vulkan devices") {
    RunResult r = run_lantern("devices");
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("*"));
}

TEST_CASE("cli: bad input exits 2, names the place, and writes nothing") {
    fs::path dir = lantern::test::temp_dir("cli-bad");
    SECTION("malformed JSON") {
        write_file(dir / "broken.json", "{\n  \"film\": { \"width\": 16,\n  }\n}\n");
        check_rejected("\"" + (dir / "broken.json").string() + "\"", dir, {"broken.json:3:"});
    }
    SECTION("a missing file") {
        check_rejected("\"" + (dir / "nope.json").string() + "\"", dir, {"nope.json"});
    }
    SECTION("an unknown material type") {
        write_file(dir / "mat.json",
                   "{\n \"materials\": { \"m\": { \"type\": \"velvet\", \"albedo\": [1,1,1] } },\n"
                   " \"shapes\": [ { \"type\": \"sphere\", \"center\": [0,0,5], \"radius\": 1, \"material\": \"m\" } ]\n}\n");
        check_rejected("\"" + (dir / "mat.json").string() + "\"", dir,
                       {"mat.json:2:", "materials.m.type", "velvet"});
    }
    SECTION("a broken glTF") {
        write_file(dir / "broken.glb", "glTF\x02\0\0\0garbage that is not a valid binary glTF");
        check_rejected("\"" + (dir / "broken.glb").string() + "\"", dir, {"broken.glb"});
    }
    SECTION("a broken glTF referenced from a scene") {
        write_file(dir / "model.gltf", "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ { \"primitives\": [ { \"attributes\": { \"POSITION\": 7 } } ] } ], \"nodes\": [ { \"mesh\": 0 } ] }");
        write_file(dir / "uses.json",
                   "{ \"materials\": { \"m\": { \"type\": \"diffuse\", \"albedo\": [1,1,1] } },\n"
                   "  \"shapes\": [ { \"type\": \"mesh\", \"file\": \"model.gltf\" } ] }\n");
        check_rejected("\"" + (dir / "uses.json").string() + "\"", dir, {"model.gltf"});
    }
    SECTION("an unknown integrator") {
        check_rejected("--integrator bogus", dir, {"bogus", "path"});
    }
}

TEST_CASE("cli: bad option values exit 2") {
    fs::path dir = lantern::test::temp_dir("cli-opts");
    check_rejected("--res 0x16", dir, {"--res"});
    check_rejected("--res banana", dir, {"--res"});
    RunResult r = run_lantern("render --spp -3");
    CHECK(r.exit_code == 2);
    r = run_lantern("render --backend warp");
    CHECK(r.exit_code == 2);
    r = run_lantern("render -q --res 8x8 -o \"" + (dir / "nodir" / "x.exr").string() + "\"");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("does not exist"));
}
