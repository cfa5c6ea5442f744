#include "bench_photon.h"

#include "cpu/photon_mapper.h"
#include "gpu/photon_mapper.h"
#include "io/compare.h"
#include "scene/loader.h"

#include <algorithm>
#include <cmath>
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

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Rates {
    double trace = 0.0;  // Mphotons traced / s
    double build = 0.0;  // Mphotons stored into the grids / s
    double gather = 0.0; // Mqueries / s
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
    return {median(trace), median(build), median(gather)};
}

bool validate(BenchEnv& env, const std::string& name, Scene scene) {
    scene.photon.photons = 20000;
    scene.film.width = scene.film.height = 24;
    gpu::PhotonMapper g(env.ctx, scene);
    cpu::PhotonMapper c(scene);
    PhotonMaps gm = g.trace(0), cm = c.trace(0);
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
    gpu::PhotonMapper g(env.ctx, scene);
    cpu::PhotonMapper c(scene);
    const Rates rg = measure(env.options, g), rc = measure(env.options, c);
    auto add = [&](const char* metric, double gpu_value, double cpu_value, const char* unit) {
        env.report.add({"photon", label, metric, "gpu", gpu_value, unit});
        env.report.add({"photon", label, metric, "embree", cpu_value, unit});
        if (cpu_value > 0.0) env.report.add({"photon", label, metric, "ratio gpu/embree",
                                             gpu_value / cpu_value, "×"});
    };
    add("photons traced", rg.trace, rc.trace, "Mphotons/s");
    add("map build", rg.build, rc.build, "Mphotons/s");
    add("gather queries", rg.gather, rc.gather, "Mqueries/s");
}

} // namespace

void bench_photon(BenchEnv& env) {
    bench_scene(env, "cornell-box", builtin_cornell_box());
    bench_scene(env, "caustic", load_scene_json(kCausticScene, "caustic (bench)", ""));
}

} // namespace lantern::cli
