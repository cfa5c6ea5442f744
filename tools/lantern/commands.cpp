#include "commands.h"

#include "progress.h"

#include "bench.h"
#include "bench_compare.h"

#include "core/error.h"
#include "gpu/path_tracer.h"
#include "integrator/integrator.h"
#include "io/render_files.h"
#include "scene/loader.h"
#include "scene/transform.h"
#include "vk/context.h"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <regex>

namespace fs = std::filesystem;

namespace lantern::cli {

namespace {

// With --time and no --spp the render runs until the time is up; this only bounds the
// sample indices.
constexpr uint32_t kTimeLimitedSpp = 1u << 24;

std::atomic<bool> g_interrupted{false};

void on_sigint(int) { g_interrupted.store(true); }

// The first Ctrl-C stops after the current pass and writes the image; SA_RESETHAND puts the
// default action back, so a second one ends the process at once.
void install_sigint_handler() {
    struct sigaction sa {};
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, nullptr);
}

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
    if (!a.integrator.empty()) {
        scene.integrator = a.integrator;
        scene.integrator_place = SourcePlace{}; // an error names the option, not the file
    }
    if (a.ao_radius >= 0.0f) scene.ao.radius = a.ao_radius;
    if (a.ao_distance >= 0.0f) scene.ao.max_distance = a.ao_distance;
    if (a.ao_bias >= 0.0f) scene.ao.bias = a.ao_bias;
    if (a.ao_samples > 0) scene.ao.samples = a.ao_samples;
    if (a.ao_blur >= 0) scene.ao.blur = uint32_t(a.ao_blur);
    if (a.photons > 0) scene.photon.photons = a.photons;
    if (a.photon_radius >= 0.0f) scene.photon.radius = a.photon_radius;
    if (!a.curvature.empty()) scene.curvature_view_mean = a.curvature == "mean";
}

// --crop X,Y,W,H or --tile I/N (the I-th of N bands of whole rows, from the top).
PixelRect parse_region(const RenderArgs& a, uint32_t w, uint32_t h) {
    if (!a.crop.empty() && !a.tile.empty())
        throw InputError("--crop and --tile cannot be combined (a tile is a crop)");
    if (!a.crop.empty()) {
        std::smatch m;
        if (!std::regex_match(a.crop, m, std::regex(R"((\d{1,6}),(\d{1,6}),(\d{1,6}),(\d{1,6}))")))
            throw InputError("--crop '" + a.crop + "': expected X,Y,WIDTH,HEIGHT in pixels, e.g. "
                             "0,0,128,64");
        PixelRect r{uint32_t(std::stoul(m[1])), uint32_t(std::stoul(m[2])),
                    uint32_t(std::stoul(m[3])), uint32_t(std::stoul(m[4]))};
        if (r.width == 0 || r.height == 0)
            throw InputError("--crop '" + a.crop + "': the width and height must be at least 1");
        if (uint64_t(r.x) + r.width > w || uint64_t(r.y) + r.height > h)
            throw InputError("--crop '" + a.crop + "' reaches outside the " + std::to_string(w) +
                             "x" + std::to_string(h) + " frame");
        return r;
    }
    if (!a.tile.empty()) {
        std::smatch m;
        if (!std::regex_match(a.tile, m, std::regex(R"((\d{1,6})/(\d{1,6}))")))
            throw InputError("--tile '" + a.tile + "': expected INDEX/COUNT, e.g. 2/4 for the "
                             "second of four bands of rows");
        uint32_t index = uint32_t(std::stoul(m[1])), count = uint32_t(std::stoul(m[2]));
        if (count < 1 || index < 1 || index > count)
            throw InputError("--tile '" + a.tile + "': INDEX must be 1 to COUNT");
        if (count > h)
            throw InputError("--tile '" + a.tile + "': " + std::to_string(count) +
                             " bands do not fit in " + std::to_string(h) + " rows");
        uint32_t y0 = uint32_t(uint64_t(index - 1) * h / count);
        uint32_t y1 = uint32_t(uint64_t(index) * h / count);
        return PixelRect{0, y0, w, y1 - y0};
    }
    return PixelRect{0, 0, w, h};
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

const char* stop_reason(const RenderStats& s) {
    if (s.cancelled) return "interrupted";
    if (s.timed_out) return "time limit";
    return "complete";
}

int run_render(const RenderArgs& a) {
    // Every option is checked before the scene is loaded or a device is touched, so that a
    // typo costs nothing.
    const Backend backend = parse_backend(a.backend);
    if (!a.integrator.empty()) check_integrator_name(a.integrator, "", {}, "--integrator");
    if (!std::isfinite(a.exposure)) throw InputError("--exposure must be a finite number");
    const bool timed = !a.time_limit.empty();
    double time_limit = 0.0;
    if (timed) {
        char* end = nullptr;
        time_limit = std::strtod(a.time_limit.c_str(), &end);
        if (end != a.time_limit.c_str() + a.time_limit.size() || !std::isfinite(time_limit) ||
            time_limit <= 0.0)
            throw InputError("--time '" + a.time_limit +
                             "': expected a positive number of seconds");
    }
    PngOptions png_options;
    png_options.exposure = a.exposure;
    png_options.tonemap = parse_tonemap(a.tonemap);
    const ProgressMode progress_mode =
        a.quiet ? ProgressMode::none : parse_progress_mode(a.progress);
    OutputPaths out = output_paths(a);

    Scene scene = a.scene.empty() ? builtin_cornell_box() : load_scene_file(a.scene);
    if (a.frame >= 0) select_frame(scene, uint64_t(a.frame));
    apply_overrides(a, scene);
    check_scene_integrator(scene);
    if (a.flatten_instances) expand_instances(scene);
    if (a.sums && !integrator_keeps_sums(scene.integrator))
        throw InputError("--sums: the " + scene.integrator +
                         " integrator adds its samples as floats and keeps no exact sums; "
                         "its runs merge to float rounding without --sums");
    const uint32_t w = scene.film.width, h = scene.film.height;
    if (w == 0 || h == 0 || scene.film.spp == 0)
        throw InputError("the film needs a resolution and a sample count of at least 1");

    RenderOptions options;
    options.spp = timed && a.spp == 0 ? kTimeLimitedSpp : scene.film.spp;
    options.sample_offset = a.seed_offset;
    if (uint64_t(options.sample_offset) + options.spp > std::numeric_limits<uint32_t>::max())
        throw InputError("--seed-offset " + std::to_string(a.seed_offset) + " plus " +
                         std::to_string(options.spp) + " samples passes the last sample index " +
                         std::to_string(std::numeric_limits<uint32_t>::max()));
    options.crop = parse_region(a, w, h);
    options.samples_per_pass = a.samples_per_pass;
    options.path_kernel = parse_path_kernel(a.kernel);
    options.wavefront_paths = a.wavefront_paths;
    options.one_render = true;
    options.time_limit_s = time_limit;
    options.cancel = &g_interrupted;

    std::string device_name = "Embree CPU reference";
    std::unique_ptr<vk::Context> ctx;
    if (backend == Backend::gpu) {
        vk::ContextOptions co;
        co.device = a.device;
        co.validation = a.validate;
        ctx = std::make_unique<vk::Context>(co);
        device_name = ctx->info().name;
        options.dispatch_budget = gpu::dispatch_budget_for(*ctx);
    }
    // Patches become meshes on the backend that renders them, before the integrator adapts
    // the scene (the curvature view colours meshes).
    if (has_surfaces_to_tessellate(scene)) {
        const TessellationReport t = tessellate_scene(scene, backend, ctx.get());
        if (!a.quiet)
            std::fprintf(stderr,
                         "lantern: tessellated %zu Bezier patches, %zu NURBS surfaces, %zu "
                         "implicit surfaces and %zu Bezier curves into %llu triangles (%s) in "
                         "%.0f ms\n",
                         t.patches, t.surfaces, t.implicit, t.curves, (unsigned long long)t.triangles,
                         backend_name(backend), t.milliseconds);
    }
    if (!scene.implicit_surfaces.empty() && !a.quiet)
        std::fprintf(stderr, "lantern: %zu implicit surfaces traced directly\n",
                     scene.implicit_surfaces.size());
    adapt_scene_to_integrator(scene);
    if (scene.curvature_view_scale > 0.0f && !a.quiet)
        std::fprintf(stderr,
                     scene.curvature_view_mean
                         ? "lantern: curvature view (mean): blue H <= %.4g, white H = 0, red H >= "
                           "%.4g (per unit length; the 95th percentile of |H|)\n"
                         : "lantern: curvature view: blue K <= %.4g, white K = 0, red K >= %.4g "
                           "(per unit area; the 95th percentile of |K|)\n",
                     -double(scene.curvature_view_scale), double(scene.curvature_view_scale));
    ProgressBar bar(a.backend, options.crop.pixel_count(), progress_mode, time_limit);
    options.progress = [&](uint32_t done, uint32_t total) { bar.update(done, total); };
    install_sigint_handler();
    PreparedScene prepared(scene, backend, ctx.get());
    RenderOutput result = make_integrator(scene.integrator, prepared)->render(options);
    bar.finish();
    const RenderStats& stats = result.stats;
    if (stats.samples_per_pixel == 0) {
        std::fprintf(stderr, "lantern: interrupted before the first pass finished; nothing written\n");
        return kExitInterrupted;
    }

    ImageMetadata meta;
    meta.set_int("lantern:spp", stats.samples_per_pixel);
    meta.set_int("lantern:seed", scene.film.seed);
    meta.set_int("lantern:sample_offset", options.sample_offset);
    meta.set_string("lantern:scene", scene.source);
    meta.set_string("lantern:device", device_name);
    meta.set_string("lantern:backend", a.backend);
    meta.set_string("lantern:integrator", scene.integrator);
    meta.set_string("lantern:stopped", stop_reason(stats));
    if (a.frame >= 0) meta.set_int("lantern:frame", a.frame);
    RenderFiles files;
    files.exr = out.exr;
    files.png = out.png;
    files.png_options = png_options;
    files.placement = FramePlacement{w, h, int32_t(options.crop.x), int32_t(options.crop.y)};
    if (a.sums && result.film) files.film = &*result.film;
    NonfiniteCounts bad = write_render_files(files, result.beauty, result.layers, meta);
    // Only now: a first Ctrl-C while the files are written must not leave a temporary file.
    std::signal(SIGINT, SIG_DFL);

    if (!a.quiet) {
        std::string region = options.crop == PixelRect{0, 0, w, h}
                                 ? ""
                                 : " (crop " + std::to_string(options.crop.width) + "x" +
                                       std::to_string(options.crop.height) + " at " +
                                       std::to_string(options.crop.x) + "," +
                                       std::to_string(options.crop.y) + ")";
        const std::string bands =
            stats.bands > 1 ? ", in " + std::to_string(stats.bands) + " bands of rows" : "";
        const char* stopped = stats.cancelled   ? ", interrupted"
                              : stats.timed_out ? ", time limit reached"
                                                : "";
        const std::string engine =
            stats.kernel ? a.backend + " (" + stats.kernel + ")" : a.backend;
        std::fprintf(stderr,
                     "lantern: %ux%u%s, %u spp, %s on %s: %s (%u passes of up to %u spp%s)%s\n", w,
                     h, region.c_str(), stats.samples_per_pixel, engine.c_str(),
                     device_name.c_str(), format_seconds(stats.seconds).c_str(), stats.passes,
                     stats.samples_per_pass, bands.c_str(), stopped);
        for (const std::string* p : {&out.exr, &out.png})
            if (!p->empty()) std::fprintf(stderr, "lantern: wrote %s\n", p->c_str());
    }
    // Reported even with -q: a NaN or Inf is a bug in an integrator worth knowing about.
    if (bad.total() > 0)
        std::fprintf(stderr,
                     "lantern: warning: %zu non-finite values (NaN or Inf) were written as 0 "
                     "(%zu in R, G, B; %zu in other layers)\n",
                     bad.total(), bad.beauty, bad.layers);
    if (ctx && ctx->validation_enabled() && !ctx->validation_messages().empty()) {
        for (const auto& m : ctx->validation_messages())
            std::fprintf(stderr, "lantern: validation: %s\n", m.c_str());
        return kExitDeviceError;
    }
    return stats.cancelled ? kExitInterrupted : kExitOk;
}

int run_devices() {
    auto devices = vk::Context::list_devices();
    if (devices.empty()) {
        std::printf("no Vulkan devices found (on Debian: apt-get install mesa-vulkan-drivers)\n");
        return kExitDeviceError;
    }
    vk::Context ctx; // shows which one is chosen by default (honours LANTERN_DEVICE)
    for (const auto& d : devices)
        std::printf("%s %u: %s (%s, Vulkan %s%s%s)%s\n", d.index == ctx.info().index ? "*" : " ",
                    d.index, d.name.c_str(), d.type.c_str(), d.api_version.c_str(),
                    d.driver.empty() ? "" : ", ", d.driver.c_str(),
                    d.has_compute ? "" : " [no compute queue]");
    const auto& limits = ctx.properties().limits;
    std::printf("* = chosen by default (discrete > integrated > virtual > CPU; override with "
                "--device N|name or LANTERN_DEVICE)\n");
    std::printf("chosen device: storage buffers up to %u bytes, %u x %u x %u work groups per "
                "dispatch, %llu path samples per dispatch\n",
                limits.maxStorageBufferRange, limits.maxComputeWorkGroupCount[0],
                limits.maxComputeWorkGroupCount[1], limits.maxComputeWorkGroupCount[2],
                static_cast<unsigned long long>(gpu::dispatch_budget_for(ctx)));
    return kExitOk;
}

} // namespace

int report_errors(const std::function<int()>& f) {
    try {
        return f();
    } catch (const InputError& e) {
        std::fprintf(stderr, "lantern: error: %s\n", e.what());
        return kExitBadInput;
    } catch (const DeviceError& e) {
        std::fprintf(stderr, "lantern: device error: %s\n", e.what());
        return kExitDeviceError;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "lantern: error: out of host memory (the scene or image is too large "
                             "for this machine)\n");
        return kExitDeviceError;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lantern: internal error: %s\n", e.what());
        return kExitDeviceError;
    }
}

void add_render_command(CLI::App& app, RenderArgs& a) {
    CLI::App* r = app.add_subcommand(
        "render", "Render a scene (.json) or a model (.gltf, .glb, .obj, .ply, .stl) to a float RGB "
                  "EXR and an sRGB PNG beside it. With no scene, renders the built-in Cornell box "
                  "(scenes/cornell-box.json).");
    r->add_option("scene", a.scene,
                  "Scene file: Lantern JSON (docs/scene-format.md), glTF 2.0, or an OBJ, PLY or "
                  "STL mesh (framed by a made-up camera under a white sky)");
    r->add_option("-o,--output", a.output,
                  "Output file: X.exr writes X.exr and X.png; X.png writes only the PNG "
                  "[default: <scene name>.exr in the current directory]");
    r->add_option("--spp", a.spp, "Samples per pixel [default: the scene's film.spp; unlimited "
                                  "with --time]")
        ->check(CLI::Range(1u, 1000000u));
    r->add_option("--time", a.time_limit,
                  "SECONDS: stop after about this many seconds (before a pass that would "
                  "overrun it), or at --spp, whichever comes first");
    r->add_option("--res", a.resolution, "Resolution WIDTHxHEIGHT, e.g. 256x256 [default: the scene's]");
    r->add_option("--seed", a.seed, "Random seed [default: the scene's film.seed]")
        ->check(CLI::Range(int64_t(0), int64_t(UINT32_MAX)));
    r->add_option("--seed-offset", a.seed_offset,
                  "Index of the first sample: runs of N spp at offsets 0, N, 2N... are parts of "
                  "one run, and `lantern merge` joins them (bit for bit when rendered with "
                  "--sums) [default: 0]");
    r->add_option("--frame", a.frame,
                  "Render frame N of the scene's camera animation (a JSON camera_path, or a glTF "
                  "animation of the camera at 24 fps); the EXR records it as lantern:frame "
                  "[default: the still camera]")
        ->check(CLI::Range(int64_t(0), int64_t(kMaxAnimationFrames) * 2));
    r->add_option("--crop", a.crop,
                  "Render only the rectangle X,Y,WIDTH,HEIGHT of the frame (pixels from the top "
                  "left); the EXR keeps its place in the frame for `lantern assemble`");
    r->add_option("--tile", a.tile,
                  "Render only band INDEX of COUNT equal bands of rows, e.g. 2/4 (a crop)");
    r->add_option("--samples-per-pass", a.samples_per_pass,
                  "Samples per pixel per GPU pass; lower it if a slow GPU resets (device lost) "
                  "[default: tuned to the device]")
        ->check(CLI::Range(1u, 1000000u));
    r->add_option("--max-depth", a.max_depth,
                  "Maximum surface interactions per path (1 = direct light only) [default: the scene's]")
        ->check(CLI::Range(1u, 1024u));
    r->add_option("--device", a.device,
                  "Vulkan device: index or name substring (see `lantern devices`), or gpu:K "
                  "for the K-th GPU by PCI address (as nvidia-smi and Slurm number them); also "
                  "LANTERN_DEVICE [default: discrete > integrated > CPU]");
    r->add_option("--backend", a.backend, "gpu (Vulkan compute) or embree (CPU reference)")
        ->check(CLI::IsMember({"gpu", "embree"}));
    r->add_option("--kernel", a.kernel,
                  "The GPU path tracer's kernels: mega (one kernel runs each whole path), "
                  "wavefront (a kernel per stage: camera rays, closest hits, shading per "
                  "material type, over queues in device memory; the path and Whitted "
                  "integrators, the sdf-steps view and the photon integrator's photon tracing; "
                  "the other integrators have one form) or "
                  "auto (the faster on the device as measured: on a CPU device such as "
                  "lavapipe, the wavefront for scenes of at least 4 material types, path-traced "
                  "scenes with SDF objects, and path or Whitted renders of fewer than 4 M "
                  "samples, whose megakernel would take longer to create than to pay back, else "
                  "mega; mega on GPUs) [default: auto]")
        ->check(CLI::IsMember({"mega", "wavefront", "auto"}));
    r->add_option("--wavefront-paths", a.wavefront_paths,
                  "Paths the wavefront keeps in flight: a pass runs its paths in batches of this "
                  "many, each slot about 230 bytes of device memory, 48 more per punctual light "
                  "(Whitted: about 160, and 64 per entry of its ray stack, min(max_depth, 16) "
                  "of them) [default: 65536 on a CPU "
                  "device, 1048576 on a GPU]")
        ->check(CLI::Range(64u, 1u << 24));
    std::string integrator_help = "Integrator [default: the scene's]:";
    for (const IntegratorInfo& e : integrators())
        integrator_help += std::string("\n  ") + e.name + ": " + e.description;
    r->add_option("--integrator", a.integrator, integrator_help);
    r->add_option("--ao-radius", a.ao_radius,
                  "SSAO hemisphere radius in scene units; 0 = a tenth of the scene's size "
                  "[default: the scene's integrator.ao_radius]")
        ->check(CLI::NonNegativeNumber);
    r->add_option("--ao-distance", a.ao_distance,
                  "Ray-traced AO: reach of the occlusion rays; 0 = the radius [default: the "
                  "scene's integrator.ao_distance]")
        ->check(CLI::NonNegativeNumber);
    r->add_option("--ao-bias", a.ao_bias,
                  "SSAO depth bias, a fraction of the radius [default: the scene's, 0.025]")
        ->check(CLI::Range(0.0f, 1.0f));
    r->add_option("--ao-samples", a.ao_samples,
                  "SSAO kernel samples, and ray-traced AO rays per pixel sample [default: the "
                  "scene's, 16]")
        ->check(CLI::Range(1u, 64u));
    r->add_option("--ao-blur", a.ao_blur,
                  "SSAO depth-aware blur radius in pixels, 0 = off [default: the scene's, 2]")
        ->check(CLI::Range(0, 8));
    r->add_option("--photons", a.photons,
                  "Photon mapping: photons emitted per pass (one pass per sample) [default: the "
                  "scene's integrator.photons, 100000]")
        ->check(CLI::Range(1u, 1u << 26));
    r->add_option("--photon-radius", a.photon_radius,
                  "Photon mapping: gather radius of the first pass in scene units, shrinking "
                  "with the passes; 0 = automatic [default: the scene's integrator.photon_radius]")
        ->check(CLI::NonNegativeNumber);
    r->add_option("--curvature", a.curvature,
                  "The curvature view's curvature: gaussian (the notes' angle deficit) or mean "
                  "(the cotangent formula) [default: the scene's integrator.curvature, gaussian]")
        ->check(CLI::IsMember({"gaussian", "mean"}));
    r->add_option("--exposure", a.exposure, "PNG exposure in stops [default: 0]");
    r->add_option("--tonemap", a.tonemap,
                  "PNG tone mapping before sRGB encoding: clamp or filmic (ACES fit) [default: clamp]")
        ->check(CLI::IsMember({"clamp", "filmic"}));
    r->add_option("--progress", a.progress,
                  "auto (a bar when stderr is a terminal), bar, lines (one per pass) or none")
        ->check(CLI::IsMember({"auto", "bar", "lines", "none"}));
    r->add_flag("--no-png", a.no_png, "Write only the EXR");
    r->add_flag("--sums", a.sums,
                "Also store each pixel's exact sample sums in the EXR (UINT channels sums.*), "
                "so that `lantern merge` of runs with different --seed-offset gives the one "
                "longer run bit for bit (every integrator but ao and ssao; farm passes use it)");
    r->add_flag("--flatten-instances", a.flatten_instances,
                "Store every instance as a world-space copy of its mesh instead of tracing a "
                "two-level BVH (for comparisons; the memory budget still applies)");
    r->add_flag("--validate", a.validate,
                "Enable the Khronos validation layer (also LANTERN_VALIDATION=1); any message "
                "makes the exit code 1");
    r->add_flag("-q,--quiet", a.quiet, "No progress or summary (warnings still appear)");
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
    CLI::App* c = b->add_subcommand(
        "compare",
        "Compare two `bench --json` files: every figure they share, its change, and a flag (WORSE, "
        "BETTER, CHANGED) where it moved by more than the two runs' spread together (the ranges "
        "of their timed runs do not overlap; counts and sizes on any change; figures timed once "
        "are shown, never flagged). Rates and ratios are better higher, times lower.");
    c->add_option("old", a.compare_files, "OLD.json NEW.json")->expected(2)->required();
    c->add_flag("--strict", a.strict, "Exit 1 when any figure got worse beyond the spread");
    c->add_flag("--flagged", a.flagged_only, "Print only the flagged figures and those in one file");
}

int run_selected(CLI::App& app, const CliArgs& args) {
    if (app.got_subcommand("render")) return report_errors([&] { return run_render(args.render); });
    if (app.got_subcommand("merge")) return report_errors([&] { return run_merge(args.merge); });
    if (app.got_subcommand("assemble"))
        return report_errors([&] { return run_assemble(args.assemble); });
    if (app.got_subcommand("diff")) return report_errors([&] { return run_diff(args.diff); });
    if (app.got_subcommand("farm"))
        return report_errors([&] { return run_farm(*app.get_subcommand("farm"), args.farm); });
    if (app.got_subcommand("bench"))
        return report_errors([&] {
            const BenchArgs& bench_args = args.bench;
            if (app.get_subcommand("bench")->got_subcommand("compare")) {
                BenchCompareOptions c;
                c.old_path = bench_args.compare_files.at(0);
                c.new_path = bench_args.compare_files.at(1);
                c.strict = bench_args.strict;
                c.flagged_only = bench_args.flagged_only;
                return run_bench_compare(c);
            }
            BenchOptions o;
            o.runs = bench_args.quick ? 1 : bench_args.runs;
            o.warmup = bench_args.quick ? 0 : bench_args.warmup;
            o.quick = bench_args.quick;
            o.scenes = bench_args.scenes;
            o.only = bench_args.only;
            o.json_path = bench_args.json_path;
            return run_bench(o, bench_args.device, bench_args.validate);
        });
    if (app.got_subcommand("mesh-info")) return report_errors([&] { return run_mesh_info(args.mesh_info); });
    if (app.got_subcommand("devices")) return report_errors(run_devices);
    return kExitBadInput;
}

} // namespace lantern::cli
