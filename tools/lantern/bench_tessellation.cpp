#include "bench_tessellation.h"

#include "geometry/bezier_tessellation.h"
#include "geometry/implicit_polygonise.h"
#include "geometry/nurbs_tessellation.h"
#include "gpu/implicit_polygoniser.h"
#include "gpu/bezier_tessellator.h"
#include "gpu/nurbs_tessellator.h"
#include "scene/loader.h"

#include <glm/geometric.hpp>

#include <chrono>
#include <random>

namespace lantern::cli {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Whether the GPU's mesh is the C++ one: the same triangles, vertices within float rounding.
bool meshes_agree(BenchEnv& env, const std::string& label, const TriangleMesh& gpu,
                  const TriangleMesh& cpu) {
    if (gpu.indices != cpu.indices || gpu.positions.size() != cpu.positions.size()) {
        env.report.fail("tessellation", label + ": the GPU's triangles differ from the C++ ones");
        return false;
    }
    for (size_t i = 0; i < gpu.positions.size(); ++i)
        if (glm::length(gpu.positions[i] - cpu.positions[i]) > 1e-5f ||
            glm::length(gpu.normals[i] - cpu.normals[i]) > 1e-4f) {
            env.report.fail("tessellation", label + ": GPU vertex " + std::to_string(i) +
                                                " differs from the C++ one");
            return false;
        }
    return true;
}

// The rows of one tessellation: C++ and GPU wall clock, GPU kernels, and (with a triangle
// count, in millions) triangles a second.
void add_rows(BenchEnv& env, const std::string& label, const Runs& cpu_s, const Runs& gpu_s,
              const Runs& kernel_s, double mtri) {
    env.report.add({"tessellation", label, "ms", "c++ (wall clock, all threads)", cpu_s.median * 1e3,
                    "ms", cpu_s.spread});
    env.report.add({"tessellation", label, "ms", "gpu (wall clock, with read-back)",
                    gpu_s.median * 1e3, "ms", gpu_s.spread});
    env.report.add({"tessellation", label, "ms", "gpu (kernels)", kernel_s.median * 1e3, "ms",
                    kernel_s.spread});
    if (mtri <= 0.0) return;
    env.report.add({"tessellation", label, "Mtriangles/s", "c++", mtri / cpu_s.median, "Mtri/s",
                    cpu_s.spread});
    env.report.add({"tessellation", label, "Mtriangles/s", "gpu (wall clock)", mtri / gpu_s.median,
                    "Mtri/s", gpu_s.spread});
}

// The NURBS demo's torus (4 knot spans each way) at 180 segments per span: 1,036,800
// triangles (--quick: 8).
void bench_nurbs(BenchEnv& env) {
    const std::string path = std::string(LANTERN_SCENES_DIR) + "/geometry/nurbs-vase.json";
    const Scene scene = load_scene_file(path);
    NurbsSurface torus = scene.nurbs_surfaces.at(1);
    torus.tessellation.mode = TessellationMode::segments;
    torus.tessellation.segments = env.options.quick ? 8 : 180;
    const NurbsPlan probe = plan_nurbs(torus, scene.camera, scene.film, path);
    gpu::NurbsTessellator tessellator(env.ctx);
    const TriangleMesh cpu = tessellate_nurbs_on_cpu(torus, probe);
    const TriangleMesh gpu = tessellator.run(torus, probe);
    const std::string label = "nurbs torus " + std::to_string(torus.tessellation.segments) +
                              " per span (" + std::to_string(cpu.triangle_count()) + " triangles)";
    if (!meshes_agree(env, label, gpu, cpu)) return;
    const Runs cpu_s = median_of_runs(env.options, [&] {
        const auto start = std::chrono::steady_clock::now();
        tessellate_nurbs_on_cpu(torus, plan_nurbs(torus, scene.camera, scene.film, path));
        return seconds_since(start);
    });
    const Runs gpu_s = median_of_runs(env.options, [&] {
        const auto start = std::chrono::steady_clock::now();
        tessellator.run(torus, plan_nurbs(torus, scene.camera, scene.film, path));
        return seconds_since(start);
    });
    const Runs kernel_s = median_of_runs(env.options, [&] {
        double ms = 0.0;
        tessellator.run(torus, probe, &ms);
        return ms * 1e-3;
    });
    const double mtri = double(cpu.triangle_count()) * 1e-6;
    add_rows(env, label, cpu_s, gpu_s, kernel_s, mtri);
}

// 64 metaballs (radii 0.3 to 0.6, in a box 3 across; a fixed seed) polygonised at 256
// cells across (--quick: 32), GPU and C++, the GPU's triangles checked against the C++
// ones first.
void bench_implicit(BenchEnv& env) {
    ImplicitSurface s;
    s.name = "64 metaballs";
    s.field = shader::IMPLICIT_METABALLS;
    s.threshold = 0.5f;
    s.resolution = env.options.quick ? 32 : 256;
    std::mt19937 rng(64);
    std::uniform_real_distribution<float> place(-1.5f, 1.5f), size(0.3f, 0.6f);
    for (int k = 0; k < 64; ++k) s.balls.push_back({glm::vec3(place(rng), place(rng), place(rng)), 1.0f, size(rng)});
    const ImplicitPlan plan = plan_implicit(s);
    gpu::ImplicitPolygoniser polygoniser(env.ctx);
    const TriangleMesh cpu = polygonise_on_cpu(s, plan, "bench");
    const TriangleMesh gpu = polygoniser.run(s, plan, "bench");
    const std::string label = "64 metaballs at " + std::to_string(s.resolution) + "^3 (" +
                              std::to_string(cpu.triangle_count()) + " triangles)";
    if (gpu.positions.size() != cpu.positions.size()) {
        env.report.fail("tessellation", label + ": the GPU's triangles differ from the C++ ones");
        return;
    }
    for (size_t i = 0; i < cpu.positions.size(); ++i)
        if (glm::length(gpu.positions[i] - cpu.positions[i]) > 1e-5f) {
            env.report.fail("tessellation", label + ": GPU vertex " + std::to_string(i) + " differs");
            return;
        }
    const Runs cpu_s = median_of_runs(env.options, [&] {
        const auto start = std::chrono::steady_clock::now();
        polygonise_on_cpu(s, plan_implicit(s), "bench");
        return seconds_since(start);
    });
    const Runs gpu_s = median_of_runs(env.options, [&] {
        const auto start = std::chrono::steady_clock::now();
        polygoniser.run(s, plan_implicit(s), "bench");
        return seconds_since(start);
    });
    const Runs kernel_s = median_of_runs(env.options, [&] {
        double ms = 0.0;
        polygoniser.run(s, plan, "bench", &ms);
        return ms * 1e-3;
    });
    add_rows(env, label, cpu_s, gpu_s, kernel_s, 0.0);
}

} // namespace

void bench_tessellation(BenchEnv& env) {
    const std::string path = std::string(LANTERN_SCENES_DIR) + "/geometry/teapot.json";
    const Scene scene = load_scene_file(path);
    BezierPatchSet fixed = scene.bezier_patches.at(0);
    fixed.tessellation.mode = TessellationMode::segments;
    fixed.tessellation.segments = env.options.quick ? 16 : 128;
    const BezierPatchSet& adaptive = scene.bezier_patches.at(0);

    for (const BezierPatchSet* set : {static_cast<const BezierPatchSet*>(&fixed), &adaptive}) {
        const bool is_fixed = set == &fixed;
        const TessellationPlan probe = plan_tessellation(*set, scene.camera, scene.film, path);
        const std::string label =
            std::string("teapot ") +
            (is_fixed ? std::to_string(fixed.tessellation.segments) + " segments"
                      : "adaptive 0.5 px") +
            " (" + std::to_string(probe.triangle_count) + " triangles)";
        const TriangleMesh cpu = tessellate_on_cpu(*set, probe);
        const TriangleMesh gpu = gpu::tessellate_on_gpu(env.ctx, *set, probe);
        if (!meshes_agree(env, label, gpu, cpu)) continue;

        const Runs cpu_s = median_of_runs(env.options, [&] {
            const auto start = std::chrono::steady_clock::now();
            const TessellationPlan plan = plan_tessellation(*set, scene.camera, scene.film, path);
            const TriangleMesh mesh = tessellate_on_cpu(*set, plan);
            return seconds_since(start);
        });
        const Runs gpu_s = median_of_runs(env.options, [&] {
            const auto start = std::chrono::steady_clock::now();
            const TessellationPlan plan = plan_tessellation(*set, scene.camera, scene.film, path);
            const TriangleMesh mesh = gpu::tessellate_on_gpu(env.ctx, *set, plan);
            return seconds_since(start);
        });
        const Runs kernel_s = median_of_runs(env.options, [&] {
            double ms = 0.0;
            gpu::tessellate_on_gpu(env.ctx, *set, probe, &ms);
            return ms * 1e-3;
        });
        const double mtri = double(probe.triangle_count) * 1e-6;
        add_rows(env, label, cpu_s, gpu_s, kernel_s, mtri);
    }
    bench_nurbs(env);
    bench_implicit(env);
}

} // namespace lantern::cli
