#include "bench_traversal.h"

#include "bench_rays.h"
#include "bench_scenes.h"

#include "bvh/gpu_layout.h"
#include "experiments/embree_bvh.h"
#include "cpu/embree_scene.h"
#include "gpu/ray_tracer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <sys/resource.h>

namespace lantern::cli {

namespace {

constexpr double kRequiredAgreement = 0.9999;

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Runs f warmup + runs times; f appends its measurements (one per series) to `series`.
std::vector<Runs> medians(const BenchOptions& o, size_t count,
                            const std::function<void(std::vector<double>&)>& f) {
    std::vector<std::vector<double>> samples(count);
    for (uint32_t i = 0; i < o.warmup + std::max(o.runs, 1u); ++i) {
        std::vector<double> one;
        f(one);
        if (i < o.warmup) continue;
        for (size_t k = 0; k < count && k < one.size(); ++k)
            samples[k].push_back(one[k]);
    }
    std::vector<Runs> out;
    for (auto& s : samples)
        out.push_back(summarize_runs(std::move(s)));
    return out;
}

uint32_t primary_size(const BenchOptions& o) {
    return o.quick ? 64 : 1024;
}

double process_cpu_seconds() {
    rusage r{};
    getrusage(RUSAGE_SELF, &r);
    return double(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
           1e-6 * double(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

} // namespace

void bench_bvh(BenchEnv& env) {
    const BenchOptions& o = env.options;
    for (const auto& s : bench_scenes(o)) {
        const FlatScene& flat = s->flat;
        const double tris = std::max<double>(1.0, double(flat.primitives.size()));
        auto bounds = primitive_bounds(flat.primitives);
        Bvh ours;
        const Runs ours_ms = medians(o, 1, [&](std::vector<double>& out) {
            auto t0 = std::chrono::steady_clock::now();
            ours = build_bvh(bounds);
            out.push_back(ms_since(t0));
        })[0];
        Bvh theirs;
        const Runs theirs_ms = medians(o, 1, [&](std::vector<double>& out) {
            auto t0 = std::chrono::steady_clock::now();
            theirs = cpu::build_embree_bvh(flat.primitives);
            out.push_back(ms_since(t0));
        })[0];
        const Runs scene_ms = medians(o, 1, [&](std::vector<double>& out) {
            cpu::EmbreeScene e(flat);
            out.push_back(e.build_ms());
        })[0];
        const std::string& n = s->name;
        auto row = [&](const std::string& metric, const std::string& variant, double v,
                       const std::string& unit, double spread = 0.0) {
            env.report.add({"bvh", n, metric, variant, v, unit, spread});
        };
        row("build ms", "ours (binned SAH, all threads)", ours_ms.median, "ms", ours_ms.spread);
        row("build ms", "embree rtcBuildBVH high (binary, spatial splits)", theirs_ms.median, "ms",
            theirs_ms.spread);
        row("build ms", "embree scene commit (high quality, for tracing)", scene_ms.median, "ms",
            scene_ms.spread);
        row("SAH cost", "ours", bvh_sah_cost(ours), "");
        row("SAH cost", "embree high (binary)", bvh_sah_cost(theirs), "");
        row("SAH cost", "ratio ours / embree",
            bvh_sah_cost(ours) / std::max(1e-9, bvh_sah_cost(theirs)), "×");
        row("depth", "ours", ours.depth, "");
        row("nodes", "ours canonical (binary)", double(ours.nodes.size()), "");
        row("leaves", "ours canonical", double(bvh_leaf_count(ours)), "");
        for (BvhLayout layout : all_layouts()) {
            GpuBvh g;
            const Runs convert_ms = medians(o, 1, [&](std::vector<double>& out) {
                auto t0 = std::chrono::steady_clock::now();
                g = make_gpu_bvh(layout, ours, flat.primitives);
                out.push_back(ms_since(t0));
            })[0];
            std::string l = layout_name(layout);
            row("nodes", l, double(g.node_count()), "");
            row("depth", l, double(g.depth), "");
            // What the traversal reads, which is all the device holds of the BVH and the
            // primitives: bvh8q's texel copy of the primitives is also what the shading reads
            // (gpu/scene_buffers.cpp uploads no other), bvh2 reads the primitive array.
            const double prim_bytes = double(g.primitives.size() * sizeof(shader::GpuPrimitive));
            const double traversal_bytes = layout == BvhLayout::bvh8q
                                               ? double(bvh8q_texels(g).size() * 16)
                                               : double(g.node_bytes()) + prim_bytes;
            row("bytes/triangle", l + " nodes", double(g.node_bytes()) / tris, "B");
            row("bytes/triangle", l + " read by the traversal", traversal_bytes / tris, "B");
            row("bytes/triangle", l + " on the device (BVH and primitives, shared with shading)",
                traversal_bytes / tris, "B");
            row("convert ms", l, convert_ms.median, "ms", convert_ms.spread);
        }
        // Beside them, for either layout: the vertex normals and texture coordinates the
        // shading interpolates (a record per primitive, shared/data/scene_data.h).
        row("bytes/triangle", "shading attributes (normals, uvs; either layout)",
            double(flat.shading.size() * sizeof(shader::GpuTriangleShading)) / tris, "B");
    }
}

void bench_traversal(BenchEnv& env) {
    const BenchOptions& o = env.options;
    // On a CPU device (lavapipe) the GPU layouts and Embree share the same cores, so their
    // process CPU time per ray is reported too: it is steadier than the wall clock on a busy
    // machine. On a real GPU it would mean nothing.
    const bool cpu_device = env.ctx.info().type == "cpu";
    for (const auto& s : bench_scenes(o)) {
        const FlatScene& flat = s->flat;
        cpu::EmbreeScene embree(flat);
        uint32_t size = primary_size(o);
        std::vector<RayBatch> batches = make_ray_batches(s->scene, flat, embree, size, size, 7);
        const std::string& n = s->name;
        auto row = [&](const std::string& metric, const std::string& variant, double v,
                       const std::string& unit, double spread = 0.0) {
            env.report.add({"traversal", n, metric, variant, v, unit, spread});
        };

        // Embree on all threads, one ray at a time (rtcIntersect1) and as streams
        // (rtcIntersect1M); the GPU is compared with the faster of the two.
        std::vector<std::vector<shader::GpuHit>> reference;
        std::vector<double> embree_rate, embree_cpu_rate, embree_spread, embree_cpu_spread;
        for (const RayBatch& b : batches) {
            reference.push_back(embree.trace(b.rays, b.any_hit));
            const bool coherent = b.name == "primary";
            double stream_agree = hit_agreement(embree.trace_stream(b.rays, b.any_hit, coherent),
                                                reference.back(), b.any_hit);
            const std::vector<Runs> m = medians(o, 4, [&](std::vector<double>& out) {
                double c0 = process_cpu_seconds();
                auto t0 = std::chrono::steady_clock::now();
                embree.trace(b.rays, b.any_hit);
                out.push_back(ms_since(t0));
                out.push_back(process_cpu_seconds() - c0);
                c0 = process_cpu_seconds();
                t0 = std::chrono::steady_clock::now();
                embree.trace_stream(b.rays, b.any_hit, coherent);
                out.push_back(ms_since(t0));
                out.push_back(process_cpu_seconds() - c0);
            });
            const double rays = double(b.rays.size());
            double single = rays / std::max(m[0].median, 1e-6) * 1e-3;
            double stream = rays / std::max(m[2].median, 1e-6) * 1e-3;
            const std::string metric = b.name + " Mrays/s";
            row(metric, "embree rtcIntersect1 (all threads)", single, "Mrays/s", m[0].spread);
            row(metric, "embree rtcIntersect1M stream (all threads)", stream, "Mrays/s", m[2].spread);
            if (stream_agree < kRequiredAgreement)
                env.report.fail("traversal", n + " " + b.name +
                                                 ": Embree's stream and single-ray "
                                                 "answers disagree");
            bool use_stream = stream > single && stream_agree >= kRequiredAgreement;
            embree_rate.push_back(use_stream ? stream : single);
            embree_spread.push_back(m[use_stream ? 2 : 0].spread);
            embree_cpu_rate.push_back(rays / std::max(m[use_stream ? 3 : 1].median, 1e-9) * 1e-6);
            embree_cpu_spread.push_back(m[use_stream ? 3 : 1].spread);
            if (cpu_device)
                row(b.name + " Mrays/cpu-s", "embree (faster API)", embree_cpu_rate.back(),
                    "Mrays/cpu-s", embree_cpu_spread.back());
            row(b.name + " rays", "count", rays, "");
        }

        Bvh bvh = build_bvh(primitive_bounds(flat.primitives));
        for (BvhLayout layout : all_layouts()) {
            const std::string l = layout_name(layout);
            gpu::RayTracer tracer(env.ctx, s->scene, flat, bvh, layout);
            // Validate every batch before timing anything of this layout.
            bool valid = true;
            for (size_t k = 0; k < batches.size(); ++k) {
                auto hits = tracer.trace(batches[k].rays, batches[k].any_hit);
                double agree = hit_agreement(hits, reference[k], batches[k].any_hit);
                row(batches[k].name + " agreement", l + " vs embree", 100.0 * agree, "%");
                if (agree < kRequiredAgreement) {
                    char what[256];
                    std::snprintf(what, sizeof what,
                                  "%s %s: %s agrees with Embree on %.4f %% of the rays (< %.2f %%)",
                                  n.c_str(), batches[k].name.c_str(), l.c_str(), 100.0 * agree,
                                  100.0 * kRequiredAgreement);
                    env.report.fail("traversal", what);
                    valid = false;
                }
            }
            if (!valid) continue;
            for (size_t k = 0; k < batches.size(); ++k) {
                const RayBatch& b = batches[k];
                const std::vector<Runs> m = medians(o, 3, [&](std::vector<double>& out) {
                    gpu::TraceTimes t;
                    double c0 = process_cpu_seconds();
                    tracer.trace(b.rays, b.any_hit, t);
                    out.push_back(t.kernel_ms);
                    out.push_back(t.wall_ms);
                    out.push_back(process_cpu_seconds() - c0);
                });
                double rays = double(b.rays.size());
                double kernel = rays / std::max(m[0].median, 1e-6) * 1e-3;
                double wall = rays / std::max(m[1].median, 1e-6) * 1e-3;
                const std::string metric = b.name + " Mrays/s";
                const std::string ratio = b.name + " ratio gpu/embree";
                if (m[0].median > 0.0) row(metric, "gpu " + l + " (kernel)", kernel, "Mrays/s", m[0].spread);
                row(metric, "gpu " + l + " (wall)", wall, "Mrays/s", m[1].spread);
                if (m[0].median > 0.0)
                    row(ratio, l + " (kernel)", kernel / embree_rate[k], "×", m[0].spread + embree_spread[k]);
                row(ratio, l + " (wall)", wall / embree_rate[k], "×", m[1].spread + embree_spread[k]);
                if (cpu_device) {
                    double cpu_rate = rays / std::max(m[2].median, 1e-9) * 1e-6;
                    row(b.name + " Mrays/cpu-s", "gpu " + l + " (whole call)", cpu_rate, "Mrays/cpu-s",
                        m[2].spread);
                    row(ratio, l + " (cpu time)", cpu_rate / embree_cpu_rate[k], "×",
                        m[2].spread + embree_cpu_spread[k]);
                }
            }
        }
    }
}

} // namespace lantern::cli
