// The `lantern` binary end to end: exit codes, messages, and what it writes (or not).
#include "cli_support.h"
#include "support.h"

#include "io/exr.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

using lantern::test::ListedDevice;
using lantern::test::parse_device_list;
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

TEST_CASE("cli: devices lists the Vulkan devices, marks one default and the chosen one's limits") {
    RunResult r = run_lantern("devices");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    std::vector<ListedDevice> devices = parse_device_list(r.output);
    REQUIRE_FALSE(devices.empty());
    size_t marked = 0;
    for (size_t i = 0; i < devices.size(); ++i) {
        CHECK(devices[i].index == std::to_string(i)); // listed in order, from 0
        if (devices[i].is_default) {
            ++marked;
            CHECK(devices[i].has_compute); // the default is one Lantern can use
        }
    }
    CHECK(marked == 1);
    // Exactly one line starts with '*' apart from the legend.
    size_t star_lines = 0;
    std::istringstream lines(r.output);
    for (std::string line; std::getline(lines, line);) star_lines += !line.empty() && line[0] == '*';
    CHECK(star_lines == 2);
    CHECK_THAT(r.output, Catch::Contains("* = chosen by default"));
    // The limits line: at least what the Vulkan specification requires of every device
    // (maxStorageBufferRange >= 2^27, maxComputeWorkGroupCount >= 65535 on each axis).
    std::smatch m;
    REQUIRE(std::regex_search(r.output, m,
                              std::regex(R"(chosen device: storage buffers up to (\d+) bytes, (\d+) x (\d+) x (\d+) work groups per dispatch, (\d+) path samples per dispatch\n)")));
    CHECK(std::stoull(m[1]) >= (1ull << 27));
    for (int axis = 2; axis <= 4; ++axis) CHECK(std::stoull(m[axis]) >= 65535ull);
    CHECK(std::stoull(m[5]) > 0ull);
}

TEST_CASE("cli: LANTERN_DEVICE moves the default mark, and an unknown device exits 2") {
    RunResult plain = run_lantern("devices");
    REQUIRE(plain.exit_code == 0);
    std::vector<ListedDevice> devices = parse_device_list(plain.output);
    REQUIRE_FALSE(devices.empty());
    for (const ListedDevice& d : devices) {
        if (!d.has_compute) continue;
        for (const std::string& choice : {d.index, d.name}) {
            RunResult r = run_lantern("devices", "LANTERN_DEVICE=\"" + choice + "\"");
            INFO("LANTERN_DEVICE=" << choice << ":\n" << r.output);
            REQUIRE(r.exit_code == 0);
            std::vector<ListedDevice> listed = parse_device_list(r.output);
            REQUIRE(listed.size() == devices.size());
            size_t marked = 0;
            for (const ListedDevice& l : listed) marked += l.is_default;
            CHECK(marked == 1);
            // A name may match an earlier device too; an index names exactly one.
            if (choice == d.index) CHECK(listed[std::stoul(d.index)].is_default);
        }
    }
    const std::string missing = std::to_string(devices.size() + 90);
    RunResult bad = run_lantern("devices", "LANTERN_DEVICE=" + missing);
    INFO(bad.output);
    CHECK(bad.exit_code == 2);
    CHECK_THAT(bad.output, Catch::Contains("no Vulkan device matches '" + missing + "'"));
    CHECK(parse_device_list(bad.output).empty()); // nothing listed under a wrong choice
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
