// What each `lantern render` option does to what is written or printed (the options not
// already covered by their effect in the other CLI tests): the output names, --seed,
// --max-depth, --exposure and --tonemap on the PNG against the sRGB and ACES formulas
// applied to the EXR, --progress, -q, --samples-per-pass, --device (and LANTERN_DEVICE),
// --validate and --kernel. Tiny frames and few samples: the suite runs on 2 cores.
#include "cli_support.h"
#include "support.h"

#include "io/exr.h"

#include <catch2/catch.hpp>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb/stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <regex>

namespace fs = std::filesystem;
using namespace lantern;
using test::quoted;
using test::run_lantern;
using test::RunResult;

namespace {

struct Png {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
};

Png read_png(const fs::path& p) {
    Png png;
    int n = 0;
    std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
        stbi_load(p.string().c_str(), &png.width, &png.height, &n, 3), stbi_image_free);
    REQUIRE(pixels);
    png.rgb.assign(pixels.get(), pixels.get() + size_t(png.width) * png.height * 3);
    return png;
}

// Runs `lantern render <args> -o <out>` and requires exit code 0.
RunResult render_ok(const std::string& args, const fs::path& out) {
    RunResult r = run_lantern("render " + args + " -o " + quoted(out));
    INFO("render " << args << ":\n" << r.output);
    REQUIRE(r.exit_code == 0);
    return r;
}

double mean(const std::vector<float>& v) {
    double s = 0.0;
    for (float x : v) s += x;
    return s / double(v.size());
}

// The sRGB transfer function (IEC 61966-2-1) and the ACES filmic fit (Narkowicz 2015),
// written here from their published formulas, and the 8-bit value they give.
double srgb(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }
double aces(double x) { return x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14); }
int expected_byte(double linear, double exposure, bool filmic) {
    double x = std::max(0.0, linear * std::exp2(exposure));
    double t = filmic ? aces(x) : x;
    return int(std::lround(255.0 * srgb(std::clamp(t, 0.0, 1.0))));
}

// How far the PNG's bytes are from those the formulas give for the EXR's values: the
// largest difference and the fraction that differ at all.
struct ByteErrors {
    int worst = 0;
    double fraction_off = 0.0;
};

ByteErrors byte_errors(const Png& png, const ExrFile& exr, double exposure, bool filmic) {
    REQUIRE(png.rgb.size() == exr.rgb.rgb.size());
    ByteErrors e;
    size_t off = 0;
    for (size_t i = 0; i < png.rgb.size(); ++i) {
        int d = std::abs(int(png.rgb[i]) - expected_byte(exr.rgb.rgb[i], exposure, filmic));
        e.worst = std::max(e.worst, d);
        off += d != 0;
    }
    e.fraction_off = double(off) / double(png.rgb.size());
    return e;
}

// Within one step of the formulas, and exactly on them but for the odd float rounding
// (1% of the bytes would be several hundred in a 16×16 render at a 1% error in a formula).
void check_png_follows(const Png& png, const ExrFile& exr, double exposure, bool filmic) {
    ByteErrors e = byte_errors(png, exr, exposure, filmic);
    INFO("exposure " << exposure << (filmic ? " filmic" : " clamp") << ": worst byte error "
                     << e.worst << ", " << 100.0 * e.fraction_off << "% of bytes off");
    CHECK(e.worst <= 1);
    CHECK(e.fraction_off < 0.01);
}

} // namespace

TEST_CASE("cli: -o/--output X.png writes only the PNG, X.exr both, and no -o the scene's name here") {
    fs::path dir = test::temp_dir("cli-output-names");
    render_ok("--backend embree --res 16x8 --spp 1 -q", dir / "only.png");
    CHECK(fs::exists(dir / "only.png"));
    CHECK_FALSE(fs::exists(dir / "only.exr"));
    Png png = read_png(dir / "only.png");
    CHECK(png.width == 16);
    CHECK(png.height == 8);
    RunResult r = run_lantern("render --backend embree --res 16x8 --spp 1 -q --output " +
                              quoted(dir / "both.exr"));
    REQUIRE(r.exit_code == 0);
    CHECK(fs::exists(dir / "both.exr"));
    CHECK(fs::exists(dir / "both.png"));
    // --no-png: the EXR alone.
    render_ok("--backend embree --res 16x8 --spp 1 -q --no-png", dir / "exr-only.exr");
    CHECK(fs::exists(dir / "exr-only.exr"));
    CHECK_FALSE(fs::exists(dir / "exr-only.png"));
    // No -o: <scene name>.exr and .png in the current directory (the built-in scene's name
    // is cornell-box's).
    fs::path here = dir / "cwd";
    fs::create_directories(here);
    test::write_file(here / "tiny.json",
                     test::read_file(test::source_path("scenes/cornell-box.json")));
    r = run_lantern("render tiny.json --backend embree --res 8x8 --spp 1 -q", "cd " + quoted(here) + " &&");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(fs::exists(here / "tiny.exr"));
    CHECK(fs::exists(here / "tiny.png"));
    r = run_lantern("render --backend embree --res 8x8 --spp 1 -q", "cd " + quoted(here) + " &&");
    REQUIRE(r.exit_code == 0);
    CHECK(fs::exists(here / "cornell-box.exr"));
    CHECK(fs::exists(here / "cornell-box.png"));
}

TEST_CASE("cli: --seed changes the image and is recorded as lantern:seed, beside the backend") {
    fs::path dir = test::temp_dir("cli-seed");
    const std::string common = "--backend embree --res 16x16 --spp 2 -q --no-png";
    render_ok(common, dir / "default.exr");
    render_ok(common + " --seed 11", dir / "s11.exr");
    render_ok(common + " --seed 12", dir / "s12.exr");
    ExrFile d = read_exr((dir / "default.exr").string());
    ExrFile a = read_exr((dir / "s11.exr").string());
    ExrFile b = read_exr((dir / "s12.exr").string());
    CHECK(find_int(d.meta, "lantern:seed") == 0); // the scene's film.seed
    CHECK(find_int(a.meta, "lantern:seed") == 11);
    CHECK(find_int(b.meta, "lantern:seed") == 12);
    CHECK(a.rgb.rgb != b.rgb.rgb);
    CHECK(a.rgb.rgb != d.rgb.rgb);
    CHECK(a.meta.strings["lantern:backend"] == "embree");
    CHECK(a.meta.strings["lantern:device"] == "Embree CPU reference");
}

TEST_CASE("cli: --max-depth 1 is direct light only: the ceiling goes black") {
    // The Cornell box's light faces down from just below the ceiling, so the ceiling is lit
    // only by light that has bounced: with one surface interaction per path it is exactly
    // black, and the whole image darker.
    fs::path dir = test::temp_dir("cli-max-depth");
    const std::string common = "--backend embree --res 16x16 --spp 4 -q --no-png";
    render_ok(common, dir / "deep.exr");
    render_ok(common + " --max-depth 1", dir / "direct.exr");
    render_ok(common + " --max-depth 2", dir / "two.exr");
    const Image deep = read_exr((dir / "deep.exr").string()).rgb;
    const Image direct = read_exr((dir / "direct.exr").string()).rgb;
    const Image two = read_exr((dir / "two.exr").string()).rgb;
    // The top two rows, away from the side walls, see only the ceiling (the light shows in
    // row 2 at this resolution).
    int ceiling = 0, black_in_direct = 0, lit_in_deep = 0;
    for (uint32_t y = 0; y < 2; ++y)
        for (uint32_t x = 3; x < 13; ++x) {
            glm::vec3 c = direct.at(x, y);
            ++ceiling;
            black_in_direct += c.x == 0.0f && c.y == 0.0f && c.z == 0.0f;
            lit_in_deep += deep.at(x, y).x > 0.0f;
        }
    INFO("of " << ceiling << " ceiling pixels, black at depth 1: " << black_in_direct
               << ", lit at depth 8: " << lit_in_deep);
    CHECK(black_in_direct == ceiling);
    CHECK(lit_in_deep == ceiling);
    INFO("means: depth 1 " << mean(direct.rgb) << ", 2 " << mean(two.rgb) << ", 8 " << mean(deep.rgb));
    CHECK(mean(direct.rgb) < 0.9 * mean(two.rgb));
    CHECK(mean(two.rgb) < mean(deep.rgb));
}

TEST_CASE("cli: --exposure scales the PNG by 2^stops before sRGB encoding and leaves the EXR alone") {
    fs::path dir = test::temp_dir("cli-exposure");
    const std::string common = "--backend embree --res 16x16 --spp 2 -q";
    render_ok(common, dir / "e0.exr");
    render_ok(common + " --exposure 1", dir / "e1.exr");
    render_ok(common + " --exposure -2", dir / "em2.exr");
    ExrFile exr = read_exr((dir / "e0.exr").string());
    CHECK(read_exr((dir / "e1.exr").string()).rgb.rgb == exr.rgb.rgb);
    CHECK(read_exr((dir / "em2.exr").string()).rgb.rgb == exr.rgb.rgb);
    Png p0 = read_png(dir / "e0.png"), p1 = read_png(dir / "e1.png"), pm2 = read_png(dir / "em2.png");
    // Each byte is round(255 · sRGB(min(1, v · 2^stops))) of the EXR's value v.
    check_png_follows(p0, exr, 0.0, false);
    check_png_follows(p1, exr, 1.0, false);
    check_png_follows(pm2, exr, -2.0, false);
    size_t brighter = 0, darker = 0;
    for (size_t i = 0; i < p0.rgb.size(); ++i) {
        REQUIRE(p1.rgb[i] >= p0.rgb[i]);
        REQUIRE(pm2.rgb[i] <= p0.rgb[i]);
        brighter += p1.rgb[i] > p0.rgb[i];
        darker += pm2.rgb[i] < p0.rgb[i];
    }
    CHECK(brighter > p0.rgb.size() / 2);
    CHECK(darker > p0.rgb.size() / 2);
}

TEST_CASE("cli: --tonemap filmic is the ACES fit in the PNG, clamp the default, and the EXR unchanged") {
    fs::path dir = test::temp_dir("cli-tonemap");
    const std::string common = "--backend embree --res 16x16 --spp 2 -q --exposure 1";
    render_ok(common, dir / "default.exr");
    render_ok(common + " --tonemap clamp", dir / "clamp.exr");
    render_ok(common + " --tonemap filmic", dir / "filmic.exr");
    ExrFile exr = read_exr((dir / "clamp.exr").string());
    CHECK(read_exr((dir / "filmic.exr").string()).rgb.rgb == exr.rgb.rgb);
    Png def = read_png(dir / "default.png"), clamp = read_png(dir / "clamp.png"),
        filmic = read_png(dir / "filmic.png");
    CHECK(def.rgb == clamp.rgb);
    check_png_follows(clamp, exr, 1.0, false);
    check_png_follows(filmic, exr, 1.0, true); // round(255 · sRGB(ACES(v · 2)))
    size_t differ = 0;
    for (size_t i = 0; i < clamp.rgb.size(); ++i) differ += clamp.rgb[i] != filmic.rgb[i];
    CHECK(differ > clamp.rgb.size() / 2);
}

TEST_CASE("cli: --progress lines prints a line per pass, none and auto (not a terminal) none, bar a bar, and -q nothing") {
    fs::path dir = test::temp_dir("cli-progress");
    const std::string common = "--backend embree --res 8x8 --spp 3 --samples-per-pass 1 --no-png";
    const fs::path out = dir / "p.exr";
    const std::regex pass_line(R"(lantern: pass (\d+): (\d+)/3 spp, )");
    auto pass_lines = [&](const std::string& text) {
        std::vector<std::pair<int, int>> found;
        for (auto it = std::sregex_iterator(text.begin(), text.end(), pass_line);
             it != std::sregex_iterator(); ++it)
            found.push_back({std::stoi((*it)[1]), std::stoi((*it)[2])});
        return found;
    };
    RunResult lines = render_ok(common + " --progress lines", out);
    INFO(lines.output);
    CHECK(pass_lines(lines.output) == std::vector<std::pair<int, int>>{{1, 1}, {2, 2}, {3, 3}});
    CHECK_THAT(lines.output, Catch::Contains("(3 passes of up to 1 spp)"));
    for (const char* mode : {"none", "auto"}) {
        RunResult r = render_ok(common + " --progress " + mode, out);
        INFO(mode << ": " << r.output);
        CHECK(pass_lines(r.output).empty());
        CHECK_THAT(r.output, !Catch::Contains("\r"));
        CHECK_THAT(r.output, Catch::Contains("(3 passes of up to 1 spp)")); // the summary stays
    }
    RunResult bar = render_ok(common + " --progress bar", out);
    INFO(bar.output);
    CHECK(pass_lines(bar.output).empty());
    CHECK_THAT(bar.output, Catch::Contains("\rembree ["));
    CHECK_THAT(bar.output, Catch::Contains("[##############################] 3/3 spp"));
    // -q and --quiet: not a byte on stdout or stderr, even with --progress lines.
    for (const char* quiet : {"-q", "--quiet"}) {
        RunResult q = render_ok(common + " --progress lines " + quiet, out);
        INFO(quiet << ": '" << q.output << "'");
        CHECK(q.output.empty());
        CHECK(fs::exists(out));
    }
}

TEST_CASE("cli: --samples-per-pass sets the passes, and passes do not change the image") {
    fs::path dir = test::temp_dir("cli-samples-per-pass");
    const std::string common = "--res 16x16 --spp 5 --no-png --progress lines";
    RunResult one = render_ok(common + " --samples-per-pass 5", dir / "one.exr");
    RunResult three = render_ok(common + " --samples-per-pass 2", dir / "three.exr");
    INFO(one.output << three.output);
    CHECK_THAT(one.output, Catch::Contains("5 spp, gpu ("));
    CHECK_THAT(one.output, Catch::Contains("(1 passes of up to 5 spp)"));
    CHECK_THAT(three.output, Catch::Contains("(3 passes of up to 2 spp)")); // 2 + 2 + 1
    CHECK_THAT(three.output, Catch::Contains("lantern: pass 3: 5/5 spp"));
    ExrFile a = read_exr((dir / "one.exr").string()), b = read_exr((dir / "three.exr").string());
    CHECK(find_int(b.meta, "lantern:spp") == 5);
    REQUIRE(a.rgb.rgb.size() == b.rgb.rgb.size());
    double worst = 0.0;
    for (size_t i = 0; i < a.rgb.rgb.size(); ++i)
        worst = std::max(worst, std::abs(double(a.rgb.rgb[i]) - b.rgb.rgb[i]) /
                                    std::max(1e-3, std::abs(double(a.rgb.rgb[i]))));
    INFO("largest relative difference " << worst);
    CHECK(worst < 1e-5); // the same samples, summed in other groups
}

TEST_CASE("cli: --device and LANTERN_DEVICE pick a listed device, and an unknown one exits 2 writing nothing") {
    RunResult list = run_lantern("devices");
    INFO(list.output);
    REQUIRE(list.exit_code == 0);
    std::vector<test::ListedDevice> devices = test::parse_device_list(list.output);
    REQUIRE_FALSE(devices.empty());
    fs::path dir = test::temp_dir("cli-device");
    for (const test::ListedDevice& d : devices) {
        if (!d.has_compute) continue;
        INFO("device " << d.index << ": " << d.name);
        fs::path out = dir / ("d" + d.index + ".exr");
        render_ok("--res 8x8 --spp 1 -q --no-png --device " + d.index, out);
        CHECK(read_exr(out.string()).meta.strings["lantern:device"] == d.name);
        // By name, in any case (a substring matches too, but a short one may name an
        // earlier device first).
        std::string upper = d.name;
        std::transform(upper.begin(), upper.end(), upper.begin(), ::toupper);
        render_ok("--res 8x8 --spp 1 -q --no-png --device \"" + upper + "\"", out);
        CHECK(read_exr(out.string()).meta.strings["lantern:device"] == d.name);
        // (LANTERN_DEVICE's choice of a device: "cli: LANTERN_DEVICE moves the default mark".)
    }
    const std::string missing = std::to_string(devices.size() + 90);
    for (const std::string& how : {std::string("--device ") + missing, std::string("")}) {
        fs::path out = dir / "bad.exr";
        RunResult r = run_lantern("render --res 8x8 --spp 1 -q " + how + " -o " + quoted(out),
                                  how.empty() ? "LANTERN_DEVICE=" + missing : "");
        INFO((how.empty() ? "LANTERN_DEVICE" : how) << ": " << r.output);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.output, Catch::Contains("no Vulkan device matches '" + missing + "'"));
        CHECK_THAT(r.output, Catch::Contains("available: 0: "));
        CHECK_FALSE(fs::exists(out));
        CHECK_FALSE(fs::exists(dir / "bad.png"));
    }
}

TEST_CASE("cli: --validate turns the Khronos validation layer on") {
    // With the layer hidden from the Vulkan loader, asking for it is a device error (exit 1)
    // and not asking renders as usual; the ctest environment's LANTERN_VALIDATION=1 (which
    // asks too) is removed for this.
    fs::path dir = test::temp_dir("cli-validate");
    const std::string hidden = "env -u LANTERN_VALIDATION VK_LOADER_LAYERS_DISABLE='*validation*'";
    const std::string args = "render --res 8x8 --spp 1 -q --no-png -o ";
    RunResult probe = run_lantern(args + quoted(dir / "probe.exr"), hidden + " LANTERN_VALIDATION=1");
    if (probe.exit_code == 0)
        LANTERN_SKIP("this Vulkan loader cannot hide a layer (VK_LOADER_LAYERS_DISABLE needs 1.3.234)");
    RunResult off = run_lantern(args + quoted(dir / "off.exr"), hidden);
    INFO(off.output);
    CHECK(off.exit_code == 0);
    CHECK(fs::exists(dir / "off.exr"));
    RunResult on = run_lantern(args + quoted(dir / "on.exr") + " --validate", hidden);
    INFO(on.output);
    CHECK(on.exit_code == 1);
    CHECK_THAT(on.output, Catch::Contains("validation layer was requested but is not installed"));
    CHECK_FALSE(fs::exists(dir / "on.exr"));
    // Where the layer is installed, a clean render with it on exits 0.
    RunResult shown = run_lantern(args + quoted(dir / "shown.exr") + " --validate",
                                  "env -u LANTERN_VALIDATION");
    INFO(shown.output);
    if (shown.output.find("not installed") == std::string::npos) CHECK(shown.exit_code == 0);
}

TEST_CASE("cli: --kernel wavefront writes the megakernel's image, with the path and the Whitted integrators, and an unknown kernel is exit 2 with nothing written") {
    fs::path dir = test::temp_dir("cli-kernel");
    const std::string common = "--res 12x10 --spp 2 --no-png";
    render_ok(common + " --kernel mega", dir / "mega.exr");
    render_ok(common + " --kernel wavefront --wavefront-paths 64", dir / "wavefront.exr");
    const RunResult automatic = render_ok(common, dir / "auto.exr");
    // A one-off render of fewer than 4 M samples: `auto` takes the wavefront on a CPU device
    // (the megakernel's creation would cost more than it gains), and says so.
    const bool cpu_device = automatic.output.find("llvmpipe") != std::string::npos;
    CHECK_THAT(automatic.output, Catch::Contains(cpu_device ? "gpu (wavefront)" : "gpu (megakernel)"));
    const Image mega = read_exr((dir / "mega.exr").string()).rgb;
    CHECK(read_exr((dir / "wavefront.exr").string()).rgb.rgb == mega.rgb);
    CHECK(read_exr((dir / "auto.exr").string()).rgb.rgb == mega.rgb);
    RunResult unknown = run_lantern("render " + common + " --kernel fast -o " + quoted(dir / "fast.exr"));
    CHECK(unknown.exit_code == 2);
    CHECK_FALSE(fs::exists(dir / "fast.exr"));
    // The Whitted integrator has its stages too.
    render_ok(common + " --integrator whitted --kernel mega", dir / "whitted-mega.exr");
    const RunResult whitted =
        render_ok(common + " --integrator whitted --kernel wavefront", dir / "whitted.exr");
    CHECK_THAT(whitted.output, Catch::Contains("gpu (wavefront)"));
    CHECK(read_exr((dir / "whitted.exr").string()).rgb.rgb ==
          read_exr((dir / "whitted-mega.exr").string()).rgb.rgb);
}
