// SDF scenes from the command line: each backend renders a demo, and a malformed SDF node
// is rejected with its JSON path before anything is written.
#include "cli_support.h"
#include "support.h"

#include "io/compare.h"
#include "io/exr.h"

#include <catch2/catch.hpp>

#include <filesystem>

namespace fs = std::filesystem;

using lantern::test::quoted;
using lantern::test::run_lantern;
using lantern::test::RunResult;

TEST_CASE("cli: an SDF scene renders on both backends, and they agree") {
    fs::path dir = lantern::test::temp_dir("cli-sdf");
    std::string scene = quoted(fs::path(lantern::test::source_path("scenes/sdf/csg.json")));
    for (const char* backend : {"gpu", "embree"}) {
        fs::path out = dir / (std::string(backend) + ".exr");
        RunResult r = run_lantern("render " + scene + " --backend " + backend +
                                  " --res 24x24 --spp 1 -q -o " + quoted(out));
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        CHECK(fs::exists(out));
    }
    lantern::ExrFile gpu = lantern::read_exr((dir / "gpu.exr").string());
    lantern::ExrFile cpu = lantern::read_exr((dir / "embree.exr").string());
    lantern::ImageDiff d = lantern::compare_images(gpu.rgb, cpu.rgb);
    INFO("relative MSE " << d.relative_mse);
    CHECK(d.relative_mse <= 1e-3);
}

TEST_CASE("cli: a malformed SDF node exits 2 naming its JSON path") {
    fs::path dir = lantern::test::temp_dir("cli-sdf-bad");
    fs::path scene = dir / "bad.json";
    lantern::test::write_file(scene, R"({"materials": {"m": {"type": "diffuse"}},
  "sdf": [{"material": "m", "root": {"type": "union", "children": [
    {"type": "sphere", "radius": 1}, {"type": "torus", "major_radius": 1}]}}]})");
    fs::path out = dir / "out.exr";
    RunResult r =
        run_lantern("render " + quoted(scene) + " --res 8x8 --spp 1 -q -o " + quoted(out));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("sdf[0].root.children[1]"));
    CHECK_THAT(r.output, Catch::Contains("minor_radius"));
    CHECK_FALSE(fs::exists(out));
}

TEST_CASE(
    "cli: the sdf-steps view writes the step counts, and needs SDF objects, and radiosity refuses them") {
    fs::path dir = lantern::test::temp_dir("cli-sdf-steps");
    fs::path out = dir / "steps.exr";
    std::string scene = quoted(fs::path(lantern::test::source_path("scenes/sdf/cube-grid.json")));
    RunResult r = run_lantern("render " + scene +
                              " --integrator sdf-steps --backend embree"
                              " --res 16x16 --spp 1 -q -o " +
                              quoted(out));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    lantern::ExrFile exr = lantern::read_exr(out.string());
    bool has_steps = false;
    for (const auto& layer : exr.layers)
        for (const auto& c : layer.channels)
            has_steps = has_steps || c == "steps";
    CHECK(has_steps);
    RunResult none = run_lantern("render --integrator sdf-steps --res 8x8 --spp 1 -q -o " +
                                 quoted(dir / "box.exr"));
    INFO(none.output);
    CHECK(none.exit_code == 2);
    CHECK_THAT(none.output, Catch::Contains("needs SDF objects"));
    // Radiosity, whose patches are meshes, refuses SDF objects rather than drop them.
    RunResult rad = run_lantern("render " + scene +
                                " --integrator radiosity --res 8x8 --spp 1 -q -o " +
                                quoted(dir / "rad.exr"));
    INFO(rad.output);
    CHECK(rad.exit_code == 2);
    CHECK_THAT(rad.output, Catch::Contains("does not render SDF objects"));
    CHECK_FALSE(fs::exists(dir / "rad.exr"));
}
