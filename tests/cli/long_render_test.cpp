// Long renders from the command line: runs that merge exactly (--seed-offset), parts of a
// frame (--crop, --tile) that assemble into the whole, stopping by time, Ctrl-C, and the
// same command giving the same file.
#include "cli_support.h"
#include "support.h"

#include "io/exr.h"

#include <catch2/catch.hpp>

#include <csignal>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <regex>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace lantern;
using test::quoted;
using test::run_lantern;
using test::RunResult;

namespace {

ExrFile render_to(const fs::path& out, const std::string& args) {
    RunResult r = run_lantern("render " + args + " -q --no-png -o " + quoted(out));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    return read_exr(out.string());
}

std::string text_meta(const ExrFile& f, const std::string& key) {
    auto it = f.meta.strings.find(key);
    return it == f.meta.strings.end() ? "" : it->second;
}

} // namespace

// The GPU drivers' own versions of these (same pass plan, same sums) are in tests/gpu; the
// CLI's part is the same for both backends, so most of these run on the fast Embree one.
TEST_CASE("cli: 8 spp merged with 8 spp at --seed-offset 8 equals a 16 spp run") {
    fs::path dir = test::temp_dir("cli-merge");
    const std::string common = "--res 24x16 --backend embree";
    ExrFile full = render_to(dir / "full.exr", common + " --spp 16");
    CHECK_FALSE(full.film);
    // With --sums the runs store their exact sums, and the merge is the 16 spp run bit for
    // bit, beauty and layers.
    ExrFile a = render_to(dir / "a.exr", common + " --spp 8 --sums");
    ExrFile b = render_to(dir / "b.exr", common + " --spp 8 --seed-offset 8 --sums");
    REQUIRE(a.film);
    CHECK(a.film->kind == FilmKind::path);
    CHECK(find_int(b.meta, "lantern:sample_offset") == 8);
    CHECK(a.rgb.rgb != b.rgb.rgb);
    RunResult r = run_lantern("merge " + quoted(dir / "a.exr") + " " + quoted(dir / "b.exr") +
                              " -o " + quoted(dir / "m.exr"));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output.find("warning") == std::string::npos);
    ExrFile m = read_exr((dir / "m.exr").string());
    CHECK(find_int(m.meta, "lantern:spp") == 16);
    CHECK(find_int(m.meta, "lantern:sample_offset") == 0);
    CHECK(m.rgb.rgb == full.rgb.rgb);
    REQUIRE(m.layers.size() == full.layers.size());
    for (size_t l = 0; l < m.layers.size(); ++l) CHECK(m.layers[l].data == full.layers[l].data);
    CHECK_FALSE(m.film);
    // merge --sums keeps them, for a later merge.
    r = run_lantern("merge --sums " + quoted(dir / "a.exr") + " " + quoted(dir / "b.exr") +
                    " -o " + quoted(dir / "ms.exr"));
    REQUIRE(r.exit_code == 0);
    CHECK(read_exr((dir / "ms.exr").string()).film);

    // Without sums the images are weighted by their sample counts: float rounding, said so.
    render_to(dir / "a-plain.exr", common + " --spp 8");
    r = run_lantern("merge " + quoted(dir / "a-plain.exr") + " " + quoted(dir / "b.exr") +
                    " -o " + quoted(dir / "w.exr"));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("not bit for bit"));
    ExrFile w = read_exr((dir / "w.exr").string());
    double worst = 0.0;
    for (size_t i = 0; i < w.rgb.rgb.size(); ++i)
        worst = std::max(worst, std::abs(double(w.rgb.rgb[i]) - full.rgb.rgb[i]) /
                                    std::max(1e-3, std::abs(double(full.rgb.rgb[i]))));
    INFO("largest relative difference " << worst);
    CHECK(worst < 1e-5); // float rounding of the runs' means, nothing more
    r = run_lantern("merge --sums " + quoted(dir / "a-plain.exr") + " " + quoted(dir / "b.exr") +
                    " -o " + quoted(dir / "x.exr"));
    CHECK(r.exit_code == 2);
    CHECK_FALSE(fs::exists(dir / "x.exr"));

    // The AO integrators add floats and keep no sums: --sums is refused before rendering.
    r = run_lantern("render " + common + " --spp 1 --integrator ao --sums -q -o " +
                    quoted(dir / "ao.exr"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("--sums: the ao integrator"));
    CHECK_FALSE(fs::exists(dir / "ao.exr"));
}

TEST_CASE("cli: tiles and crops are exactly the pixels of the full render and assemble into it") {
    fs::path dir = test::temp_dir("cli-tiles");
    {
        const char* backend = "embree";
        const std::string common = std::string("--res 40x30 --spp 3 --backend ") + backend;
        ExrFile full = render_to(dir / "full.exr", common);
        std::string parts;
        for (int i = 1; i <= 3; ++i) {
            fs::path p = dir / ("tile" + std::to_string(i) + ".exr");
            ExrFile t = render_to(p, common + " --tile " + std::to_string(i) + "/3");
            CHECK(t.rgb.width == 40);
            CHECK(t.rgb.height == 10);
            CHECK(t.placement.y == 10 * (i - 1));
            CHECK(t.placement.frame_height == 30);
            parts += " " + quoted(p);
        }
        RunResult r = run_lantern("assemble" + parts + " -o " + quoted(dir / "whole.exr"));
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        ExrFile whole = read_exr((dir / "whole.exr").string());
        CHECK(whole.rgb.rgb == full.rgb.rgb);
        CHECK(find_int(whole.meta, "lantern:spp") == 3);

        ExrFile crop = render_to(dir / "crop.exr", common + " --crop 7,5,20,12");
        REQUIRE(crop.rgb.width == 20);
        REQUIRE(crop.rgb.height == 12);
        CHECK(crop.placement.x == 7);
        CHECK(crop.placement.y == 5);
        bool same = true;
        for (uint32_t y = 0; y < 12; ++y)
            for (uint32_t x = 0; x < 20; ++x)
                same = same && crop.rgb.at(x, y) == full.rgb.at(x + 7, y + 5);
        CHECK(same);
    }
}

TEST_CASE("cli: the same scene, seed and device give a byte-identical EXR") {
    fs::path dir = test::temp_dir("cli-determinism");
    for (const char* backend : {"gpu", "embree"}) {
        INFO(backend);
        const std::string args = std::string("--res 32x24 --spp 4 --seed 5 --backend ") + backend;
        render_to(dir / "one.exr", args);
        render_to(dir / "two.exr", args);
        std::string one = test::read_file(dir / "one.exr"), two = test::read_file(dir / "two.exr");
        CHECK(one.size() > 1000);
        CHECK(one == two);
        if (std::string(backend) == "embree") {
            render_to(dir / "other.exr",
                      std::string("--res 32x24 --spp 4 --seed 6 --backend ") + backend);
            CHECK(test::read_file(dir / "other.exr") != one);
        }
    }
}

TEST_CASE("cli: --time stops the render by time and records why it stopped") {
    fs::path dir = test::temp_dir("cli-time");
    fs::path out = dir / "t.exr";
    RunResult r =
        run_lantern("render --res 32x32 --time 1 --no-png -o " + quoted(out));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("time limit reached"));
    // The render's own time (start-up and shader compilation aside, which a loaded CI
    // machine stretches): the limit, give or take a pass.
    std::smatch m;
    REQUIRE(std::regex_search(r.output, m, std::regex(R"(: ([0-9.]+)s \()")));
    const double seconds = std::stod(m[1]);
    CHECK(seconds >= 0.5);
    CHECK(seconds <= 2.0);
    ExrFile f = read_exr(out.string());
    CHECK(text_meta(f, "lantern:stopped") == "time limit");
    CHECK(find_int(f.meta, "lantern:spp").value_or(0) >= 2);
    // With --spp as well, whichever comes first ends it: here the sample count.
    RunResult quick = run_lantern(
        "render --backend embree --res 8x8 --time 100 --spp 2 -q --no-png -o " + quoted(out));
    REQUIRE(quick.exit_code == 0);
    CHECK(find_int(read_exr(out.string()).meta, "lantern:spp") == 2);
}

namespace {

void interrupt_render(const char* backend) {
    INFO(backend);
    fs::path dir = test::temp_dir("cli-sigint");
    fs::path out = dir / "partial.exr";
    int err_pipe[2];
    REQUIRE(pipe(err_pipe) == 0);
    pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        dup2(err_pipe[1], 2);
        close(err_pipe[0]);
        close(err_pipe[1]);
        const std::string o = out.string();
        execl(LANTERN_CLI_PATH, LANTERN_CLI_PATH, "render", "--backend", backend, "--res", "32x32",
              "--spp", "1000000", "--samples-per-pass", "1", "--progress", "lines", "--no-png",
              "-o", o.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    close(err_pipe[1]);
    std::string output;
    bool signalled = false;
    char buf[4096];
    ssize_t n;
    while ((n = read(err_pipe[0], buf, sizeof buf)) > 0) {
        output.append(buf, size_t(n));
        // Interrupt once a few passes are done, so that there is something to write.
        if (!signalled && output.find("pass 3:") != std::string::npos) {
            kill(pid, SIGINT);
            signalled = true;
        }
    }
    close(err_pipe[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    INFO(output);
    REQUIRE(signalled);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    CHECK_THAT(output, Catch::Contains("interrupted"));
    REQUIRE(fs::exists(out));
    ExrFile f = read_exr(out.string());
    int64_t spp = find_int(f.meta, "lantern:spp").value_or(0);
    CHECK(spp >= 3);
    CHECK(spp < 1000000);
    CHECK(text_meta(f, "lantern:stopped") == "interrupted");
    double sum = 0.0;
    for (float v : f.rgb.rgb)
        sum += v;
    CHECK(sum > 0.0);
}

} // namespace

TEST_CASE("cli: Ctrl-C stops after the current pass and writes the image rendered so far") {
    interrupt_render("gpu");
    interrupt_render("embree");
}
