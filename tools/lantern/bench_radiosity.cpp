#include "bench_radiosity.h"
#include "bench.h"

#include "cpu/radiosity.h"
#include "gpu/radiosity.h"
#include "io/compare.h"
#include "radiosity/analytic.h"
#include "radiosity/hemicube.h"
#include "scene/loader.h"
#include "shared/math/form_factor.h"

#include <chrono>
#include <numeric>

namespace lantern::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Both backends compute the same estimator from the same sample points: beyond traversal
// disagreements on grazing rays, their matrices are equal.
constexpr double kMaxRelativeL1 = 1e-3;

double relative_l1(const std::vector<float>& a, const std::vector<float>& b) {
    double diff = 0.0, total = 0.0;
    for (size_t k = 0; k < a.size(); ++k) {
        diff += std::abs(double(a[k]) - b[k]);
        total += std::abs(double(b[k]));
    }
    return total > 0.0 ? diff / total : 0.0;
}

std::vector<uint32_t> first_ids(uint32_t count) {
    std::vector<uint32_t> ids(count);
    std::iota(ids.begin(), ids.end(), 0u);
    return ids;
}

struct Backends {
    gpu::PreparedScene gpu_scene;
    cpu::PreparedScene cpu_scene;
    radiosity::PatchMesh mesh;
    std::unique_ptr<gpu::RadiosityFormFactors> gpu;
    std::unique_ptr<cpu::RadiosityFormFactors> cpu;

    Backends(vk::Context& ctx, const Scene& scene) : gpu_scene(ctx, scene), cpu_scene(scene) {
        mesh = radiosity::build_patch_mesh(scene, cpu_scene.flat(), scene.radiosity);
        gpu = std::make_unique<gpu::RadiosityFormFactors>(ctx, gpu_scene.buffers(),
                                                          scene.radiosity, scene.film.seed);
        cpu = std::make_unique<cpu::RadiosityFormFactors>(cpu_scene.embree(), cpu_scene.flat(),
                                                          scene.radiosity, scene.film.seed);
        gpu->set_mesh(mesh);
        cpu->set_mesh(mesh);
    }
    uint32_t n() const { return uint32_t(mesh.elements.size()); }
};

// Form factors per second for `rows` rows of the matrix, both backends; false (and a
// failure in the report) when they disagree.
bool time_rows(BenchEnv& env, const Scene& scene, const std::string& label, uint32_t rows,
               const std::string& variant) {
    Backends b(env.ctx, scene);
    const uint32_t n = b.n();
    rows = std::min(rows, n);
    std::vector<uint32_t> ids = first_ids(rows);
    std::vector<float> g, c;
    b.gpu->rows(ids, g);
    b.cpu->rows(ids, c);
    double error = relative_l1(g, c);
    if (!(error <= kMaxRelativeL1)) {
        env.report.fail("radiosity", label + " " + variant +
                                         ": GPU form factors differ from "
                                         "Embree's by a relative L1 of " +
                                         std::to_string(error));
        return false;
    }
    const double pairs = double(rows) * n;
    const Runs gpu_wall = median_of_runs(env.options, [&] {
        auto t0 = Clock::now();
        b.gpu->rows(ids, g);
        return seconds_since(t0);
    });
    const Runs gpu_kernel = median_of_runs(env.options, [&] {
        double before = b.gpu->device_ms();
        b.gpu->rows(ids, g);
        return (b.gpu->device_ms() - before) * 1e-3;
    });
    const Runs cpu_wall = median_of_runs(env.options, [&] {
        auto t0 = Clock::now();
        b.cpu->rows(ids, c);
        return seconds_since(t0);
    });
    const std::string name = label + ", " + std::to_string(n) + " patches";
    const std::string metric = variant + " Mff/s";
    env.report.add({"radiosity", name, metric, "gpu (wall)", pairs / gpu_wall.median * 1e-6, "M/s", gpu_wall.spread});
    if (gpu_kernel.median > 0.0)
        env.report.add({"radiosity", name, metric, "gpu (kernel)", pairs / gpu_kernel.median * 1e-6, "M/s",
                        gpu_kernel.spread});
    env.report.add({"radiosity", name, metric, "embree", pairs / cpu_wall.median * 1e-6, "M/s", cpu_wall.spread});
    env.report.add({"radiosity", name, variant + " ratio", "gpu (wall) / embree", cpu_wall.median / gpu_wall.median,
                    "×", cpu_wall.spread + gpu_wall.spread});
    return true;
}

void bench_solvers(BenchEnv& env, Scene scene, const std::string& label) {
    Backends b(env.ctx, scene);
    const uint32_t n = b.n();
    radiosity::SparseRows f = radiosity::gather_rows(
        n, b.gpu->preferred_batch(),
        [&](const std::vector<uint32_t>& ids, std::vector<float>& out) { b.gpu->rows(ids, out); });
    const std::string name = label + ", " + std::to_string(n) + " patches";
    env.report.add({"radiosity", name, "patches", "uniform", double(n), ""});
    env.report.add({"radiosity", name, "stored form factors", "sparse rows", double(f.nonzeros()),
                    "of " + std::to_string(uint64_t(n) * n)});
    for (bool gs : {false, true}) {
        radiosity::SolveStats s;
        const Runs t = median_of_runs(env.options, [&] {
            radiosity::solve_iterative(b.mesh.elements, f, gs, scene.radiosity, scene.background,
                                       {}, s);
            return s.seconds;
        });
        const char* solver = gs ? "gauss-seidel" : "jacobi";
        env.report.add({"radiosity", name, "solve ms (matrix given)", solver, t.median * 1e3, "ms", t.spread});
        env.report.add({"radiosity", name, "sweeps", solver, double(s.iterations), ""});
    }
    // Progressive refinement computes the shooters' form factors as it goes.
    for (bool on_gpu : {true, false}) {
        if (env.options.quick && !on_gpu) continue;
        radiosity::SolveStats s;
        radiosity::RowFn columns = [&](const std::vector<uint32_t>& ids, std::vector<float>& out) {
            if (on_gpu)
                b.gpu->columns(ids, out);
            else
                b.cpu->columns(ids, out);
        };
        auto t0 = Clock::now();
        radiosity::solve_progressive(b.mesh.elements, columns, scene.radiosity, s);
        double t = seconds_since(t0);
        const char* variant = on_gpu ? "progressive, gpu form factors" : "progressive, embree";
        env.report.add({"radiosity", name, "solve s (with form factors)", variant, t, "s", BenchRow::kOneRun});
        env.report.add({"radiosity", name, "shots", variant, double(s.shots), ""});
    }
}

// The whole integrator as `lantern render` runs it: mesh, form factors, solve, adaptive; the
// two backends' solutions are checked to render alike before their times are reported.
void bench_adaptive(BenchEnv& env, const Scene& scene, const std::string& label) {
    gpu::PreparedScene gpu_scene(env.ctx, scene);
    cpu::PreparedScene cpu_scene(scene);
    gpu::Radiosity gpu_radiosity(gpu_scene);
    cpu::Radiosity cpu_radiosity(cpu_scene);
    radiosity::RadiosityStats stats[2];
    double seconds[2];
    for (int k = 0; k < 2; ++k) {
        auto t0 = Clock::now();
        stats[k] = k == 0 ? gpu_radiosity.solve().stats : cpu_radiosity.solve().stats;
        seconds[k] = seconds_since(t0);
    }
    RenderOptions o;
    o.spp = 1;
    // Adaptive subdivision follows the solution, so a few patches may split differently.
    if (!images_agree(env, "radiosity", label + " (adaptive)", gpu_radiosity.render(o),
                      cpu_radiosity.render(o), 1e-3, 1e-2))
        return;
    for (int k = 0; k < 2; ++k) {
        const radiosity::RadiosityStats& st = stats[k];
        const char* variant = k == 0 ? "gpu (wall clock)" : "embree (wall clock, all threads)";
        env.report.add({"radiosity", label, "patches before adaptive", variant,
                        double(st.initial_elements), ""});
        env.report.add(
            {"radiosity", label, "patches after adaptive", variant, double(st.elements), ""});
        env.report.add({"radiosity", label, "form-factor s", variant, st.form_factor_seconds, "s", BenchRow::kOneRun});
        env.report.add({"radiosity", label, "solve s", variant, st.solve_seconds, "s", BenchRow::kOneRun});
        env.report.add({"radiosity", label, "total s", variant, seconds[k], "s", BenchRow::kOneRun});
    }
}

// The accuracy table: closed forms per method (GPU form factors, validated above).
void bench_accuracy(BenchEnv& env) {
    // (--quick: the contour estimator only.)
    const std::pair<FormFactorMethod, const char*> methods[] = {
        {FormFactorMethod::contour, "contour"},
        {FormFactorMethod::monte_carlo, "monte carlo"},
        {FormFactorMethod::hemicube, "hemicube"}};
    for (const radiosity::AnalyticCase& c : radiosity::analytic_cases()) {
        for (const auto& [method, name] : methods) {
            if (env.options.quick && method != FormFactorMethod::contour) continue;
            Scene s = c.scene;
            s.radiosity.patch_size = c.patch_size;
            s.radiosity.form_factors = method;
            s.radiosity.samples = method == FormFactorMethod::monte_carlo ? 64 : 16;
            Backends b(env.ctx, s);
            std::vector<float> f;
            b.gpu->rows(first_ids(b.n()), f);
            double value = radiosity::mesh_form_factor(s, b.mesh, f, 0, 1);
            env.report.add({"radiosity",
                            c.name + " (F = " + std::to_string(c.expected).substr(0, 8) + ")",
                            "relative error %", std::string(name) + ", gpu",
                            100.0 * (value - c.expected) / c.expected, "%"});
        }
    }
}

void bench_against_path_tracer(BenchEnv& env, Scene scene) {
    scene.film.width = scene.film.height = 64;
    scene.max_depth = 64;
    RenderOptions o;
    o.spp = 4;
    gpu::PreparedScene r_scene(env.ctx, scene);
    gpu::Radiosity r(r_scene);
    glm::dvec3 mr = mean_rgb(r.render(o));
    o.spp = 256;
    PreparedScene path_scene(scene, Backend::embree);
    glm::dvec3 mp = mean_rgb(make_integrator("path", path_scene)->render(o).beauty);
    const std::string name =
        "cornell-box 64x64, " + std::to_string(r.solve().stats.elements) + " patches";
    const char* channel[] = {"R", "G", "B"};
    for (int k = 0; k < 3; ++k)
        env.report.add({"radiosity", name, "image mean vs path tracer %", channel[k],
                        100.0 * (mr[k] - mp[k]) / mp[k], "%"});
}

} // namespace

void bench_radiosity(BenchEnv& env) {
    const bool quick = env.options.quick;
    Scene scene = builtin_cornell_box();
    scene.radiosity.adaptive = false;
    scene.radiosity.patch_size = quick ? 240.0f : 0.0f; // 252 or 1008 patches
    scene.radiosity.samples = quick ? 4 : 16;
    const std::string label =
        "cornell-box, " + std::to_string(scene.radiosity.samples) + " samples";
    if (!time_rows(env, scene, label, quick ? 32 : 1u << 30, "contour")) return;
    Scene hemicube = scene;
    hemicube.radiosity.form_factors = FormFactorMethod::hemicube;
    hemicube.radiosity.hemicube_resolution = quick ? 16 : 64;
    if (!time_rows(env, hemicube,
                   "cornell-box, hemicube " +
                       std::to_string(hemicube.radiosity.hemicube_resolution),
                   quick ? 8 : 256, "hemicube"))
        return;
    Scene solvers = scene;
    if (quick) solvers.radiosity.tolerance = 1e-2f;
    bench_solvers(env, solvers, label);
    Scene adaptive = builtin_cornell_box();
    if (quick) {
        adaptive.radiosity.patch_size = 240.0f;
        adaptive.radiosity.samples = 4;
    }
    bench_adaptive(env, adaptive,
                   quick ? "cornell-box, patch 240, adaptive" : "cornell-box, defaults");
    bench_accuracy(env);
    if (!quick) bench_against_path_tracer(env, builtin_cornell_box());
}

} // namespace lantern::cli
