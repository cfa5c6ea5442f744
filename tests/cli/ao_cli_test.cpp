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

namespace {

// The EXR's "ao" channel, one value per pixel.
std::vector<float> ao_channel(const fs::path& exr) {
    lantern::ExrFile f = lantern::read_exr(exr.string());
    for (const auto& l : f.layers)
        for (size_t c = 0; c < l.channels.size(); ++c)
            if (l.channels[c] == "ao") {
                std::vector<float> out;
                for (size_t i = c; i < l.data.size(); i += l.channels.size()) out.push_back(l.data[i]);
                return out;
            }
    FAIL("no ao channel in " << exr);
    return {};
}

std::vector<float> render_ao(const fs::path& dir, const std::string& name, const std::string& args) {
    fs::path out = dir / (name + ".exr");
    RunResult r = run_lantern("render --backend embree --res 24x16 --spp 1 -q --no-png " + args +
                              " -o \"" + out.string() + "\"");
    INFO(args << ": " << r.output);
    REQUIRE(r.exit_code == 0);
    std::vector<float> ao = ao_channel(out);
    REQUIRE(ao.size() == size_t(24 * 16));
    return ao;
}

double mean_of(const std::vector<float>& v) {
    double s = 0.0;
    for (float x : v) s += x;
    return s / double(v.size());
}

} // namespace

TEST_CASE("cli: --ao-distance and --ao-radius set the reach of ray-traced AO's occlusion rays") {
    // The rays' directions do not depend on the reach, so a longer reach can only find more
    // occluders: no pixel gets lighter, and some get darker.
    fs::path dir = lantern::test::temp_dir("ao-cli-distance");
    const std::string common = "--integrator ao --ao-samples 8 ";
    std::vector<float> near = render_ao(dir, "near", common + "--ao-distance 20");
    std::vector<float> far = render_ao(dir, "far", common + "--ao-distance 300");
    size_t darker = 0;
    for (size_t i = 0; i < near.size(); ++i) {
        REQUIRE(far[i] <= near[i]);
        darker += far[i] < near[i];
    }
    INFO("means " << mean_of(near) << " (20) and " << mean_of(far) << " (300)");
    CHECK(darker > near.size() / 4);
    // With no distance the reach is the radius (0 = "the radius").
    std::vector<float> by_radius = render_ao(dir, "radius", common + "--ao-radius 300");
    CHECK(by_radius == far);
    CHECK(render_ao(dir, "radius20", common + "--ao-radius 20") == near);
}

TEST_CASE("cli: --ao-samples is the number of occlusion rays per pixel sample") {
    // At 1 spp a pixel's AO is (rays that escaped) / (rays cast): 0 or 1 with one ray, a
    // multiple of 1/3 with three.
    fs::path dir = lantern::test::temp_dir("ao-cli-samples");
    for (int rays : {1, 3}) {
        std::vector<float> ao = render_ao(dir, "rays" + std::to_string(rays),
                                          "--integrator ao --ao-distance 200 --ao-samples " +
                                              std::to_string(rays));
        size_t strictly_between = 0;
        for (float v : ao) {
            REQUIRE(std::abs(v * rays - std::round(v * rays)) < 1e-5);
            strictly_between += v > 0.0f && v < 1.0f;
        }
        INFO(rays << " rays: " << strictly_between << " pixels strictly between 0 and 1");
        if (rays == 1)
            CHECK(strictly_between == 0);
        else
            CHECK(strictly_between > 0);
    }
}

TEST_CASE("cli: --ao-bias, --ao-blur and --ao-radius shape SSAO") {
    fs::path dir = lantern::test::temp_dir("ao-cli-ssao");
    const std::string common = "--integrator ssao --ao-radius 80 --ao-samples 16 ";
    // A larger depth bias ignores more occluders: no pixel darker, some lighter.
    std::vector<float> no_bias = render_ao(dir, "bias0", common + "--ao-blur 0 --ao-bias 0");
    std::vector<float> big_bias = render_ao(dir, "bias9", common + "--ao-blur 0 --ao-bias 0.9");
    size_t lighter = 0;
    for (size_t i = 0; i < no_bias.size(); ++i) {
        REQUIRE(big_bias[i] >= no_bias[i]);
        lighter += big_bias[i] > no_bias[i];
    }
    CHECK(lighter > 0);
    // The blur is a weighted average of neighbours: within the unblurred range, and
    // smoother (a smaller sum of differences between horizontal neighbours).
    std::vector<float> raw = render_ao(dir, "raw", common + "--ao-blur 0");
    std::vector<float> blurred = render_ao(dir, "blurred", common + "--ao-blur 3");
    CHECK(blurred != raw);
    const auto [lo, hi] = std::minmax_element(raw.begin(), raw.end());
    auto roughness = [](const std::vector<float>& v) {
        double s = 0.0;
        for (size_t y = 0; y < 16; ++y)
            for (size_t x = 0; x + 1 < 24; ++x) s += std::abs(v[y * 24 + x + 1] - v[y * 24 + x]);
        return s;
    };
    for (float v : blurred) {
        REQUIRE(v >= *lo - 1e-6f);
        REQUIRE(v <= *hi + 1e-6f);
    }
    INFO("roughness " << roughness(raw) << " unblurred, " << roughness(blurred) << " blurred");
    CHECK(roughness(blurred) < 0.8 * roughness(raw));
    // A larger hemisphere reaches more of the box's corners and walls: darker on average.
    std::vector<float> small = render_ao(dir, "r20", "--integrator ssao --ao-radius 20 --ao-blur 0");
    std::vector<float> large = render_ao(dir, "r150", "--integrator ssao --ao-radius 150 --ao-blur 0");
    INFO("mean SSAO " << mean_of(small) << " (radius 20), " << mean_of(large) << " (radius 150)");
    CHECK(mean_of(large) < mean_of(small) - 0.02);
}
