// `lantern render --integrator radiosity` end to end on both backends, and its bad inputs.
#include "cli_support.h"
#include "support.h"

#include "io/compare.h"
#include "io/exr.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

namespace fs = std::filesystem;

using lantern::test::run_lantern;
using lantern::test::RunResult;

namespace {

// scenes/radiosity/cornell-box.json with `integrator` replaced (coarse, to stay fast).
fs::path cornell_with(const fs::path& dir, const std::string& name, const std::string& integrator) {
    return lantern::test::scene_with_integrator(dir, "scenes/radiosity/cornell-box.json", name,
                                                integrator);
}

} // namespace

TEST_CASE("cli: render --integrator radiosity renders the Cornell box on both backends") {
    fs::path dir = lantern::test::temp_dir("radiosity-cli");
    fs::path scene =
        cornell_with(dir, "coarse.json",
                     R"({"type": "path", "patch_size": 240, "samples": 4, "adaptive": false})");
    glm::dvec3 means[2];
    int k = 0;
    for (const char* backend : {"gpu", "embree"}) {
        fs::path out = dir / (std::string(backend) + ".exr");
        RunResult r = run_lantern("render " + lantern::test::quoted(scene) +
                                  " --integrator radiosity --backend " + backend +
                                  " --res 32x32 --spp 2 -q -o " + lantern::test::quoted(out));
        INFO(backend << ": " << r.output);
        REQUIRE(r.exit_code == 0);
        lantern::ExrFile f = lantern::read_exr(out.string());
        CHECK(f.meta.strings["lantern:integrator"] == "radiosity");
        means[k++] = lantern::mean_rgb(f.rgb);
    }
    INFO("gpu " << means[0].x << ", embree " << means[1].x);
    CHECK(means[0].x > 0.1);
    CHECK(std::abs(means[0].x - means[1].x) <= 0.005 * means[1].x);
    CHECK(std::abs(means[0].z - means[1].z) <= 0.005 * means[1].z);
}

TEST_CASE("cli: radiosity's bad inputs exit with 2 and say what is wrong") {
    fs::path dir = lantern::test::temp_dir("radiosity-cli-bad");
    fs::path bad_solver =
        cornell_with(dir, "solver.json", R"({"type": "radiosity", "solver": "sor"})");
    RunResult r = run_lantern("render " + lantern::test::quoted(bad_solver) +
                              " --backend embree -q -o " + lantern::test::quoted(dir / "a.exr"));
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("integrator.solver") != std::string::npos);
    fs::path too_fine = cornell_with(dir, "fine.json", R"({"type": "radiosity", "patch_size": 1})");
    r = run_lantern("render " + lantern::test::quoted(too_fine) + " --backend embree -q -o " +
                    lantern::test::quoted(dir / "b.exr"));
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("max_patches") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "b.exr"));
}
