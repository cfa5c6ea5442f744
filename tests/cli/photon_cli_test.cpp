// `lantern render --integrator photon` (and the scene's integrator.type "photon") end to end
// on both backends, and its bad parameters.
#include "cli_support.h"
#include "support.h"

#include "io/compare.h"
#include "io/exr.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

namespace fs = std::filesystem;

using lantern::test::quoted;
using lantern::test::run_lantern;
using lantern::test::RunResult;

using lantern::test::scene_with_integrator;

TEST_CASE("cli: render --integrator photon renders the caustic scene on both backends") {
    fs::path dir = lantern::test::temp_dir("photon-cli");
    fs::path scene = scene_with_integrator(dir, "scenes/caustic.json", "caustic.json",
                                R"({"type": "path", "max_depth": 16, "photons": 20000})");
    glm::dvec3 means[2];
    int k = 0;
    for (const char* backend : {"gpu", "embree"}) {
        fs::path out = dir / (std::string(backend) + ".exr");
        RunResult r = run_lantern("render " + quoted(scene) + " --integrator photon --backend " +
                                  backend + " --res 32x32 --spp 2 -q -o " + quoted(out));
        INFO(backend << ": " << r.output);
        REQUIRE(r.exit_code == 0);
        lantern::ExrFile f = lantern::read_exr(out.string());
        CHECK(f.meta.strings["lantern:integrator"] == "photon");
        means[k++] = lantern::mean_rgb(f.rgb);
    }
    INFO("gpu " << means[0].x << ", embree " << means[1].x);
    CHECK(means[0].x > 0.05);
    CHECK(std::abs(means[0].x - means[1].x) <= 0.01 * means[1].x);
}

TEST_CASE("cli: the scene's integrator type photon renders the Cornell box") {
    fs::path dir = lantern::test::temp_dir("photon-cli-type");
    fs::path scene =
        scene_with_integrator(dir, "scenes/cornell-box.json", "cornell.json",
                   R"({"type": "photon", "photons": 10000, "photon_final_gather": 2})");
    fs::path out = dir / "out.exr";
    RunResult r =
        run_lantern("render " + quoted(scene) + " --res 24x24 --spp 2 -q -o " + quoted(out));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    lantern::ExrFile f = lantern::read_exr(out.string());
    CHECK(f.meta.strings["lantern:integrator"] == "photon");
    CHECK(lantern::mean_rgb(f.rgb).x > 0.05);
}

TEST_CASE("cli: bad photon parameters exit 2, name the key and write nothing") {
    fs::path dir = lantern::test::temp_dir("photon-cli-bad");
    struct Bad {
        const char* integrator;
        const char* expected;
    };
    const Bad bad[] = {
        {R"({"type": "photon", "photons": 0})", "integrator.photons"},
        {R"({"type": "photon", "photon_radius": -0.1})", "integrator.photon_radius"},
        {R"({"type": "photon", "photon_alpha": 1.5})", "integrator.photon_alpha"},
        {R"({"type": "photon", "photon_final_gather": 1000})", "integrator.photon_final_gather"},
    };
    int i = 0;
    for (const Bad& b : bad) {
        fs::path scene = scene_with_integrator(dir, "scenes/caustic.json", "bad" + std::to_string(i) + ".json",
                                    b.integrator);
        fs::path out = dir / ("bad" + std::to_string(i++) + ".exr");
        RunResult r = run_lantern("render " + quoted(scene) + " --backend embree --res 8x8 -q -o " +
                                  quoted(out));
        INFO(b.integrator << ": " << r.output);
        CHECK(r.exit_code == 2);
        CHECK(r.output.find(b.expected) != std::string::npos);
        CHECK_FALSE(fs::exists(out));
        CHECK_FALSE(fs::exists(fs::path(out).replace_extension(".png")));
        CHECK(lantern::test::temporary_files(dir).empty());
    }
}

TEST_CASE("cli: --photons and --photon-radius override the scene's keys") {
    fs::path dir = lantern::test::temp_dir("photon-cli-override");
    fs::path by_scene = scene_with_integrator(dir, "scenes/caustic.json", "by-scene.json",
                                   R"({"type": "photon", "photons": 3000, "photon_radius": 0.2})");
    fs::path by_cli = scene_with_integrator(dir, "scenes/caustic.json", "by-cli.json",
                                 R"({"type": "photon", "photons": 50000})");
    const std::string common = " --backend embree --res 16x16 --spp 2 -q -o ";
    fs::path a = dir / "by-scene.exr", b = dir / "by-cli.exr";
    RunResult ra = run_lantern("render " + quoted(by_scene) + common + quoted(a));
    RunResult rb = run_lantern("render " + quoted(by_cli) + " --photons 3000 --photon-radius 0.2" +
                               common + quoted(b));
    INFO(ra.output << rb.output);
    REQUIRE(ra.exit_code == 0);
    REQUIRE(rb.exit_code == 0);
    // The same photons and radius: the same image (the random numbers are counter-based).
    const lantern::Image ia = lantern::read_exr(a.string()).rgb;
    CHECK(lantern::mean_rgb(ia).x > 0.05);
    CHECK(ia.rgb == lantern::read_exr(b.string()).rgb.rgb);
    // ... and without the override the scene's 50000 photons give another image.
    RunResult rc = run_lantern("render " + quoted(by_cli) + " --photon-radius 0.2" + common +
                               quoted(dir / "c.exr"));
    REQUIRE(rc.exit_code == 0);
    CHECK(ia.rgb != lantern::read_exr((dir / "c.exr").string()).rgb.rgb);
    for (const char* bad : {" --photons 0", " --photon-radius -1"}) {
        RunResult r = run_lantern("render " + quoted(by_cli) + bad + common + quoted(dir / "x.exr"));
        INFO(bad << ": " << r.output);
        CHECK(r.exit_code == 2); // bad input
        CHECK(r.output.find(std::string(bad).substr(1, std::string(bad).find(' ', 1) - 1)) !=
              std::string::npos);
        CHECK_FALSE(fs::exists(dir / "x.exr"));
        CHECK_FALSE(fs::exists(dir / "x.png"));
        CHECK(lantern::test::temporary_files(dir).empty());
    }
}
