#include "bench_photon.h"

#include "experiments/photon_kdtree.h"
#include "cpu/photon_mapper.h"
#include "gpu/photon_mapper.h"
#include "io/compare.h"
#include "scene/loader.h"

#include "shared/data/photon_grid.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cmath>
#include <random>
#include <string>

namespace lantern::cli {

namespace {

// scenes/caustic.json (the binary carries no scene files but the Cornell box): a glass ball
// on a white floor under a small lamp.
const char* kCausticScene = R"({
  "camera": { "position": [0, 2.4, -3.6], "look_at": [0, 0.35, 0.2], "up": [0, 1, 0], "fov": 40 },
  "integrator": { "type": "photon", "max_depth": 16 },
  "background": [0, 0, 0],
  "materials": {
    "floor": { "type": "diffuse", "albedo": [0.8, 0.8, 0.8] },
    "glass": { "type": "glass", "ior": 1.5 },
    "lamp":  { "type": "diffuse", "albedo": [0.8, 0.8, 0.8], "emission": [150, 145, 135] }
  },
  "shapes": [
    { "type": "quad", "material": "floor", "corners": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]] },
    { "type": "sphere", "material": "glass", "center": [0, 0.5, 0], "radius": 0.5 },
    { "type": "quad", "material": "lamp",
      "corners": [[-0.45, 3, 0.35], [-0.15, 3, 0.35], [-0.15, 3, 0.65], [-0.45, 3, 0.65]] }
  ]
})";

// The same photons on both backends: map sizes within this many standard deviations, and
// images (same maps, same gather) within this relative MSE.
constexpr double kMaxCountSigmas = 4.0;
constexpr double kMaxImageRelMse = 1e-3;

struct Rates {
    Runs trace;  // Mphotons traced / s
    Runs build;  // Mphotons stored into the grids / s
    Runs gather; // Mqueries / s
};

template <class Mapper> Rates measure(const BenchOptions& o, Mapper& mapper) {
    std::vector<double> trace, build, gather;
    for (uint32_t i = 0; i < o.warmup + std::max(o.runs, 1u); ++i) {
        PhotonStats s;
        mapper.trace_and_build(i, mapper.initial_radius(), s);
        PhotonStats g;
        RenderOptions ro;
        ro.spp = 1;
        ro.sample_offset = i;
        mapper.render(ro, nullptr, &g);
        if (i < o.warmup) continue;
        trace.push_back(1e-3 * double(s.photons_traced) / s.trace_ms);
        build.push_back(1e-3 * double(s.photons_stored) / s.build_ms);
        gather.push_back(1e-3 * double(g.gather_queries) / g.gather_ms);
    }
    return {summarize_runs(trace), summarize_runs(build), summarize_runs(gather)};
}

// The GPU's photons traced by the photon stages (--kernel wavefront) per second.
Runs measure_stages(const BenchOptions& o, gpu::PhotonMapper& mapper) {
    std::vector<double> trace;
    for (uint32_t i = 0; i < o.warmup + std::max(o.runs, 1u); ++i) {
        PhotonStats s;
        mapper.trace_and_build(i, mapper.initial_radius(), s, true);
        if (i >= o.warmup) trace.push_back(1e-3 * double(s.photons_traced) / s.trace_ms);
    }
    return summarize_runs(trace);
}

// A map's photons in id order (the order the grid keeps them in).
std::vector<shader::GpuPhoton> by_id(std::vector<shader::GpuPhoton> v) {
    auto id = [](const shader::GpuPhoton& p) { return glm::floatBitsToUint(p.position.w); };
    std::sort(v.begin(), v.end(), [&](const auto& a, const auto& b) { return id(a) < id(b); });
    return v;
}

bool same_photons(const std::vector<shader::GpuPhoton>& a, const std::vector<shader::GpuPhoton>& b) {
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(), [](const auto& x, const auto& y) {
               return x.position == y.position && x.direction == y.direction && x.power == y.power;
           });
}

bool validate(BenchEnv& env, const std::string& name, Scene scene) {
    scene.photon.photons = 20000;
    scene.film.width = scene.film.height = 24;
    gpu::PreparedScene g_scene(env.ctx, scene);
    gpu::PhotonMapper g(g_scene);
    cpu::PreparedScene c_scene(scene);
    cpu::PhotonMapper c(c_scene);
    PhotonMaps gs = g.trace(0, true);
    PhotonMaps gm = g.trace(0), cm = c.trace(0);
    if (!same_photons(by_id(gs.global), by_id(gm.global)) ||
        !same_photons(by_id(gs.caustic), by_id(gm.caustic))) {
        env.report.fail("photon", name + ": the photon stages stored other photons than photon_trace");
        return false;
    }
    for (int m = 0; m < 2; ++m) {
        double a = double(m ? gm.caustic.size() : gm.global.size());
        double b = double(m ? cm.caustic.size() : cm.global.size());
        if (std::abs(a - b) > kMaxCountSigmas * std::sqrt(a + b) + 1.0) {
            env.report.fail("photon", name + ": the GPU stored " + std::to_string(size_t(a)) +
                                          " photons in a map where Embree stored " +
                                          std::to_string(size_t(b)));
            return false;
        }
    }
    RenderOptions ro;
    ro.spp = 2;
    ImageDiff d = compare_images(g.render(ro), c.render(ro));
    if (!(d.relative_mse <= kMaxImageRelMse)) {
        env.report.fail("photon", name + ": GPU and Embree images differ by a relative MSE of " +
                                      std::to_string(d.relative_mse));
        return false;
    }
    return true;
}

void bench_scene(BenchEnv& env, const std::string& name, Scene scene) {
    if (!validate(env, name, scene)) return;
    const bool quick = env.options.quick;
    scene.photon.photons = quick ? (1u << 14) : (1u << 19);
    scene.film.width = scene.film.height = quick ? 32 : 256;
    const std::string label = name + " " + std::to_string(scene.photon.photons) + " photons, " +
                              std::to_string(scene.film.width) + "x" +
                              std::to_string(scene.film.height);
    gpu::PreparedScene g_scene(env.ctx, scene);
    gpu::PhotonMapper g(g_scene);
    cpu::PreparedScene c_scene(scene);
    cpu::PhotonMapper c(c_scene);
    const Rates rg = measure(env.options, g), rc = measure(env.options, c);
    const Runs staged = measure_stages(env.options, g);
    auto add = [&](const char* metric, const Runs& gpu_value, const Runs& cpu_value, const char* unit) {
        env.report.add({"photon", label, metric, "gpu", gpu_value.median, unit, gpu_value.spread});
        env.report.add({"photon", label, metric, "embree", cpu_value.median, unit, cpu_value.spread});
        if (cpu_value.median > 0.0)
            env.report.add({"photon", label, metric, "ratio gpu/embree", gpu_value.median / cpu_value.median, "×",
                            gpu_value.spread + cpu_value.spread});
    };
    add("photons traced", rg.trace, rc.trace, "Mphotons/s");
    env.report.add({"photon", label, "photons traced", "gpu stages", staged.median, "Mphotons/s",
                    staged.spread});
    if (rc.trace.median > 0.0)
        env.report.add({"photon", label, "photons traced", "ratio gpu stages/embree",
                        staged.median / rc.trace.median, "×", staged.spread + rc.trace.spread});
    add("map build", rg.build, rc.build, "Mphotons/s");
    add("gather queries", rg.gather, rc.gather, "Mqueries/s");
}

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The choice of structure: the hashed grid against a balanced kd-tree, built and queried
// (photons within the gather radius of points near the photons) on one CPU thread over the
// same global map, after checking that both find the same photons.
void bench_structures(BenchEnv& env, const std::string& name, Scene scene) {
    const bool quick = env.options.quick;
    scene.photon.photons = quick ? (1u << 14) : (1u << 19);
    cpu::PreparedScene mapper_scene(scene);
    cpu::PhotonMapper mapper(mapper_scene);
    const PhotonMaps maps = mapper.trace(0);
    const std::vector<shader::GpuPhoton>& photons = maps.global;
    if (photons.empty()) return;
    const float r = mapper.initial_radius();
    std::mt19937 rng(1);
    std::uniform_int_distribution<size_t> pick(0, photons.size() - 1);
    std::uniform_real_distribution<float> jitter(-r, r);
    std::vector<glm::vec3> queries(quick ? 2000 : 100000);
    for (auto& q : queries)
        q = glm::vec3(photons[pick(rng)].position) +
            glm::vec3(jitter(rng), jitter(rng), jitter(rng));
    const float r2 = r * r;
    auto grid_query = [&](const cpu::PhotonGrid& g) {
        uint64_t found = 0;
        for (const glm::vec3& q : queries) {
            shader::PhotonBuckets b = shader::photon_lookup_buckets(q, g.cell_size, g.table_size);
            for (uint32_t k = 0; k < b.count; ++k)
                for (uint32_t j = g.cells[b.entry[k]]; j < g.cells[b.entry[k] + 1]; ++j) {
                    glm::vec3 d = glm::vec3(photons[g.index[j]].position) - q;
                    found += glm::dot(d, d) < r2;
                }
        }
        return found;
    };
    auto kd_query = [&](const cpu::PhotonKdTree& t) {
        uint64_t found = 0;
        for (const glm::vec3& q : queries)
            t.within(q, r, [&](uint32_t) { ++found; });
        return found;
    };
    const uint64_t found_grid = grid_query(cpu::build_photon_grid(photons, 2.0f * r));
    const uint64_t found_kd = kd_query(cpu::PhotonKdTree(photons));
    if (found_grid != found_kd) {
        env.report.fail("photon", name + ": the grid found " + std::to_string(found_grid) +
                                      " photons within the radius, the kd-tree " +
                                      std::to_string(found_kd));
        return;
    }
    std::vector<double> grid_build, kd_build, grid_q, kd_q;
    for (uint32_t i = 0; i < env.options.warmup + std::max(env.options.runs, 1u); ++i) {
        auto t0 = std::chrono::steady_clock::now();
        cpu::PhotonGrid g = cpu::build_photon_grid(photons, 2.0f * r);
        const double gb = ms_since(t0);
        t0 = std::chrono::steady_clock::now();
        cpu::PhotonKdTree t(photons);
        const double kb = ms_since(t0);
        t0 = std::chrono::steady_clock::now();
        const bool same = grid_query(g) == found_grid;
        const double gq = ms_since(t0);
        t0 = std::chrono::steady_clock::now();
        const bool same_kd = kd_query(t) == found_kd;
        const double kq = ms_since(t0);
        if (!same || !same_kd) {
            env.report.fail("photon", name + ": a structure's query changed between runs");
            return;
        }
        if (i < env.options.warmup) continue;
        grid_build.push_back(1e-3 * double(photons.size()) / gb);
        kd_build.push_back(1e-3 * double(photons.size()) / kb);
        grid_q.push_back(1e-3 * double(queries.size()) / gq);
        kd_q.push_back(1e-3 * double(queries.size()) / kq);
    }
    const std::string label =
        name + " " + std::to_string(photons.size()) + " global photons, 1 CPU thread";
    auto add = [&](const char* metric, const char* variant, std::vector<double> values, const char* unit) {
        const Runs r = summarize_runs(std::move(values));
        env.report.add({"photon", label, metric, variant, r.median, unit, r.spread});
    };
    add("structure build", "hashed grid", grid_build, "Mphotons/s");
    add("structure build", "kd-tree", kd_build, "Mphotons/s");
    add("radius query", "hashed grid", grid_q, "Mqueries/s");
    add("radius query", "kd-tree", kd_q, "Mqueries/s");
    env.report.add({"photon", label, "photons per query", "both",
                    double(found_grid) / double(queries.size()), ""});
}

} // namespace

void bench_photon(BenchEnv& env) {
    bench_scene(env, "cornell-box", builtin_cornell_box());
    bench_scene(env, "caustic", load_scene_json(kCausticScene, "caustic (bench)", ""));
    for (const std::string& path : env.options.scenes)
        bench_scene(env, std::filesystem::path(path).filename().string(), load_scene_file(path));
    bench_structures(env, "cornell-box", builtin_cornell_box());
}

} // namespace lantern::cli
