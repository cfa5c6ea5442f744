#include "bench_scenes.h"

#include "scene/loader.h"
#include "scene/subdivide.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace lantern::cli {

namespace {

void add(std::vector<std::unique_ptr<BenchScene>>& out, std::string name, Scene scene) {
    auto s = std::make_unique<BenchScene>();
    s->name = std::move(name);
    s->scene = std::move(scene);
    s->flat = flatten_scene(s->scene);
    std::fprintf(stderr, "bench: scene %s: %u triangles, %u spheres\n", s->name.c_str(),
                 s->flat.triangle_count, s->flat.sphere_count);
    out.push_back(std::move(s));
}

} // namespace

std::string bench_data_dir(const BenchOptions& options) {
    std::string shared = options.shared_dir.empty() ? LANTERN_SHARED_DIR : options.shared_dir;
    return shared + "/data";
}

const std::vector<std::unique_ptr<BenchScene>>& bench_scenes(const BenchOptions& options) {
    static std::vector<std::unique_ptr<BenchScene>> scenes;
    static bool loaded = false;
    if (loaded) return scenes;
    loaded = true;
    add(scenes, "cornell-box", builtin_cornell_box());
    const std::string meshes = bench_data_dir(options) + "/meshes/";
    for (const char* model : {"bunny", "teapot"}) {
        std::string path = meshes + model + ".glb";
        if (!std::filesystem::exists(path)) {
            std::fprintf(stderr, "bench: skipping %s: %s is absent\n", model, path.c_str());
            continue;
        }
        add(scenes, model, load_scene_file(path));
    }
    // Two levels of Loop subdivision of the bunny: 16 times its triangles.
    std::string bunny = meshes + "bunny.glb";
    if (std::filesystem::exists(bunny)) {
        uint32_t levels = options.quick ? 1 : 2;
        auto t0 = std::chrono::steady_clock::now();
        Scene s = load_scene_file(bunny);
        loop_subdivide_scene(s, levels);
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                        .count();
        std::fprintf(stderr, "bench: Loop subdivision of the bunny (%u levels): %.0f ms\n", levels,
                     ms);
        add(scenes, "bunny-loop" + std::to_string(levels), std::move(s));
    }
    for (const std::string& path : options.scenes)
        add(scenes, std::filesystem::path(path).filename().string(), load_scene_file(path));
    return scenes;
}

} // namespace lantern::cli
