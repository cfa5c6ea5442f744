#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace lantern::cli {

struct RenderArgs {
    std::string scene;   // "" → the built-in Cornell box
    std::string output;  // "" → <scene stem>.exr
    std::string resolution;
    uint32_t spp = 0;    // 0 → the scene's
    int64_t seed = -1;   // <0 → the scene's
    uint32_t max_depth = 0;
    std::string device;
    std::string backend = "gpu";
    std::string integrator;
    float exposure = 0.0f;
    std::string tonemap = "clamp";
    bool no_png = false;
    bool validate = false;
    bool quiet = false;
};

struct BenchArgs {
    uint32_t runs = 5;
    uint32_t warmup = 1;
    bool quick = false;
    std::vector<std::string> scenes;
    std::string only;
    std::string json_path;
    std::string device;
    bool validate = false;
};

void add_render_command(CLI::App& app, RenderArgs& args);
void add_bench_command(CLI::App& app, BenchArgs& args);
void add_devices_command(CLI::App& app);
int run_selected(CLI::App& app, const RenderArgs& render_args, const BenchArgs& bench_args);

} // namespace lantern::cli
