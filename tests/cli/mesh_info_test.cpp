// `lantern mesh-info`: the notes' counts of a mesh file on the command line, as text and
// JSON, the Stanford bunny as PLY and GLB alike, and bad input.
#include "cli_support.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

using namespace lantern::test;
namespace fs = std::filesystem;

TEST_CASE("cli: mesh-info reports a cube's counts, chi, genus and angle deficit", "[cli][geometry]") {
    const fs::path dir = temp_dir("mesh-info");
    // A unit cube as six quads (triangulated on load: 12 triangles, 18 edges).
    write_file(dir / "cube.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
                                            "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n");
    RunResult r = run_lantern("mesh-info " + quoted(dir / "cube.obj"));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("vertices    8") && Catch::Contains("edges       18") &&
                             Catch::Contains("faces       12 triangles") &&
                             Catch::Contains("V - E + F = 2") && Catch::Contains("genus       0") &&
                             Catch::Contains("total 12.5663706, 2 pi chi 12.5663706") &&
                             Catch::Contains("a manifold, consistently oriented"));
    r = run_lantern("mesh-info --json " + quoted(dir / "cube.obj"));
    REQUIRE(r.exit_code == 0);
    const nlohmann::json j = nlohmann::json::parse(r.output);
    CHECK(j["vertices"] == 8);
    CHECK(j["euler_characteristic"] == 2);
    CHECK(j["genus"] == 0);
    CHECK(j["total_angle_deficit"].get<double>() == Approx(4.0 * M_PI).epsilon(1e-9));
    CHECK(j["two_pi_chi"].get<double>() == Approx(4.0 * M_PI).epsilon(1e-12));
    CHECK(j["volume"].get<double>() == Approx(1.0).epsilon(1e-9));
    CHECK(j["convex_hull"]["volume"].get<double>() == Approx(1.0).epsilon(1e-9));
    // Mean curvature: every corner of a convex solid bends away from its normal.
    CHECK(j["mean_curvature"]["min"].get<double>() > 0.0);
    CHECK_THAT(r.output, !Catch::Contains("error"));
    // Bad input: a missing file, and a scene with no meshes.
    r = run_lantern("mesh-info " + quoted(dir / "missing.ply"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("missing.ply"));
    write_file(dir / "spheres.json",
               R"({"materials": {"grey": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
                   "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "grey"}]})");
    r = run_lantern("mesh-info " + quoted(dir / "spheres.json"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("spheres.json") && Catch::Contains("no triangle meshes"));
}

TEST_CASE("cli: mesh-info on the Stanford bunny: PLY and GLB alike, 5 holes, genus 0", "[cli][geometry][shared]") {
    const std::string ply = shared_data_path("meshes/bunny.ply"), glb = shared_data_path("meshes/bunny.glb");
    SKIP_WITHOUT(ply);
    SKIP_WITHOUT(glb);
    RunResult a = run_lantern("mesh-info --json " + quoted(fs::path(ply))),
              b = run_lantern("mesh-info --json " + quoted(fs::path(glb)));
    REQUIRE(a.exit_code == 0);
    REQUIRE(b.exit_code == 0);
    nlohmann::json ja = nlohmann::json::parse(a.output), jb = nlohmann::json::parse(b.output);
    ja.erase("file");
    jb.erase("file");
    CHECK(ja == jb);
    CHECK(ja["faces"] == 69451);
    CHECK(ja["boundary_loops"] == 5);
    CHECK(ja["euler_characteristic"] == -3);
    CHECK(ja["genus"] == 0);
    CHECK(ja["total_angle_deficit"].get<double>() == Approx(ja["two_pi_chi"].get<double>()).epsilon(1e-9));
}
