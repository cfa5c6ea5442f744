#include "bench_implicit.h"

#include "io/flip.h"
#include "scene/loader.h"

#include <chrono>
#include <stdexcept>
#include <string>

namespace lantern::cli {

void bench_implicit(BenchEnv& env) {
    const std::string path = std::string(LANTERN_SCENES_DIR) + "/geometry/metaballs-traced.json";
    Scene base = load_scene_file(path);
    ImplicitSurface shape;
    bool found = false;
    for (const ImplicitSurface& s : base.implicit_surfaces)
        if (s.traced) {
            shape = s;
            found = true;
        }
    if (!found) throw std::runtime_error("bench implicit: " + path + " has no traced shape");
    base.film.width = env.options.quick ? 40 : 160;
    base.film.height = base.film.width / 2;
    RenderOptions ro;
    ro.spp = env.options.quick ? 1 : 16;
    const std::string size = std::to_string(base.film.width) + "x" +
                             std::to_string(base.film.height) + " " + std::to_string(ro.spp) +
                             " spp " + base.integrator;
    auto with = [&](bool traced, uint32_t resolution) {
        Scene s = base;
        ImplicitSurface one = shape;
        one.traced = traced;
        if (!traced) one.resolution = resolution;
        s.implicit_surfaces = {one};
        return s;
    };
    Image traced_image;
    std::vector<uint32_t> resolutions = {0u};
    for (uint32_t r : env.options.quick ? std::vector<uint32_t>{32u}
                                        : std::vector<uint32_t>{32u, 64u, 128u, 256u})
        resolutions.push_back(r);
    for (uint32_t resolution : resolutions) {
        const bool traced = resolution == 0;
        Scene scene = with(traced, resolution);
        const std::string label = "metaballs " +
                                  (traced ? std::string("traced")
                                          : "polygonised " + std::to_string(resolution) + "^3") +
                                  " " + size;
        if (!traced) {
            // The polygonisation alone, on each backend (PreparedScene does it again, untimed).
            for (Backend backend : {Backend::gpu, Backend::embree}) {
                std::vector<double> ms;
                for (uint32_t run = 0; run < env.options.warmup + env.options.runs; ++run) {
                    Scene copy = scene;
                    const TessellationReport t =
                        tessellate_scene(copy, backend, backend == Backend::gpu ? &env.ctx : nullptr);
                    if (run >= env.options.warmup) ms.push_back(t.milliseconds);
                    if (run == 0)
                        env.report.add({"implicit", label, "triangles", backend_name(backend),
                                        double(t.triangles), ""});
                }
                const Runs r = summarize_runs(ms);
                env.report.add({"implicit", label, "ms to polygonise",
                                backend == Backend::gpu ? "gpu kernels" : "c++ (embree backend)",
                                r.median, "ms", r.spread});
            }
        }
        IntegratorPair pair(env.ctx, scene, scene.integrator);
        const Image gpu = pair.gpu->render(ro).beauty, cpu = pair.embree->render(ro).beauty;
        // A traced surface's paths part on the root's last bits (tests/gpu/implicit_test.cpp).
        if (!images_agree(env, "implicit", label, gpu, cpu, traced ? 1e-4 : 1e-6,
                          traced ? 1e-3 : 1e-4))
            continue;
        const Runs gpu_s = median_render_seconds(env.options, *pair.gpu, ro);
        const Runs cpu_s = median_render_seconds(env.options, *pair.embree, ro);
        env.report.add({"implicit", label, "ms/frame", "gpu (wall clock)", gpu_s.median * 1e3,
                        "ms", gpu_s.spread});
        env.report.add({"implicit", label, "ms/frame", "embree (wall clock, all threads)",
                        cpu_s.median * 1e3, "ms", cpu_s.spread});
        if (traced)
            traced_image = cpu;
        else if (!traced_image.rgb.empty())
            env.report.add({"implicit", label, "FLIP vs the traced image", "embree",
                            flip_error(cpu, traced_image).mean, ""});
    }
}

} // namespace lantern::cli
