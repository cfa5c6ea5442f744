// `lantern render --integrator ao|ssao` end to end, on both backends: a grey beauty and the
// EXR's "ao" layer, the AO options on the command line.
#include "cli_support.h"
#include "support.h"

#include "io/exr.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

using lantern::test::run_lantern;
using lantern::test::RunResult;

TEST_CASE("cli: render --integrator ao and ssao write the AO as the beauty and an 'ao' layer") {
    fs::path dir = lantern::test::temp_dir("ao-cli");
    for (const char* integrator : {"ao", "ssao"})
        for (const char* backend : {"gpu", "embree"}) {
            fs::path out = dir / (std::string(integrator) + "-" + backend + ".exr");
            RunResult r = run_lantern(std::string("render --integrator ") + integrator +
                                      " --backend " + backend +
                                      " --res 24x16 --spp 1 --ao-samples 8 --ao-blur 1 "
                                      "--ao-radius 80 --ao-bias 0.05 -q -o \"" +
                                      out.string() + "\"");
            INFO(integrator << " on " << backend << ": " << r.output);
            REQUIRE(r.exit_code == 0);
            lantern::ExrFile f = lantern::read_exr(out.string());
            auto layer = std::find_if(f.layers.begin(), f.layers.end(), [](const auto& l) {
                return std::find(l.channels.begin(), l.channels.end(), "ao") != l.channels.end();
            });
            REQUIRE(layer != f.layers.end());
            REQUIRE(layer->data.size() == size_t(24 * 16));
            float lo = *std::min_element(layer->data.begin(), layer->data.end());
            float hi = *std::max_element(layer->data.begin(), layer->data.end());
            CHECK(lo >= 0.0f);
            CHECK(lo < 0.9f); // the box's corners are occluded
            CHECK(hi <= 1.0f);
            CHECK(f.rgb.rgb[0] == f.rgb.rgb[1]); // grey
            CHECK(f.rgb.rgb[0] == layer->data[0]);
        }
    RunResult bad = run_lantern("render --integrator ssao --ao-blur 9 -q -o \"" +
                                (dir / "bad.exr").string() + "\"");
    CHECK(bad.exit_code == 2);
}
