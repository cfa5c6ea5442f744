#include "bench_sdf.h"

#include "io/compare.h"
#include "scene/loader.h"

#include <vector>

namespace lantern::cli {

namespace {

// Mean of the 'steps' layer over every pixel, or (marching_only) over the pixels whose
// camera ray marched at all.
double mean_steps(const std::vector<ImageLayer>& layers, bool marching_only) {
    for (const ImageLayer& l : layers) {
        if (l.channels.size() != 1 || l.channels[0] != "steps" || l.data.empty()) continue;
        double sum = 0.0;
        size_t n = 0;
        for (float v : l.data) {
            if (marching_only && !(v > 0.0f)) continue;
            sum += v;
            ++n;
        }
        return n ? sum / double(n) : 0.0;
    }
    return 0.0;
}

} // namespace

void bench_sdf(BenchEnv& env) {
    // --quick (the ctest smoke run) validates one scene; tests/gpu/sdf_test.cpp checks all.
    std::vector<const char*> names = {"csg", "smooth-blend", "twisted-box", "cube-grid",
                                      "soft-shadows"};
    if (env.options.quick) names.resize(1);
    for (const char* name : names) {
        Scene scene = load_scene_file(std::string(LANTERN_SCENES_DIR) + "/sdf/" + name + ".json");
        uint32_t size = env.options.quick ? 32 : 128;
        scene.film.width = scene.film.height = size;
        RenderOptions ro;
        ro.spp = env.options.quick ? 1 : scene.film.spp;
        const std::string label = std::string(name) + " " + std::to_string(size) + "x" +
                                  std::to_string(size) + " " + std::to_string(ro.spp) + " spp " +
                                  scene.integrator;
        IntegratorPair pair(env.ctx, scene, scene.integrator); // compiles the scene's kernel
        const RenderOutput gpu_out = pair.gpu->render(ro), cpu_out = pair.embree->render(ro);
        const std::vector<ImageLayer>& gpu_layers = gpu_out.layers;
        const std::vector<ImageLayer>& cpu_layers = cpu_out.layers;
        if (!images_agree(env, "sdf", label, gpu_out.beauty, cpu_out.beauty, 1e-3, 1e-2)) continue;
        const Runs gpu_s = median_render_seconds(env.options, *pair.gpu, ro);
        const Runs cpu_s = median_render_seconds(env.options, *pair.embree, ro);
        env.report.add({"sdf", label, "ms/frame", "gpu (wall clock)", gpu_s.median * 1e3, "ms", gpu_s.spread});
        env.report.add({"sdf", label, "ms/frame", "embree (wall clock, all threads)", cpu_s.median * 1e3, "ms",
                        cpu_s.spread});
        env.report.add(
            {"sdf", label, "steps/camera ray", "gpu", mean_steps(gpu_layers, false), "steps"});
        env.report.add(
            {"sdf", label, "steps/camera ray", "embree", mean_steps(cpu_layers, false), "steps"});
        env.report.add(
            {"sdf", label, "steps/marching ray", "gpu", mean_steps(gpu_layers, true), "steps"});
        env.report.add(
            {"sdf", label, "steps/marching ray", "embree", mean_steps(cpu_layers, true), "steps"});
    }
}

} // namespace lantern::cli
