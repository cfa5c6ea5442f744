// Bezier patches and NURBS surfaces from the command line (docs/patches.md): the demos
// render on both backends and say what they tessellated; a bad .bpt file or NURBS shape
// is exit 2 with its place, and writes nothing.
#include "cli_support.h"
#include "support.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace fs = std::filesystem;

using lantern::test::quoted;
using lantern::test::run_lantern;
using lantern::test::RunResult;

TEST_CASE("cli: the teapot and NURBS demos tessellate and render on both backends") {
    fs::path dir = lantern::test::temp_dir("cli-patches");
    for (const char* demo : {"teapot", "nurbs-vase"}) {
        const std::string scene = quoted(
            fs::path(lantern::test::source_path(std::string("scenes/geometry/") + demo + ".json")));
        for (const char* backend : {"gpu", "embree"}) {
            const fs::path out = dir / (std::string(demo) + "-" + backend + ".exr");
            RunResult r = run_lantern("render " + scene + " --backend " + backend +
                                      " --res 32x24 --spp 1 -o " + quoted(out));
            INFO(r.output);
            CHECK(r.exit_code == 0);
            CHECK_THAT(r.output, Catch::Contains(std::string(demo) == "teapot"
                                                     ? "tessellated 32 Bezier patches, 0 NURBS"
                                                     : "tessellated 0 Bezier patches, 2 NURBS"));
            CHECK_THAT(r.output, Catch::Contains(std::string("triangles (") + backend + ")"));
            CHECK(fs::exists(out));
        }
    }
    // The curvature view of the tessellated teapot (patches become meshes first).
    RunResult c = run_lantern("render " +
                              quoted(fs::path(lantern::test::source_path("scenes/geometry/teapot.json"))) +
                              " --integrator curvature --backend embree --res 16x12 --spp 1 -o " +
                              quoted(dir / "curvature.exr"));
    INFO(c.output);
    CHECK(c.exit_code == 0);
    CHECK_THAT(c.output, Catch::Contains("curvature view: blue K <= -"));
    // The mean curvature instead, from the command line; and a curvature it does not know.
    RunResult h = run_lantern("render " +
                              quoted(fs::path(lantern::test::source_path("scenes/geometry/curvature.json"))) +
                              " --curvature mean --backend embree --res 16x12 --spp 1 -o " +
                              quoted(dir / "mean.exr"));
    INFO(h.output);
    CHECK(h.exit_code == 0);
    CHECK_THAT(h.output, Catch::Contains("curvature view (mean): blue H <= -"));
    RunResult bad = run_lantern("render " +
                                quoted(fs::path(lantern::test::source_path("scenes/geometry/curvature.json"))) +
                                " --curvature sectional --backend embree -o " + quoted(dir / "bad.exr"));
    CHECK(bad.exit_code == 2);
    CHECK_FALSE(fs::exists(dir / "bad.exr"));
}

TEST_CASE("cli: the traced metaballs demo polygonises one shape and traces the other") {
    fs::path dir = lantern::test::temp_dir("cli-implicit");
    const std::string scene =
        quoted(fs::path(lantern::test::source_path("scenes/geometry/metaballs-traced.json")));
    for (const char* backend : {"gpu", "embree"}) {
        const fs::path out = dir / (std::string("traced-") + backend + ".exr");
        RunResult r = run_lantern("render " + scene + " --backend " + backend +
                                  " --res 32x16 --spp 1 -o " + quoted(out));
        INFO(r.output);
        CHECK(r.exit_code == 0);
        CHECK_THAT(r.output, Catch::Contains("0 NURBS surfaces, 1 implicit surfaces and 0 Bezier curves into"));
        CHECK_THAT(r.output, Catch::Contains("1 implicit surfaces traced directly"));
        CHECK(fs::exists(out));
    }
    // Radiosity cuts patches from meshes: a traced shape is refused, naming the fix.
    RunResult r = run_lantern("render " + scene + " --integrator radiosity --backend embree " +
                              "--res 16x8 --spp 1 -o " + quoted(dir / "radiosity.exr"));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("does not render implicit shapes traced directly"));
    CHECK_FALSE(fs::exists(dir / "radiosity.exr"));
}

TEST_CASE("cli: curves render, and a scene asking for C1 joins it breaks gets one warning") {
    fs::path dir = lantern::test::temp_dir("cli-curves");
    const std::string demo = quoted(fs::path(lantern::test::source_path("scenes/geometry/curves.json")));
    RunResult r = run_lantern("render " + demo + " --backend embree --res 32x24 --spp 1 -o " +
                              quoted(dir / "demo.exr"));
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("and 41 Bezier curves into"));
    CHECK_THAT(r.output, !Catch::Contains("warning"));
    // Join 1 (point 3) turns a corner: G1 and C1 broken, C0 kept (the joint is shared).
    lantern::test::write_file(dir / "corner.json", R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
  "background": [1, 1, 1], "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
  "shapes": [{"type": "bezier_curve", "material": "m", "radius": 0.05, "continuity": "C1",
    "control_points": [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [3, 1, 0], [3, 2, 0], [3, 3, 0]]}]})");
    r = run_lantern("render " + quoted(dir / "corner.json") + " --backend embree --res 16x12 --spp 1 -o " +
                    quoted(dir / "corner.exr"));
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("warning: ") &&
                             Catch::Contains("shapes[0] asks for C1 joins, but 1 break it: "
                                             "shapes[0].control_points at join 1 (point 3)"));
    CHECK(fs::exists(dir / "corner.exr"));
}

TEST_CASE("cli: a bad patch file or NURBS shape is exit 2 with its place, and nothing written") {
    fs::path dir = lantern::test::temp_dir("cli-patches-bad");
    lantern::test::write_file(dir / "bad.bpt", "1\n3 3\n0 0 0\n1 0 zero\n");
    lantern::test::write_file(dir / "patch.json",
                              R"({"materials": {"m": {"type": "diffuse"}}, "shapes": [
  {"type": "bezier_patch", "material": "m", "file": "bad.bpt"}]})");
    RunResult r = run_lantern("render " + quoted(dir / "patch.json") + " -o " + quoted(dir / "a.exr"));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("patch.json:2:53: at shapes[0].file: cannot read patch file: "));
    CHECK_THAT(r.output, Catch::Contains("bad.bpt:4:5: expected a control point coordinate (a finite number) but found 'zero'"));
    CHECK_FALSE(fs::exists(dir / "a.exr"));
    lantern::test::write_file(dir / "nurbs.json",
                              R"({"materials": {"m": {"type": "diffuse"}}, "shapes": [
  {"type": "nurbs", "material": "m", "degree": [1, 1], "knots_u": [0, 0, 1, 1], "knots_v": [0, 0, 1],
   "control_points": [[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, 0]]]}]})");
    r = run_lantern("render " + quoted(dir / "nurbs.json") + " -o " + quoted(dir / "b.exr"));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("nurbs.json:2:92: at shapes[0].knots_v: expected 4 knots"));
    CHECK_FALSE(fs::exists(dir / "b.exr"));
}

TEST_CASE("cli: mesh-info counts a scene's tessellated surfaces") {
    // The NURBS demo: the floor and the light (two open quads), the vase (a disc: its rim is
    // a boundary loop, its pole welded) and the torus (genus 1).
    RunResult r = run_lantern("mesh-info --json " +
                              quoted(fs::path(lantern::test::source_path("scenes/geometry/nurbs-vase.json"))));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json j = nlohmann::json::parse(r.output);
    CHECK(j["components"] == 4);
    CHECK(j["boundary_loops"] == 3);
    CHECK(j["genus"] == 1);
}
