#include "commands.h"

#include "progress.h"

#include "bench.h"
#include "integrators.h"

#include "core/error.h"
#include "io/exr.h"
#include "io/png.h"
#include "io/sanitize.h"
#include "scene/loader.h"
#include "vk/context.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <regex>

namespace fs = std::filesystem;

namespace lantern::cli {

namespace {

std::atomic<bool> g_interrupted{false};

void on_sigint(int) { g_interrupted.store(true); }

void apply_overrides(const RenderArgs& a, Scene& scene) {
    if (!a.resolution.empty()) {
        std::smatch m;
        if (!std::regex_match(a.resolution, m, std::regex(R"((\d{1,6})x(\d{1,6}))")))
            throw InputError("--res '" + a.resolution + "': expected WIDTHxHEIGHT, e.g. 256x256");
        uint32_t w = uint32_t(std::stoul(m[1])), h = uint32_t(std::stoul(m[2]));
        if (w < 1 || h < 1 || w > 16384 || h > 16384)
            throw InputError("--res '" + a.resolution + "': each side must be 1 to 16384 pixels");
        scene.film.width = w;
        scene.film.height = h;
    }
    if (a.spp > 0) scene.film.spp = a.spp;
    if (a.seed >= 0) scene.film.seed = uint32_t(a.seed);
    if (a.max_depth > 0) scene.max_depth = a.max_depth;
    if (!a.integrator.empty()) scene.integrator = a.integrator;
}

struct OutputPaths {
    std::string exr; // may be empty
    std::string png; // may be empty
};

OutputPaths output_paths(const RenderArgs& a) {
    std::string out = a.output;
    if (out.empty()) {
        std::string stem = a.scene.empty() ? "cornell-box" : fs::path(a.scene).stem().string();
        out = stem + ".exr";
    }
    fs::path p(out);
    std::string ext = p.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    OutputPaths paths;
    if (ext == ".exr") {
        paths.exr = out;
        if (!a.no_png) paths.png = fs::path(out).replace_extension(".png").string();
    } else if (ext == ".png") {
        paths.png = out;
    } else {
        throw InputError("-o '" + out + "': the output must end in .exr (EXR and a PNG beside "
                         "it) or .png (PNG only)");
    }
    fs::path dir = p.parent_path();
    if (!dir.empty() && !fs::is_directory(dir))
        throw InputError("-o '" + out + "': the directory '" + dir.string() + "' does not exist");
    return paths;
}

ToneMap parse_tonemap(const std::string& s) {
    if (s == "clamp") return ToneMap::clamp;
    if (s == "filmic") return ToneMap::filmic;
    throw InputError("--tonemap '" + s + "': expected clamp or filmic");
}

int run_render(const RenderArgs& a) {
    Scene scene = a.scene.empty() ? builtin_cornell_box() : load_scene_file(a.scene);
    apply_overrides(a, scene);
    const IntegratorEntry& integrator = find_integrator(scene.integrator);
    if (a.backend != "gpu" && a.backend != "embree")
        throw InputError("--backend '" + a.backend + "': expected gpu or embree");
    OutputPaths out = output_paths(a);
    PngOptions png_options;
    png_options.exposure = a.exposure;
    png_options.tonemap = parse_tonemap(a.tonemap);
    if (!std::isfinite(a.exposure)) throw InputError("--exposure must be a finite number");

    RenderOptions options;
    options.spp = scene.film.spp;
    options.cancel = &g_interrupted;
    ProgressBar bar(a.backend, uint64_t(scene.film.width) * scene.film.height, !a.quiet);
    options.progress = [&](uint32_t done, uint32_t total) { bar.update(done, total); };
    std::signal(SIGINT, on_sigint);

    std::string device_name = "Embree CPU reference";
    std::unique_ptr<vk::Context> ctx;
    Backend backend = a.backend == "gpu" ? Backend::gpu : Backend::embree;
    if (backend == Backend::gpu) {
        vk::ContextOptions co;
        co.device = a.device;
        co.validation = a.validate;
        ctx = std::make_unique<vk::Context>(co);
        device_name = ctx->info().name;
    }
    RenderOutput result = integrator.render(scene, backend, ctx.get(), options);
    Image& image = result.beauty;
    const RenderStats& stats = result.stats;
    bar.finish();
    std::signal(SIGINT, SIG_DFL);
    if (stats.samples_per_pixel == 0) {
        std::fprintf(stderr, "lantern: interrupted before the first pass finished; nothing written\n");
        return 130;
    }

    size_t bad = sanitize_nonfinite(image.rgb);
    for (ImageLayer& layer : result.layers) bad += sanitize_nonfinite(layer.data);
    ImageMetadata meta;
    meta.ints["lantern:spp"] = stats.samples_per_pixel;
    meta.ints["lantern:seed"] = scene.film.seed;
    meta.strings["lantern:scene"] = scene.source;
    meta.strings["lantern:device"] = device_name;
    meta.strings["lantern:backend"] = a.backend;
    meta.strings["lantern:integrator"] = scene.integrator;
    if (!out.exr.empty()) write_exr(out.exr, image, result.layers, meta);
    if (!out.png.empty()) write_png(out.png, image, png_options);

    if (!a.quiet) {
        std::fprintf(stderr, "lantern: %ux%u, %u spp, %s on %s: %s (%u passes)%s\n",
                     scene.film.width, scene.film.height, stats.samples_per_pixel,
                     a.backend.c_str(), device_name.c_str(), format_seconds(stats.seconds).c_str(),
                     stats.passes, g_interrupted ? ", interrupted" : "");
        if (bad) std::fprintf(stderr, "lantern: %zu non-finite pixel values were written as 0\n", bad);
        for (const std::string* p : {&out.exr, &out.png})
            if (!p->empty()) std::fprintf(stderr, "lantern: wrote %s\n", p->c_str());
    }
    if (ctx && ctx->validation_enabled() && !ctx->validation_messages().empty()) {
        for (const auto& m : ctx->validation_messages())
            std::fprintf(stderr, "lantern: validation: %s\n", m.c_str());
        return 1;
    }
    return g_interrupted ? 130 : 0;
}

int run_devices() {
    auto devices = vk::Context::list_devices();
    if (devices.empty()) {
        std::printf("no Vulkan devices found (on Debian: apt-get install mesa-vulkan-drivers)\n");
        return 1;
    }
    vk::Context ctx; // shows which one is chosen by default (honours LANTERN_DEVICE)
    for (const auto& d : devices)
        std::printf("%s %u: %s (%s, Vulkan %s%s%s)%s\n", d.index == ctx.info().index ? "*" : " ",
                    d.index, d.name.c_str(), d.type.c_str(), d.api_version.c_str(),
                    d.driver.empty() ? "" : ", ", d.driver.c_str(),
                    d.has_compute ? "" : " [no compute queue]");
    std::printf("* = chosen by default (discrete > integrated > virtual > CPU; override with "
                "--device N|name or LANTERN_DEVICE)\n");
    return 0;
}

template <class F> int report_errors(F&& f) {
    try {
        return f();
    } catch (const InputError& e) {
        std::fprintf(stderr, "lantern: error: %s\n", e.what());
        return 2;
    } catch (const DeviceError& e) {
        std::fprintf(stderr, "lantern: device error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lantern: internal error: %s\n", e.what());
        return 1;
    }
}

} // namespace

void add_render_command(CLI::App& app, RenderArgs& a) {
    CLI::App* r = app.add_subcommand(
        "render", "Render a scene (.json, .gltf or .glb) to a float RGB EXR and an sRGB PNG beside "
                  "it. With no scene, renders the built-in Cornell box (scenes/cornell-box.json).");
    r->add_option("scene", a.scene, "Scene file: Lantern JSON (docs/scene-format.md) or glTF 2.0");
    r->add_option("-o,--output", a.output,
                  "Output file: X.exr writes X.exr and X.png; X.png writes only the PNG "
                  "[default: <scene name>.exr in the current directory]");
    r->add_option("--spp", a.spp, "Samples per pixel [default: the scene's film.spp]")
        ->check(CLI::Range(1u, 1000000u));
    r->add_option("--res", a.resolution, "Resolution WIDTHxHEIGHT, e.g. 256x256 [default: the scene's]");
    r->add_option("--seed", a.seed, "Random seed [default: the scene's film.seed]")
        ->check(CLI::Range(int64_t(0), int64_t(UINT32_MAX)));
    r->add_option("--max-depth", a.max_depth,
                  "Maximum surface interactions per path (1 = direct light only) [default: the scene's]")
        ->check(CLI::Range(1u, 1024u));
    r->add_option("--device", a.device,
                  "Vulkan device: index or name substring (see `lantern devices`); also "
                  "LANTERN_DEVICE [default: discrete > integrated > CPU]");
    r->add_option("--backend", a.backend, "gpu (Vulkan compute) or embree (CPU reference)")
        ->check(CLI::IsMember({"gpu", "embree"}));
    std::string integrator_help = "Integrator [default: the scene's]:";
    for (const auto& e : integrators())
        integrator_help += std::string("\n  ") + e.name + ": " + e.description;
    r->add_option("--integrator", a.integrator, integrator_help);
    r->add_option("--exposure", a.exposure, "PNG exposure in stops [default: 0]");
    r->add_option("--tonemap", a.tonemap, "PNG tone mapping: clamp or filmic [default: clamp]")
        ->check(CLI::IsMember({"clamp", "filmic"}));
    r->add_flag("--no-png", a.no_png, "Write only the EXR");
    r->add_flag("--validate", a.validate,
                "Enable the Khronos validation layer (also LANTERN_VALIDATION=1); any message "
                "makes the exit code 1");
    r->add_flag("-q,--quiet", a.quiet, "No progress bar or summary");
}

void add_devices_command(CLI::App& app) {
    app.add_subcommand("devices", "List the Vulkan devices Lantern can use, marking the default");
}

void add_bench_command(CLI::App& app, BenchArgs& a) {
    std::string help = "Measure every GPU stage against Embree on this machine (medians of "
                       "several runs; GPU results are validated before they are timed). Sections:";
    for (const auto& s : bench_sections()) help += std::string("\n  ") + s.name + ": " + s.description;
    CLI::App* b = app.add_subcommand("bench", help);
    b->add_option("scenes", a.scenes, "Extra scene files to include where a section takes scenes");
    b->add_option("--runs", a.runs, "Timed runs per measurement [default: 5]")->check(CLI::Range(1u, 1000u));
    b->add_option("--warmup", a.warmup, "Untimed runs first [default: 1]")->check(CLI::Range(0u, 100u));
    b->add_flag("--quick", a.quick, "Small sizes, one run: checks that everything validates");
    b->add_option("--only", a.only, "Run only sections whose name contains this");
    b->add_option("--json", a.json_path, "Also write the results as JSON to this file");
    b->add_option("--device", a.device, "Vulkan device (as for render)");
    b->add_flag("--validate", a.validate, "Enable the Khronos validation layer");
}

int run_selected(CLI::App& app, const RenderArgs& render_args, const BenchArgs& bench_args) {
    if (app.got_subcommand("render")) return report_errors([&] { return run_render(render_args); });
    if (app.got_subcommand("bench"))
        return report_errors([&] {
            BenchOptions o;
            o.runs = bench_args.quick ? 1 : bench_args.runs;
            o.warmup = bench_args.quick ? 0 : bench_args.warmup;
            o.quick = bench_args.quick;
            o.scenes = bench_args.scenes;
            o.only = bench_args.only;
            o.json_path = bench_args.json_path;
            return run_bench(o, bench_args.device, bench_args.validate);
        });
    if (app.got_subcommand("devices")) return report_errors(run_devices);
    return 2;
}

} // namespace lantern::cli
