#include "bench.h"
#include "bench_ao.h"
#include "bench_csg.h"
#include "bench_implicit.h"
#include "bench_tessellation.h"
#include "bench_photon.h"
#include "bench_radiosity.h"
#include "bench_sdf.h"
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
#include <fstream>
#include <map>

namespace lantern::cli {

namespace {

// Path-traced samples per second, GPU vs the Embree backend, after checking that the two
// render the same image: the Cornell box (--quick: it alone, small), its glass variant, the
// materials showcase and the caustic scene. The GPU is timed twice: with its kernel
// specialised for the scene (what `lantern render` runs) and with the generic kernel
// (LANTERN_GENERIC_KERNELS), so that what specialising gains stays measured.
void bench_pathtrace(BenchEnv& env) {
    struct Case {
        const char* name;
        const char* file; // under scenes/, "" for the built-in Cornell box
        double max_rel_mse; // GPU against Embree, just above what they achieve
    };
    std::vector<Case> cases = {{"cornell-box", "", 1e-6},
                               {"cornell-box-glass", "cornell-box-glass.json", 1e-4},
                               // (1.5e-4: a few paths through its rough glass part ways)
                               {"materials-showcase", "materials-showcase.json", 2e-4},
                               {"caustic", "caustic.json", 1e-4}};
    if (env.options.quick) cases.resize(1);
    for (const Case& c : cases) {
        Scene scene = *c.file ? load_scene_file(std::string(LANTERN_SCENES_DIR) + "/" + c.file)
                              : builtin_cornell_box();
        const uint32_t size = env.options.quick ? 32 : c.file[0] ? 128 : 256;
        scene.film.width = scene.film.height = size;
        RenderOptions ro;
        ro.spp = env.options.quick ? 2 : 16;
        const double samples = double(size) * size * ro.spp;
        const std::string name = std::string(c.name) + " " + std::to_string(size) + "x" + std::to_string(size) +
                                 " " + std::to_string(ro.spp) + " spp";
        IntegratorPair pair(env.ctx, scene, "path");
        const Image gpu_image = pair.gpu->render(ro).beauty, embree_image = pair.embree->render(ro).beauty;
        env.report.add({"pathtrace", name, "relative MSE", "gpu vs embree",
                        compare_images(gpu_image, embree_image).relative_mse, ""});
        if (!images_agree(env, "pathtrace", name, gpu_image, embree_image, c.max_rel_mse)) continue;
        const Runs gpu_wall = median_render_seconds(env.options, *pair.gpu, ro);
        const Runs gpu_kernel = median_kernel_seconds(env.options, *pair.gpu, ro);
        const Runs cpu_wall = median_render_seconds(env.options, *pair.embree, ro);
        env.report.add({"pathtrace", name, "Msamples/s", "gpu (wall clock, with transfers)",
                        samples / gpu_wall.median * 1e-6, "Msamples/s", gpu_wall.spread});
        if (gpu_kernel.median > 0.0)
            env.report.add({"pathtrace", name, "Msamples/s", "gpu (kernel timestamps)",
                            samples / gpu_kernel.median * 1e-6, "Msamples/s", gpu_kernel.spread});
        env.report.add({"pathtrace", name, "Msamples/s", "embree (wall clock, all threads)",
                        samples / cpu_wall.median * 1e-6, "Msamples/s", cpu_wall.spread});
        env.report.add({"pathtrace", name, "ratio gpu/embree", "gpu wall / embree wall",
                        cpu_wall.median / gpu_wall.median, "×", cpu_wall.spread + gpu_wall.spread});
        if (env.options.quick) continue;
        gpu::set_generic_kernels(true);
        auto generic = make_integrator("path", pair.gpu_scene);
        gpu::set_generic_kernels(false);
        const Runs generic_wall = median_render_seconds(env.options, *generic, ro);
        env.report.add({"pathtrace", name, "Msamples/s", "gpu generic kernel (wall clock)",
                        samples / generic_wall.median * 1e-6, "Msamples/s", generic_wall.spread});
        env.report.add({"pathtrace", name, "ratio specialised/generic", "gpu wall",
                        generic_wall.median / gpu_wall.median, "×", generic_wall.spread + gpu_wall.spread});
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
        {"pathtrace", "path-traced samples per second, GPU (kernel specialised for the scene, and "
                      "generic) vs Embree backend: Cornell box, its glass variant, materials "
                      "showcase, caustic",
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
