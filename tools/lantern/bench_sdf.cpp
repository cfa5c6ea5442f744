#include "bench_sdf.h"

#include "cpu/path_tracer.h"
#include "gpu/path_tracer.h"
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
        gpu::PathTracer gpu_tracer(env.ctx, scene); // compiles the scene's kernel (cached)
        cpu::PathTracer cpu_tracer(scene);
        std::vector<ImageLayer> gpu_layers, cpu_layers;
        Image gpu_image = gpu_tracer.render(ro, nullptr, &gpu_layers);
        Image cpu_image = cpu_tracer.render(ro, nullptr, &cpu_layers);
        ImageDiff d = compare_images(gpu_image, cpu_image);
        if (!(d.relative_mse <= 1e-3)) {
            env.report.fail("sdf", label + ": GPU image differs from Embree's (relative MSE " +
                                       std::to_string(d.relative_mse) + ")");
            continue;
        }
        double gpu_s = median_render_seconds(env.options, gpu_tracer, ro);
        double cpu_s = median_render_seconds(env.options, cpu_tracer, ro);
        env.report.add({"sdf", label, "ms/frame", "gpu (wall)", gpu_s * 1e3, "ms"});
        env.report.add({"sdf", label, "ms/frame", "embree", cpu_s * 1e3, "ms"});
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
