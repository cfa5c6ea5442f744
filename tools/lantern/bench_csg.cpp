#include "bench_csg.h"

#include "core/error.h"
#include "geometry/implicit_polygonise.h"
#include "io/compare.h"
#include "io/flip.h"
#include "scene/loader.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lantern::cli {

namespace {

// The scene text with each "csg" shape moved to the "sdf" section as the same tree: a CSG
// node is written as an SDF node (docs/csg.md), and the shape's transform goes onto its
// root, whose own transform (if any) is applied first.
std::string as_sdf_objects(const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text);
    nlohmann::json shapes = nlohmann::json::array();
    for (nlohmann::json& shape : j["shapes"]) {
        if (shape.value("type", "") != "csg") {
            shapes.push_back(shape);
            continue;
        }
        nlohmann::json root = shape["root"];
        if (shape.contains("transform")) {
            if (root.contains("transform"))
                throw std::runtime_error("bench csg: a shape transform over a root transform");
            root["transform"] = shape["transform"];
        }
        nlohmann::json object = {{"material", shape["material"]}, {"root", root}};
        if (shape.contains("name")) object["name"] = shape["name"];
        j["sdf"].push_back(object);
    }
    j["shapes"] = shapes;
    return j.dump();
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot be read");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// `scene` rendered on both backends and, where the images agree (else a failure is
// reported and the image returned empty), timed: its Embree image.
Image render_and_time(BenchEnv& env, const std::string& label, const Scene& scene,
                      const RenderOptions& ro, double max_rel_mse, double max_mean) {
    IntegratorPair pair(env.ctx, scene, scene.integrator); // compiles the scene's kernel
    const Image gpu = pair.gpu->render(ro).beauty, cpu = pair.embree->render(ro).beauty;
    if (!images_agree(env, "csg", label, gpu, cpu, max_rel_mse, max_mean)) return Image{};
    const Runs gpu_s = median_render_seconds(env.options, *pair.gpu, ro);
    const Runs cpu_s = median_render_seconds(env.options, *pair.embree, ro);
    env.report.add({"csg", label, "ms/frame", "gpu (wall clock)", gpu_s.median * 1e3, "ms",
                    gpu_s.spread});
    env.report.add({"csg", label, "ms/frame", "embree (wall clock, all threads)",
                    cpu_s.median * 1e3, "ms", cpu_s.spread});
    return cpu;
}

// The SDF scene's trees polygonised at `resolution`³ (their field through the implicit
// octree, in C++: geometry/implicit_polygonise.h) and rendered as meshes, against the traced
// CSG image at the same seed: the traced-versus-polygonised time at equal error.
void bench_polygonised(BenchEnv& env, const std::string& path, const Scene& sdf,
                       uint32_t resolution, const RenderOptions& ro, const std::string& size,
                       const Image& csg_image) {
    const std::string label = "csg-part polygonised " + std::to_string(resolution) + "^3 " + size;
    Scene poly = sdf;
    poly.sdf_objects.clear();
    std::vector<double> ms;
    for (uint32_t run = 0; run < env.options.warmup + env.options.runs; ++run) {
        auto t0 = std::chrono::steady_clock::now();
        std::vector<TriangleMesh> meshes;
        for (const SdfObject& object : sdf.sdf_objects)
            meshes.push_back(polygonise_sdf_on_cpu(object, resolution, path));
        const double elapsed =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (run >= env.options.warmup) ms.push_back(elapsed);
        if (run == 0)
            for (TriangleMesh& m : meshes) poly.meshes.push_back(std::move(m));
    }
    uint64_t triangles = 0;
    for (size_t m = sdf.meshes.size(); m < poly.meshes.size(); ++m)
        triangles += poly.meshes[m].triangle_count();
    env.report.add({"csg", label, "triangles", "c++", double(triangles), ""});
    const Runs polygonise = summarize_runs(ms);
    env.report.add({"csg", label, "ms to polygonise", "c++ (all threads)", polygonise.median, "ms",
                    polygonise.spread});
    const Image cpu = render_and_time(env, label, poly, ro, 1e-6, 1e-4);
    if (cpu.rgb.empty()) return;
    env.report.add({"csg", label, "FLIP vs the CSG image", "embree", flip_error(cpu, csg_image).mean,
                    ""});
    env.report.add({"csg", label, "relative MSE vs the CSG image", "embree",
                    compare_images(cpu, csg_image).relative_mse, ""});
}

} // namespace

void bench_csg(BenchEnv& env) {
    const std::string path = std::string(LANTERN_SCENES_DIR) + "/geometry/csg-part.json";
    const std::string text = read_text(path);
    Scene csg = load_scene_file(path);
    Scene sdf = load_scene_json(as_sdf_objects(text), path + " (as SDF objects)", "");
    const uint32_t width = env.options.quick ? 32 : 128, height = width * 3 / 4;
    RenderOptions ro;
    ro.spp = env.options.quick ? 1 : 16;
    const std::string size = std::to_string(width) + "x" + std::to_string(height) + " " +
                             std::to_string(ro.spp) + " spp " + csg.integrator;
    Image csg_image;
    for (Scene* scene : {&csg, &sdf}) {
        scene->film.width = width;
        scene->film.height = height;
        const bool is_csg = scene == &csg;
        const std::string label = std::string(is_csg ? "csg-part" : "csg-part as SDF") + " " + size;
        const Image cpu = render_and_time(env, label, *scene, ro, 1e-3, 1e-2);
        if (cpu.rgb.empty()) continue;
        if (is_csg)
            csg_image = cpu;
        else if (!csg_image.rgb.empty())
            env.report.add({"csg", label, "relative MSE vs the CSG image", "embree",
                            compare_images(cpu, csg_image).relative_mse, ""});
    }
    // The same trees polygonised and rendered as meshes against the traced CSG image.
    if (csg_image.rgb.empty()) return;
    for (uint32_t resolution : env.options.quick ? std::vector<uint32_t>{32u}
                                                 : std::vector<uint32_t>{32u, 64u, 128u, 256u}) {
        try {
            bench_polygonised(env, path, sdf, resolution, ro, size, csg_image);
        } catch (const DeviceError& e) {
            // (The finest mesh may outgrow the device's buffers.)
            env.report.fail("csg", "csg-part polygonised " + std::to_string(resolution) +
                                       "^3: " + e.what());
        }
    }
}

} // namespace lantern::cli
