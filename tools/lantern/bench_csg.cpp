#include "bench_csg.h"

#include "io/compare.h"
#include "scene/loader.h"

#include <nlohmann/json.hpp>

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
        IntegratorPair pair(env.ctx, *scene, scene->integrator); // compiles the scene's kernel
        const Image gpu = pair.gpu->render(ro).beauty, cpu = pair.embree->render(ro).beauty;
        if (!images_agree(env, "csg", label, gpu, cpu, 1e-3, 1e-2)) continue;
        const Runs gpu_s = median_render_seconds(env.options, *pair.gpu, ro);
        const Runs cpu_s = median_render_seconds(env.options, *pair.embree, ro);
        env.report.add({"csg", label, "ms/frame", "gpu (wall clock)", gpu_s.median * 1e3, "ms",
                        gpu_s.spread});
        env.report.add({"csg", label, "ms/frame", "embree (wall clock, all threads)",
                        cpu_s.median * 1e3, "ms", cpu_s.spread});
        if (is_csg)
            csg_image = cpu;
        else if (!csg_image.rgb.empty())
            env.report.add({"csg", label, "relative MSE vs the CSG image", "embree",
                            compare_images(cpu, csg_image).relative_mse, ""});
    }
}

} // namespace lantern::cli
