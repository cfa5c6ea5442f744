// `lantern render --frame N` on an animated camera (scenes/cornell-box-flythrough.json, and
// a glTF model's animation in tests/scene/camera_animation_test.cpp): a key's frame is the
// still scene with that key's camera, pixel for pixel, on both backends; the EXR records
// the frame; bad frames exit 2 writing nothing; parts of different frames do not merge.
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

namespace {

const std::string kSmall = " --res 20x20 --spp 2 -q --no-png";

void render_ok(const std::string& args, const fs::path& out) {
    RunResult r = run_lantern("render " + args + kSmall + " -o " + quoted(out));
    INFO("render " << args << ":\n" << r.output);
    REQUIRE(r.exit_code == 0);
}

// The flythrough with its camera_path replaced by a still camera at its frame-12 key.
fs::path still_at_key_12(const fs::path& dir) {
    std::string text = test::read_file(test::source_path("scenes/cornell-box-flythrough.json"));
    const size_t begin = text.find("\"camera_path\"");
    const size_t end = text.find("\"film\"");
    REQUIRE(begin != std::string::npos);
    REQUIRE(end != std::string::npos);
    text = text.substr(0, begin) +
           R"("camera": {"position": [120, 300, -650], "look_at": [278, 250, 280], "fov": 39.3},
  )" + text.substr(end);
    const fs::path path = dir / "still.json";
    test::write_file(path, text);
    return path;
}

} // namespace

TEST_CASE("cli: --frame N of a camera_path is the still scene with that key's camera, recorded as lantern:frame") {
    const fs::path dir = test::temp_dir("cli-frame");
    const std::string fly = test::quoted(fs::path(test::source_path("scenes/cornell-box-flythrough.json")));
    const std::string still = quoted(still_at_key_12(dir));
    for (const char* backend : {"gpu", "embree"}) {
        INFO(backend);
        const std::string b = std::string(" --backend ") + backend;
        render_ok(fly + " --frame 12" + b, dir / "frame12.exr");
        render_ok(still + b, dir / "still.exr");
        render_ok(fly + " --frame 13" + b, dir / "frame13.exr");
        const ExrFile f12 = read_exr((dir / "frame12.exr").string());
        const ExrFile s = read_exr((dir / "still.exr").string());
        CHECK(f12.rgb.rgb == s.rgb.rgb);
        CHECK(read_exr((dir / "frame13.exr").string()).rgb.rgb != s.rgb.rgb);
        CHECK(find_int(f12.meta, "lantern:frame") == 12);
        CHECK_FALSE(find_int(s.meta, "lantern:frame").has_value());
    }
}

TEST_CASE("cli: a frame outside the animation, or of a still scene, exits 2 and writes nothing") {
    const fs::path dir = test::temp_dir("cli-frame-bad");
    const fs::path out = dir / "out.exr";
    RunResult r = run_lantern("render " +
                              test::quoted(fs::path(test::source_path("scenes/cornell-box-flythrough.json"))) +
                              " --frame 49" + kSmall + " -o " + quoted(out));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("cornell-box-flythrough.json: frame 49 is outside the "
                                         "camera animation, which has frames 0 to 48"));
    r = run_lantern("render " + test::quoted(fs::path(test::source_path("scenes/cornell-box.json"))) +
                    " --frame 0" + kSmall + " -o " + quoted(out));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("the scene's camera is not animated"));
    CHECK_FALSE(fs::exists(out));
}

TEST_CASE("cli: merge and assemble refuse parts of different frames") {
    const fs::path dir = test::temp_dir("cli-frame-merge");
    const std::string fly = test::quoted(fs::path(test::source_path("scenes/cornell-box-flythrough.json"))) +
                            " --backend embree";
    render_ok(fly + " --frame 3", dir / "a.exr");
    render_ok(fly + " --frame 4 --seed-offset 2", dir / "b.exr");
    RunResult r = run_lantern("merge " + quoted(dir / "a.exr") + " " + quoted(dir / "b.exr") +
                              " -o " + quoted(dir / "m.exr"));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("is frame 4 of an animation but"));
    CHECK_THAT(r.output, Catch::Contains("is frame 3; only renders of one frame merge"));
    CHECK_FALSE(fs::exists(dir / "m.exr"));
    render_ok(fly + " --frame 3 --tile 1/2", dir / "t0.exr");
    render_ok(fly + " --frame 4 --tile 2/2", dir / "t1.exr");
    r = run_lantern("assemble " + quoted(dir / "t0.exr") + " " + quoted(dir / "t1.exr") + " -o " +
                    quoted(dir / "f.exr"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("only parts of one frame assemble"));
    CHECK_FALSE(fs::exists(dir / "f.exr"));
}
