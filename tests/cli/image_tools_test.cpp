// `lantern diff`, `merge` and `assemble` from the command line.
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

TEST_CASE("cli: diff reports the error metrics, writes a heat map and fails over thresholds") {
    fs::path dir = test::temp_dir("cli-diff");
    for (const char* spec : {"a.exr --spp 2", "b.exr --spp 32"}) {
        std::string s = spec;
        RunResult r = run_lantern("render --backend embree --res 24x24 -q --no-png -o " +
                                  quoted(dir / s.substr(0, s.find(' '))) + s.substr(s.find(' ')));
        REQUIRE(r.exit_code == 0);
    }
    RunResult same = run_lantern("diff " + quoted(dir / "a.exr") + " " + quoted(dir / "a.exr"));
    INFO(same.output);
    CHECK(same.exit_code == 0);
    CHECK_THAT(same.output, Catch::Contains("rmse          0\n"));
    CHECK_THAT(same.output, Catch::Contains("flip          0 mean"));

    fs::path heat = dir / "heat.png";
    RunResult d = run_lantern("diff " + quoted(dir / "a.exr") + " " + quoted(dir / "b.exr") +
                              " --heatmap " + quoted(heat));
    INFO(d.output);
    CHECK(d.exit_code == 0);
    for (const char* key : {"rmse", "relative mse", "max abs error", "flip", "spp           2 test",
                            "spp           32 reference"})
        CHECK_THAT(d.output, Catch::Contains(key));
    CHECK(fs::file_size(heat) > 100);

    RunResult over = run_lantern("diff " + quoted(dir / "a.exr") + " " + quoted(dir / "b.exr") +
                                 " --max-rel-mse 0 --max-flip 1");
    CHECK(over.exit_code == 3);
    CHECK_THAT(over.output, Catch::Contains("FAIL: relative MSE"));
    CHECK_THAT(over.output, !Catch::Contains("FAIL: mean FLIP"));
    RunResult under = run_lantern("diff " + quoted(dir / "a.exr") + " " + quoted(dir / "b.exr") +
                                  " --max-rel-mse 100 --max-flip 1");
    CHECK(under.exit_code == 0);
}
