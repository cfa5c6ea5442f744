#include "bench.h"
#include "bench_ao.h"
#include "bench_csg.h"
#include "bench_implicit.h"
#include "bench_tessellation.h"
#include "bench_photon.h"
#include "bench_radiosity.h"
#include "bench_sdf.h"
#include "bench_scenes.h"
#include "bench_traversal.h"

#include "core/error.h"
#include "gpu/scene_kernel.h"
#include "io/compare.h"
#include "scene/loader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

namespace lantern::cli {

namespace {

// The bunny of ../shared/data on the short block of the Cornell box (written beside the
// system's temporary files, since the mesh's path is absolute); "" when the data is absent.
std::string cornell_bunny_scene(const BenchOptions& options) {
    const std::string bunny = bench_data_dir(options) + "/meshes/bunny.glb";
    if (!std::filesystem::exists(bunny)) return "";
    nlohmann::json j = nlohmann::json::parse(
        std::ifstream(std::string(LANTERN_SCENES_DIR) + "/cornell-box.json"));
    j["shapes"].push_back({{"type", "mesh"},
                           {"name", "bunny"},
                           {"file", bunny},
                           {"material", "white"},
                           {"transform", {{"scale", 1500}, {"translate", {211, 115.5, 170}}}}});
    const std::string path =
        (std::filesystem::temp_directory_path() / "lantern-bench-cornell-bunny.json").string();
    std::ofstream(path) << j.dump(1);
    return path;
}

// Path-traced samples per second on the GPU, by the megakernel and by the wavefront, and on
// the Embree backend, each GPU image first checked against Embree's; the megakernel also
// with the generic kernel (LANTERN_GENERIC_KERNELS), so that what specialising gains stays
// measured; and the time to the first pixel of each (a 16x16 frame at 1 spp, from the
// scene to the image: BVH build and upload, kernels from the warm caches, render).
// --quick: the Cornell box alone, small.
void bench_pathtrace(BenchEnv& env) {
    struct Case {
        std::string name;
        std::function<Scene()> load; // an empty function: skipped (its data is absent)
        double max_rel_mse;          // GPU against Embree, just above what they achieve
        uint32_t size;
    };
    auto file = [](const char* f) {
        return [f] { return load_scene_file(std::string(LANTERN_SCENES_DIR) + "/" + f); };
    };
    auto bench_scene = [&](const char* name) -> std::function<Scene()> {
        for (const auto& s : bench_scenes(env.options))
            if (s->name == name) return [scene = &s->scene] { return *scene; };
        std::fprintf(stderr, "bench: pathtrace: %s skipped: its mesh is absent\n", name);
        return {};
    };
    const std::string cornell_bunny = cornell_bunny_scene(env.options);
    std::vector<Case> cases = {
        {"cornell-box", [] { return builtin_cornell_box(); }, 1e-6, 256},
        {"cornell-box-glass", file("cornell-box-glass.json"), 1e-4, 128},
        // (1.5e-4: a few paths through its rough glass part ways)
        {"materials-showcase", file("materials-showcase.json"), 2e-4, 128},
        {"caustic", file("caustic.json"), 1e-4, 128},
        {"sdf smooth-blend", file("sdf/smooth-blend.json"), 1e-4, 128},
        {"cornell-bunny", cornell_bunny.empty() ? std::function<Scene()>()
                                                : [cornell_bunny] { return load_scene_file(cornell_bunny); },
         1e-6, 128},
        {"bunny", bench_scene("bunny"), 1e-6, 128},
        {"bunny-loop2", bench_scene("bunny-loop2"), 1e-6, 128}};
    if (env.options.quick) cases.resize(1);
    const std::pair<PathKernel, const char*> kernels[] = {{PathKernel::mega, "megakernel"},
                                                          {PathKernel::wavefront, "wavefront"}};
    for (const Case& c : cases) {
        if (!c.load) continue;
        Scene scene = c.load();
        const uint32_t size = env.options.quick ? 32 : c.size;
        scene.film.width = scene.film.height = size;
        RenderOptions ro;
        ro.spp = env.options.quick ? 2 : 16;
        const double samples = double(size) * size * ro.spp;
        const std::string name = c.name + " " + std::to_string(size) + "x" + std::to_string(size) +
                                 " " + std::to_string(ro.spp) + " spp";
        IntegratorPair pair(env.ctx, scene, "path");
        const Image embree_image = pair.embree->render(ro).beauty;
        const Runs cpu_wall = median_render_seconds(env.options, *pair.embree, ro);
        env.report.add({"pathtrace", name, "Msamples/s", "embree (wall clock, all threads)",
                        samples / cpu_wall.median * 1e-6, "Msamples/s", cpu_wall.spread});
        double mega_seconds = 0.0, mega_spread = 0.0;
        for (const auto& [kernel, kernel_name] : kernels) {
            ro.path_kernel = kernel;
            const std::string k = kernel_name;
            const Image gpu_image = pair.gpu->render(ro).beauty;
            env.report.add({"pathtrace", name, "relative MSE", "gpu " + k + " vs embree",
                            compare_images(gpu_image, embree_image).relative_mse, ""});
            if (!images_agree(env, "pathtrace", name + " (" + k + ")", gpu_image, embree_image,
                              c.max_rel_mse))
                continue;
            const Runs gpu_wall = median_render_seconds(env.options, *pair.gpu, ro);
            const Runs gpu_kernel = median_kernel_seconds(env.options, *pair.gpu, ro);
            env.report.add({"pathtrace", name, "Msamples/s", "gpu " + k + " (wall clock, with transfers)",
                            samples / gpu_wall.median * 1e-6, "Msamples/s", gpu_wall.spread});
            if (gpu_kernel.median > 0.0)
                env.report.add({"pathtrace", name, "Msamples/s", "gpu " + k + " (kernel timestamps)",
                                samples / gpu_kernel.median * 1e-6, "Msamples/s", gpu_kernel.spread});
            env.report.add({"pathtrace", name, "ratio gpu/embree", "gpu " + k + " wall / embree wall",
                            cpu_wall.median / gpu_wall.median, "×", cpu_wall.spread + gpu_wall.spread});
            if (kernel == PathKernel::mega) {
                mega_seconds = gpu_wall.median;
                mega_spread = gpu_wall.spread;
            } else if (mega_seconds > 0.0) {
                env.report.add({"pathtrace", name, "ratio wavefront/megakernel", "gpu wall",
                                mega_seconds / gpu_wall.median, "×", mega_spread + gpu_wall.spread});
            }
        }
        if (env.options.quick) continue;
        ro.path_kernel = PathKernel::mega;
        gpu::set_generic_kernels(true);
        auto generic = make_integrator("path", pair.gpu_scene);
        generic->render(ro); // compiles the megakernel (when `auto` is not it) while generic
        gpu::set_generic_kernels(false);
        const Runs generic_wall = median_render_seconds(env.options, *generic, ro);
        env.report.add({"pathtrace", name, "Msamples/s", "gpu generic megakernel (wall clock)",
                        samples / generic_wall.median * 1e-6, "Msamples/s", generic_wall.spread});
        if (mega_seconds > 0.0)
            env.report.add({"pathtrace", name, "ratio specialised/generic", "gpu megakernel wall",
                            generic_wall.median / mega_seconds, "×", generic_wall.spread + mega_spread});
        // The first pixel, from a fresh copy of the scene.
        Scene tiny = c.load();
        tiny.film.width = tiny.film.height = 16;
        RenderOptions first;
        first.spp = 1;
        auto first_pixel = [&](Backend backend, PathKernel kernel) {
            first.path_kernel = kernel;
            return median_of_runs(env.options, [&] {
                auto t0 = std::chrono::steady_clock::now();
                PreparedScene prepared(tiny, backend, backend == Backend::gpu ? &env.ctx : nullptr);
                make_integrator("path", prepared)->render(first);
                return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            });
        };
        for (const auto& [kernel, kernel_name] : kernels) {
            const Runs r = first_pixel(Backend::gpu, kernel);
            env.report.add({"pathtrace", name, "ms to first pixel (16x16, 1 spp)",
                            std::string("gpu ") + kernel_name, r.median * 1e3, "ms", r.spread});
        }
        const Runs r = first_pixel(Backend::embree, PathKernel::mega);
        env.report.add({"pathtrace", name, "ms to first pixel (16x16, 1 spp)", "embree",
                        r.median * 1e3, "ms", r.spread});
    }
}

std::string today() {
    std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
    return buf;
}

} // namespace

const std::vector<BenchSection>& bench_sections() {
    static const std::vector<BenchSection> table = {
        {"pathtrace", "path-traced samples per second, GPU (megakernel specialised for the scene "
                      "and generic; wavefront) vs Embree backend, and ms to the first pixel: "
                      "Cornell box, its glass variant, materials showcase, caustic, an SDF demo, "
                      "the bunny in the Cornell box, the bunny, the 1.1 M-triangle bunny",
         bench_pathtrace},
        {"bvh", "BVH build time, SAH cost, nodes and bytes per triangle: ours vs Embree",
         bench_bvh},
        {"traversal", "primary, shadow and diffuse Mrays/s: every GPU layout vs Embree",
         bench_traversal},
        {"ao", "SSAO vs ray-traced AO ms per 1920x1080 frame at equal samples, and their error",
         bench_ao},
        {"radiosity", "form factors/s with visibility GPU vs Embree, solve times, patch counts, "
                      "closed-form accuracy", bench_radiosity},
        {"photon", "photon mapping: photons traced/s, map build Mphotons/s, gather queries/s, "
                   "GPU vs Embree", bench_photon},
        {"sdf", "SDF demo scenes: ms per frame GPU vs Embree, mean sphere-tracing steps per "
                "camera ray",
         bench_sdf},
        {"csg", "CSG demo: ms per frame GPU vs Embree, and against the same trees sphere traced "
                "as SDF objects (time and image difference)",
         bench_csg},
        {"implicit", "an implicit surface traced directly vs polygonised at 32^3 to 256^3: ms "
                     "per frame GPU vs Embree, ms to polygonise, and the polygonised image's "
                     "FLIP against the traced one",
         bench_implicit},
        {"tessellation", "the Bezier teapot and a NURBS torus cut into ~10^6 triangles, and 64 "
                         "metaballs polygonised at 256^3: ms and Mtriangles/s, GPU kernels vs "
                         "the same code in C++, and the teapot demo's adaptive cut",
         bench_tessellation},
    };
    return table;
}

Runs median_render_seconds(const BenchOptions& options, Integrator& integrator,
                           const RenderOptions& render_options) {
    return median_of_runs(options, [&] { return integrator.render(render_options).stats.seconds; });
}

Runs median_kernel_seconds(const BenchOptions& options, Integrator& integrator,
                           const RenderOptions& render_options) {
    return median_of_runs(options, [&] {
        return integrator.render(render_options).stats.device_ms * 1e-3;
    });
}

IntegratorPair::IntegratorPair(vk::Context& ctx, const Scene& scene, const std::string& integrator)
    : gpu_scene(scene, Backend::gpu, &ctx), embree_scene(scene, Backend::embree),
      gpu(make_integrator(integrator, gpu_scene)), embree(make_integrator(integrator, embree_scene)) {}

bool images_agree(BenchEnv& env, const std::string& section, const std::string& label,
                  const Image& gpu, const Image& embree, double max_rel_mse,
                  double max_mean_difference) {
    const ImageDiff d = compare_images(gpu, embree);
    if (!(d.relative_mse <= max_rel_mse)) {
        env.report.fail(section, label + ": the GPU image differs from Embree's (relative MSE " +
                                     std::to_string(d.relative_mse) + ", limit " +
                                     std::to_string(max_rel_mse) + ")");
        return false;
    }
    const glm::dvec3 mg = mean_rgb(gpu), me = mean_rgb(embree);
    for (int c = 0; c < 3; ++c) {
        const double rel = std::abs(mg[c] - me[c]) / std::max(std::abs(me[c]), 1e-12);
        if (!(rel <= max_mean_difference) && std::abs(mg[c] - me[c]) > 1e-9) {
            env.report.fail(section, label + ": channel " + std::to_string(c) +
                                         " mean differs: GPU " + std::to_string(mg[c]) +
                                         ", Embree " + std::to_string(me[c]));
            return false;
        }
    }
    return true;
}

Runs summarize_runs(std::vector<double> v) {
    if (v.empty()) return {};
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    Runs r;
    r.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    r.spread = n < 2 ? BenchRow::kOneRun
               : r.median != 0.0 ? (v.back() - v.front()) / (2.0 * std::abs(r.median))
                                 : 0.0;
    return r;
}

Runs median_of_runs(const BenchOptions& options, const std::function<double()>& f) {
    for (uint32_t i = 0; i < options.warmup; ++i) f();
    std::vector<double> v;
    for (uint32_t i = 0; i < std::max(options.runs, 1u); ++i) v.push_back(f());
    return summarize_runs(std::move(v));
}

void BenchReport::fail(const std::string& section, const std::string& what) {
    failures_.push_back(section + ": " + what);
    std::fprintf(stderr, "bench: VALIDATION FAILED in %s: %s (not reported)\n", section.c_str(),
                 what.c_str());
}

void BenchReport::print_table() const {
    size_t w_scene = 5, w_metric = 6, w_variant = 7;
    for (const auto& r : rows_) {
        w_scene = std::max(w_scene, r.scene.size());
        w_metric = std::max(w_metric, r.metric.size());
        w_variant = std::max(w_variant, r.variant.size());
    }
    std::string last_section;
    for (const auto& r : rows_) {
        if (r.section != last_section) {
            std::printf("\n== %s ==\n%-*s  %-*s  %-*s  %12s\n", r.section.c_str(), int(w_scene),
                        "scene", int(w_metric), "metric", int(w_variant), "variant", "value");
            last_section = r.section;
        }
        std::printf("%-*s  %-*s  %-*s  %12.4g %s\n", int(w_scene), r.scene.c_str(), int(w_metric),
                    r.metric.c_str(), int(w_variant), r.variant.c_str(), r.value, r.unit.c_str());
    }
    std::fflush(stdout);
}

void BenchReport::write_json(const std::string& path, const vk::Context* ctx) const {
    nlohmann::json j;
    j["date"] = today();
    j["commit"] = build_commit();
    if (ctx) {
        j["device"] = ctx->info().name;
        j["device_type"] = ctx->info().type;
        j["driver"] = ctx->info().driver;
    }
    j["rows"] = nlohmann::json::array();
    for (const auto& r : rows_)
        j["rows"].push_back({{"section", r.section},
                             {"scene", r.scene},
                             {"metric", r.metric},
                             {"variant", r.variant},
                             {"value", r.value},
                             {"unit", r.unit},
                             {"spread", r.spread < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(r.spread)}});
    j["failures"] = failures_;
    std::ofstream f(path);
    if (!f) throw InputError("--json '" + path + "': cannot open for writing");
    f << j.dump(2) << "\n";
}

int run_bench(const BenchOptions& options, const std::string& device, bool validate) {
    vk::ContextOptions co;
    co.device = device;
    co.validation = validate;
    vk::Context ctx(co);
    std::fprintf(stderr, "bench: device %s (%s), %u runs after %u warm-up, median reported\n",
                 ctx.info().name.c_str(), ctx.info().driver.c_str(), options.runs, options.warmup);
    BenchReport report;
    BenchEnv env{ctx, options, report};
    bool any = false;
    for (const auto& section : bench_sections()) {
        if (!options.only.empty() && std::string(section.name).find(options.only) == std::string::npos)
            continue;
        any = true;
        std::fprintf(stderr, "bench: %s — %s\n", section.name, section.description);
        section.run(env);
    }
    if (!any) throw InputError("--only '" + options.only + "' matches no bench section");
    report.print_table();
    if (!options.json_path.empty()) report.write_json(options.json_path, &ctx);
    if (ctx.validation_enabled() && !ctx.validation_messages().empty()) {
        for (const auto& m : ctx.validation_messages()) std::fprintf(stderr, "bench: validation: %s\n", m.c_str());
        return 1;
    }
    return report.failures().empty() ? 0 : 1;
}

} // namespace lantern::cli
