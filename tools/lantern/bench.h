// `lantern bench`: measures GPU stages against the Embree reference on the same machine, in
// one run, and reports medians and ratios (a table on stdout, JSON with --json FILE).
//
// The benchmark is a table of sections (bench.cpp); each section is a function that runs
// its measurements and adds rows to the report. A section must validate what it times
// against the reference first and must not report a GPU result that failed validation.
#pragma once

#include "core/render.h"
#include "integrator/integrator.h"
#include "vk/context.h"

#include <functional>
#include <string>
#include <vector>

namespace lantern {
// The commit the binary was built from, "-dirty" with uncommitted changes
// (cmake/write_commit.cmake writes it at every build).
const char* build_commit();
} // namespace lantern

namespace lantern::cli {

struct BenchOptions {
    uint32_t runs = 5;    // timed runs per measurement; the median is reported
    uint32_t warmup = 1;  // untimed runs first
    bool quick = false;   // small sizes, for the ctest smoke run (asserts validity, not speed)
    std::vector<std::string> scenes; // extra scene files given on the command line
    std::string only;     // run only the sections whose name contains this
    std::string json_path;
    std::string shared_dir; // where ../shared/data lives ("" → next to the source tree)
};

struct BenchRow {
    std::string section;
    std::string scene;
    std::string metric;  // e.g. "primary Mrays/s"
    std::string variant; // e.g. "gpu bvh2", "embree"
    double value = 0.0;
    std::string unit;
    // How far the value strays from run to run, relative: the timed runs' (largest −
    // smallest) / (2 × median), carried through to this figure (the spreads of a quotient's
    // two measurements add). 0 for figures that do not vary (counts, sizes, errors).
    // `lantern bench compare` flags a change larger than the two files' spreads together.
    // kOneRun for a time measured once (the JSON's null): its changes are shown, not flagged.
    double spread = 0.0;
    static constexpr double kOneRun = -1.0;
};

// The timed runs of one measurement: their median and their spread (as BenchRow's;
// kOneRun for a single run).
struct Runs {
    double median = 0.0;
    double spread = 0.0;
};
Runs summarize_runs(std::vector<double> values);

class BenchReport {
  public:
    void add(BenchRow row) { rows_.push_back(std::move(row)); }
    // A failed validation: recorded, printed, and it makes `lantern bench` exit 1.
    void fail(const std::string& section, const std::string& what);
    const std::vector<BenchRow>& rows() const { return rows_; }
    const std::vector<std::string>& failures() const { return failures_; }
    void print_table() const;
    void write_json(const std::string& path, const vk::Context* ctx) const;

  private:
    std::vector<BenchRow> rows_;
    std::vector<std::string> failures_;
};

struct BenchEnv {
    vk::Context& ctx;
    const BenchOptions& options;
    BenchReport& report;
};

struct BenchSection {
    const char* name;
    const char* description;
    std::function<void(BenchEnv&)> run;
};

const std::vector<BenchSection>& bench_sections();

// Runs `f` warmup + runs times and returns the median and spread of the timed runs' results
// (f returns the time it measured, in whatever unit the caller uses).
Runs median_of_runs(const BenchOptions& options, const std::function<double()>& f);

// The median wall-clock seconds of integrator.render(render_options), transfers included.
Runs median_render_seconds(const BenchOptions& options, Integrator& integrator,
                           const RenderOptions& render_options);
// The same for the GPU's kernel time alone (the sum of the passes' GPU timestamps).
Runs median_kernel_seconds(const BenchOptions& options, Integrator& integrator,
                           const RenderOptions& render_options);

// One integrator over one scene on both backends, each backend's scene prepared once.
struct IntegratorPair {
    IntegratorPair(vk::Context& ctx, const Scene& scene, const std::string& integrator);
    PreparedScene gpu_scene, embree_scene;
    std::unique_ptr<Integrator> gpu, embree;
};

// The validation every section runs before it times: the GPU's image against Embree's, by
// relative MSE and by the mean of each channel (relative difference). Records a failure and
// returns false when either is over its limit.
bool images_agree(BenchEnv& env, const std::string& section, const std::string& label,
                  const Image& gpu, const Image& embree, double max_rel_mse,
                  double max_mean_difference = 1e-3);

int run_bench(const BenchOptions& options, const std::string& device, bool validate);

} // namespace lantern::cli
