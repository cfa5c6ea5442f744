#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace lantern::cli {

struct RenderArgs {
    std::string scene;   // "" → the built-in Cornell box
    std::string output;  // "" → <scene stem>.exr
    std::string resolution;
    uint32_t spp = 0;    // 0 → the scene's
    int64_t seed = -1;   // <0 → the scene's
    uint32_t seed_offset = 0;
    int64_t frame = -1;       // <0 → the scene's still camera
    std::string time_limit;   // seconds; "" → none
    std::string crop;        // "X,Y,W,H"
    std::string tile;        // "I/N"
    uint32_t samples_per_pass = 0;
    uint32_t max_depth = 0;
    std::string device;
    std::string backend = "gpu";
    std::string kernel = "auto"; // the GPU path tracer's: mega, wavefront or auto
    uint32_t wavefront_paths = 0; // 0 → the device's
    std::string integrator;
    float ao_radius = -1.0f;   // < 0 → the scene's integrator.ao_radius
    float ao_distance = -1.0f; // < 0 → the scene's integrator.ao_distance
    float ao_bias = -1.0f;     // < 0 → the scene's integrator.ao_bias
    uint32_t ao_samples = 0;   // 0 → the scene's integrator.ao_samples
    int32_t ao_blur = -1;      // < 0 → the scene's integrator.ao_blur
    uint32_t photons = 0;       // 0 → the scene's integrator.photons
    float photon_radius = -1.0f; // < 0 → the scene's integrator.photon_radius
    std::string curvature;        // "" → the scene's integrator.curvature
    float exposure = 0.0f;
    std::string tonemap = "clamp";
    std::string progress = "auto";
    bool no_png = false;
    bool sums = false; // also store the exact sums (merge adds them bit for bit)
    bool flatten_instances = false;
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
    // `bench compare OLD NEW`
    std::vector<std::string> compare_files;
    bool strict = false;
    bool flagged_only = false;
};

struct MergeArgs {
    std::vector<std::string> inputs;
    std::string output;
    bool sums = false; // store the merged exact sums
    bool quiet = false;
};

struct AssembleArgs {
    std::vector<std::string> inputs;
    std::string output;
    bool allow_gaps = false;
    bool quiet = false;
};

struct DiffArgs {
    std::string test;
    std::string reference;
    std::string heatmap;
    float exposure = 0.0f;
    std::string tonemap = "clamp";
    double pixels_per_degree = 67.0;
    double max_flip = -1.0;     // < 0: no threshold
    double max_rel_mse = -1.0;  // < 0: no threshold
};

// `lantern farm submit|wait|status|resume` (farm.cpp).
struct FarmArgs {
    std::string scene;
    std::string output;
    uint32_t spp = 0; // 0 → the scene's
    uint32_t tiles = 1;
    uint32_t passes = 1;
    std::string frames; // "A-B" or "N"; "" → the still camera
    std::string resolution;
    int64_t seed = -1;
    std::string backend = "gpu";
    std::string partition;
    uint32_t time_limit = 0; // minutes; 0 → the partition's
    uint32_t gpus_per_task = 0;
    uint32_t retries = 2;
    bool dry_run = false;
    std::string target; // wait, status, resume: the farm folder or a job id
    bool quiet = false;
};

struct MeshInfoArgs {
    std::string input;
    bool json = false;
};

struct CliArgs {
    RenderArgs render;
    FarmArgs farm;
    BenchArgs bench;
    MergeArgs merge;
    AssembleArgs assemble;
    DiffArgs diff;
    MeshInfoArgs mesh_info;
};

// Exit codes.
constexpr int kExitOk = 0;
constexpr int kExitDeviceError = 1; // device or internal error, validation messages
constexpr int kExitBadInput = 2;    // scene, model, image or option value
constexpr int kExitDiffers = 3;     // `diff`: a --max-* threshold was exceeded
constexpr int kExitInterrupted = 130;

void add_render_command(CLI::App& app, RenderArgs& args);
void add_bench_command(CLI::App& app, BenchArgs& args);
void add_devices_command(CLI::App& app);
void add_merge_command(CLI::App& app, MergeArgs& args);       // merge.cpp
void add_assemble_command(CLI::App& app, AssembleArgs& args); // assemble.cpp
void add_diff_command(CLI::App& app, DiffArgs& args);         // diff.cpp
void add_farm_command(CLI::App& app, FarmArgs& args);         // farm.cpp
void add_mesh_info_command(CLI::App& app, MeshInfoArgs& args); // mesh_info.cpp

int run_merge(const MergeArgs& args);
int run_assemble(const AssembleArgs& args);
int run_diff(const DiffArgs& args);
int run_farm(CLI::App& farm, const FarmArgs& args);
int run_mesh_info(const MeshInfoArgs& args);

// Runs `f`, turning InputError into exit code 2 and DeviceError or anything else into 1,
// each with its message on stderr.
int report_errors(const std::function<int()>& f);

int run_selected(CLI::App& app, const CliArgs& args);

} // namespace lantern::cli
