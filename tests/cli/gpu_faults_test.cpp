// GPU failures seen from the command line: device loss and exhaustion of device memory
// (injected, since neither can be caused on demand), each a clear message with the sizes
// involved, exit code 1, and no damage to an existing output; and a frame beyond the
// device's storage-buffer range, which is no failure: it renders in bands of rows.
#include "cli_support.h"
#include "support.h"

#include "io/exr.h"
#include "shared/data/path_sums.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

namespace fs = std::filesystem;
using namespace lantern;
using test::quoted;
using test::run_lantern;
using test::RunResult;

namespace {

void check_failed_cleanly(const RunResult& r, const fs::path& dir, const fs::path& out) {
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.output, Catch::Contains("lantern: device error:"));
    CHECK(test::read_file(out) == "previous render");
    CHECK_FALSE(fs::exists(fs::path(out).replace_extension(".png")));
    CHECK(test::temporary_files(dir).empty());
}

} // namespace

TEST_CASE("cli: a lost device is reported with the pass and the sizes of its dispatches") {
    fs::path dir = test::temp_dir("cli-device-lost");
    fs::path out = dir / "out.exr";
    test::write_file(out, "previous render");
    // Skip the scene uploads: the loss happens during a sample pass.
    RunResult r =
        run_lantern("render --res 24x16 --spp 40 --samples-per-pass 1 -q -o " + quoted(out),
                    "LANTERN_INJECT_FAULT=device-lost:24");
    check_failed_cleanly(r, dir, out);
    CHECK_THAT(r.output, Catch::Contains("VK_ERROR_DEVICE_LOST"));
    CHECK_THAT(r.output, Catch::Contains("during pass"));
    CHECK_THAT(r.output, Catch::Contains("of 24x16 pixels"));
    CHECK_THAT(r.output, Catch::Contains("--samples-per-pass"));
}

TEST_CASE("cli: running out of device memory names the allocation and its size") {
    fs::path dir = test::temp_dir("cli-oom");
    fs::path out = dir / "out.exr";
    test::write_file(out, "previous render");
    RunResult r = run_lantern("render --res 16x16 --spp 1 -q -o " + quoted(out),
                              "LANTERN_INJECT_FAULT=out-of-memory");
    check_failed_cleanly(r, dir, out);
    CHECK_THAT(r.output, Catch::Contains("VK_ERROR_OUT_OF_DEVICE_MEMORY"));
    CHECK(std::regex_search(r.output, std::regex("allocating [0-9]+ bytes")));
}

TEST_CASE("cli: a frame beyond the storage-buffer range renders in bands, as the Embree reference does") {
    RunResult devices = run_lantern("devices");
    std::smatch m;
    REQUIRE(
        std::regex_search(devices.output, m, std::regex("storage buffers up to ([0-9]+) bytes")));
    const uint64_t limit = std::stoull(m[1]);
    // The path tracer's AOV image holds 8 exact sums of 16 bytes a pixel: a crop of one row
    // more than fits, from the middle of a frame twice as tall, so that the second band (the
    // crop's last row) sees the lit box.
    const uint64_t aov_bytes = (PATH_SUM_CHANNELS - PATH_SUM_BEAUTY) * 16;
    const uint64_t width = 2048, rows = limit / (aov_bytes * width) + 1;
    if (rows > 8192)
        LANTERN_SKIP("this device's storage-buffer range (" + std::to_string(limit) +
                     " bytes) holds a 2048x8192 frame");
    fs::path dir = test::temp_dir("cli-too-big");
    const std::string res = " --res " + std::to_string(width) + "x" + std::to_string(2 * rows) +
                            " --crop 0," + std::to_string(rows / 2) + "," + std::to_string(width) +
                            "," + std::to_string(rows) + " --spp 1 --max-depth 1 --no-png -o ";
    RunResult gpu = run_lantern("render" + res + quoted(dir / "gpu.exr"));
    INFO(gpu.output);
    REQUIRE(gpu.exit_code == 0);
    CHECK_THAT(gpu.output, Catch::Contains("in 2 bands of rows"));
    RunResult cpu = run_lantern("render --backend embree" + res + quoted(dir / "embree.exr"));
    REQUIRE(cpu.exit_code == 0);
    const ExrFile a = read_exr((dir / "gpu.exr").string());
    const ExrFile b = read_exr((dir / "embree.exr").string());
    REQUIRE(a.rgb.rgb.size() == b.rgb.rgb.size());
    // Direct light at one sample: the backends differ by float rounding in a few pixels
    // (measured: relative MSE 1.2e-6; a black band would be about 1).
    double sum = 0.0, sum_sq_diff = 0.0;
    for (size_t i = 0; i < a.rgb.rgb.size(); ++i) {
        sum += b.rgb.rgb[i];
        const double d = double(a.rgb.rgb[i]) - b.rgb.rgb[i];
        sum_sq_diff += d * d;
    }
    const double mean = sum / double(b.rgb.rgb.size());
    const double rel_mse = sum_sq_diff / double(b.rgb.rgb.size()) / (mean * mean);
    INFO("relative MSE " << rel_mse);
    CHECK(rel_mse < 2e-6);
    // The last row, which only the second band holds, is lit, as in the reference.
    double last_row = 0.0, last_row_reference = 0.0;
    for (size_t i = (rows - 1) * width * 3; i < rows * width * 3; ++i) {
        last_row += a.rgb.rgb[i];
        last_row_reference += b.rgb.rgb[i];
    }
    CHECK(last_row_reference > 0.0);
    CHECK(last_row == Approx(last_row_reference).epsilon(1e-4));
}
