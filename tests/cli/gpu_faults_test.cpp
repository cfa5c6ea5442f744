// GPU failures seen from the command line: device loss and exhaustion of device memory
// (injected, since neither can be caused on demand) and a frame beyond the device's
// storage-buffer range. Each must be a clear message with the sizes involved, exit code 1,
// and no damage to an existing output.
#include "cli_support.h"
#include "support.h"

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

TEST_CASE("cli: a frame beyond the storage-buffer range fails with a message, not a crash") {
    RunResult devices = run_lantern("devices");
    std::smatch m;
    REQUIRE(
        std::regex_search(devices.output, m, std::regex("storage buffers up to ([0-9]+) bytes")));
    const uint64_t limit = std::stoull(m[1]);
    // The accumulation image holds 16 bytes per pixel of the frame.
    const uint64_t rows = limit / (16 * 16384) + 1;
    if (rows > 16384)
        LANTERN_SKIP("this device's storage-buffer range (" + std::to_string(limit) +
                     " bytes) holds any frame");
    fs::path dir = test::temp_dir("cli-too-big");
    fs::path out = dir / "out.exr";
    test::write_file(out, "previous render");
    RunResult r =
        run_lantern("render --res 16384x" + std::to_string(rows) + " --spp 1 -q -o " + quoted(out));
    check_failed_cleanly(r, dir, out);
    CHECK_THAT(r.output, Catch::Contains("the accumulation image needs"));
    CHECK_THAT(r.output, Catch::Contains("storage-buffer limit"));
    CHECK_THAT(r.output, Catch::Contains(std::to_string(limit)));
}
