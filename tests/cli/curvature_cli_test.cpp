// The curvature view and the CSG demo from the command line (docs/csg.md,
// engine/integrator/curvature.h): each renders, says what it shows, and writes its images.
#include "cli_support.h"
#include "support.h"

#include <catch2/catch.hpp>

#include <filesystem>

namespace fs = std::filesystem;

using lantern::test::quoted;
using lantern::test::run_lantern;
using lantern::test::RunResult;

TEST_CASE("cli: the curvature view renders the torus demo and prints its colour scale") {
    fs::path dir = lantern::test::temp_dir("cli-curvature");
    const std::string scene =
        quoted(fs::path(lantern::test::source_path("scenes/geometry/curvature.json")));
    RunResult r = run_lantern("render " + scene + " --res 32x24 --spp 1 -o " +
                              quoted(dir / "torus.exr"));
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("lantern: curvature view: blue K <= -"));
    CHECK(fs::exists(dir / "torus.exr"));
    CHECK(fs::exists(dir / "torus.png"));
    // Any scene, by --integrator: the Cornell box's quads have no interior vertex.
    RunResult box = run_lantern("render --integrator curvature --backend embree --res 16x16 "
                                "--spp 1 -o " + quoted(dir / "box.exr"));
    INFO(box.output);
    CHECK(box.exit_code == 0);
    CHECK(fs::exists(dir / "box.exr"));
}

TEST_CASE("cli: the CSG demo renders on both backends") {
    fs::path dir = lantern::test::temp_dir("cli-csg");
    const std::string scene =
        quoted(fs::path(lantern::test::source_path("scenes/geometry/csg-part.json")));
    for (const char* backend : {"gpu", "embree"}) {
        RunResult r = run_lantern("render " + scene + " --backend " + backend +
                                  " --res 32x24 --spp 1 -q -o " +
                                  quoted(dir / (std::string(backend) + ".exr")));
        INFO(r.output);
        CHECK(r.exit_code == 0);
        CHECK(fs::exists(dir / (std::string(backend) + ".exr")));
    }
}
