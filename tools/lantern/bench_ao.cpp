#include "bench_ao.h"

#include "bench_scenes.h"

#include "cpu/ao.h"
#include "cpu/prepared_scene.h"
#include "gpu/ao.h"
#include "gpu/prepared_scene.h"
#include "scene/loader.h"

#include <cstdio>
#include <filesystem>
#include <string>

namespace lantern::cli {

namespace {

// GPU and Embree run the same AO code on the same random numbers: beyond traversal
// disagreements on grazing rays, their images are equal.
constexpr double kMaxGpuEmbreeMae = 0.01;

void bench_scene(BenchEnv& env, const std::string& name, Scene scene) {
    const bool quick = env.options.quick;
    const uint32_t samples = quick ? 8 : 16;
    scene.ao.samples = samples;

    // Validation at a small size first: GPU ray-traced AO against the Embree reference.
    {
        Scene small = scene;
        small.film.width = quick ? 48 : 160;
        small.film.height = quick ? 27 : 90;
        RenderOptions ro;
        ro.spp = 2;
        gpu::PreparedScene gpu_scene(env.ctx, small);
        cpu::PreparedScene cpu_scene(small);
        gpu::AmbientOcclusion gpu_ao(gpu_scene);
        cpu::AmbientOcclusion cpu_ao(cpu_scene);
        double mae = ao_mean_abs_error(gpu_ao.rtao(ro), cpu_ao.rtao(ro));
        if (!(mae <= kMaxGpuEmbreeMae)) {
            env.report.fail("ao", name + ": GPU ray-traced AO differs from Embree's by a mean " +
                                      std::to_string(mae) + " (limit " +
                                      std::to_string(kMaxGpuEmbreeMae) + ")");
            return;
        }
        double ssao_mae = ao_mean_abs_error(gpu_ao.ssao(), cpu_ao.ssao());
        if (!(ssao_mae <= kMaxGpuEmbreeMae)) {
            env.report.fail("ao", name + ": GPU SSAO differs from Embree's by a mean " +
                                      std::to_string(ssao_mae) + " (limit " +
                                      std::to_string(kMaxGpuEmbreeMae) + ")");
            return;
        }
        // The error of SSAO against converged ray-traced AO (256 rays per pixel).
        RenderOptions ref;
        ref.spp = 16;
        double ssao_error = ao_mean_abs_error(gpu_ao.ssao(), gpu_ao.rtao(ref));
        env.report.add({"ao", name + " " + std::to_string(small.film.width) + "x" +
                                  std::to_string(small.film.height),
                        "mean |ssao - rtao|", "vs rtao 256 rays/px", ssao_error, ""});
    }

    scene.film.width = quick ? 192 : 1920;
    scene.film.height = quick ? 108 : 1080;
    const std::string label = name + " " + std::to_string(scene.film.width) + "x" +
                              std::to_string(scene.film.height) + " " + std::to_string(samples) +
                              " samples";
    gpu::PreparedScene gpu_scene(env.ctx, scene);
    cpu::PreparedScene cpu_scene(scene);
    gpu::AmbientOcclusion ao(gpu_scene);
    cpu::AmbientOcclusion cpu_ao(cpu_scene);
    cpu_ao.gbuffer(); // built once, outside the timing, as the GPU's is for its SSAO
    const Runs cpu_ssao_ms = median_of_runs(env.options, [&] {
        RenderStats s;
        cpu_ao.ssao(&s);
        return s.seconds * 1e3;
    });
    const Runs gbuffer_ms = median_of_runs(env.options, [&] {
        ao.invalidate_gbuffer();
        ao.gbuffer();
        return ao.gbuffer_ms();
    });
    AoFrame ssao, rtao;
    const Runs ssao_ms = median_of_runs(env.options, [&] {
        RenderStats s;
        ssao = ao.ssao(&s);
        return s.device_ms;
    });
    RenderOptions ro;
    ro.spp = 1; // one sample of `samples` rays: as many rays as SSAO has kernel points
    ro.dispatch_budget = uint64_t(samples) * scene.film.width * scene.film.height; // one pass
    const Runs rtao_ms = median_of_runs(env.options, [&] {
        RenderStats s;
        rtao = ao.rtao(ro, &s);
        return s.device_ms;
    });
    env.report.add({"ao", label, "ms/frame", "gpu gbuffer (kernel timestamps)", gbuffer_ms.median, "ms",
                    gbuffer_ms.spread});
    env.report.add({"ao", label, "ms/frame", "gpu ssao, kernel + blur (kernel timestamps)", ssao_ms.median,
                    "ms", ssao_ms.spread});
    env.report.add({"ao", label, "ms/frame", "embree ssao, kernel + blur (wall clock, all threads)",
                    cpu_ssao_ms.median, "ms", cpu_ssao_ms.spread});
    if (ssao_ms.median > 0.0)
        env.report.add({"ao", label, "ratio gpu/embree", "ssao time", cpu_ssao_ms.median / ssao_ms.median, "×",
                        cpu_ssao_ms.spread + ssao_ms.spread});
    env.report.add({"ao", label, "ms/frame", "gpu rtao, same rays/px (kernel timestamps)", rtao_ms.median,
                    "ms", rtao_ms.spread});
    if (rtao_ms.median > 0.0)
        env.report.add({"ao", label, "ratio ssao/rtao", "time", ssao_ms.median / rtao_ms.median, "×",
                        ssao_ms.spread + rtao_ms.spread});
    env.report.add({"ao", label, "mean |ssao - rtao|", "vs rtao same rays/px",
                    ao_mean_abs_error(ssao, rtao), ""});
}

} // namespace

void bench_ao(BenchEnv& env) {
    bench_scene(env, "cornell-box", builtin_cornell_box());
    if (env.options.quick) return;
    std::string bunny = bench_data_dir(env.options) + "/meshes/bunny.glb";
    if (std::filesystem::exists(bunny))
        bench_scene(env, "bunny", load_model_scene(bunny));
    else
        std::fprintf(stderr, "bench: ao: %s is absent; bunny skipped\n", bunny.c_str());
}

} // namespace lantern::cli
