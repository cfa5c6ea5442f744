// Running the `lantern` binary from the CLI tests.
#pragma once

#include "support.h"

#include <filesystem>
#include <string>
#include <vector>

namespace lantern::test {

struct RunResult {
    int exit_code = -1;
    std::string output; // stdout and stderr together
    double seconds = 0.0;
    long max_rss_kib = 0; // the run's peak resident memory (lantern's, as wait4 gives it)
};

// Runs `lantern <args>` through the shell (so `args` may quote paths); `env` is put in
// front, e.g. "LANTERN_INJECT_FAULT=device-lost".
RunResult run_lantern(const std::string& args, const std::string& env = "");

// "\"<path>\"" for a command line.
std::string quoted(const std::filesystem::path& p);

// A copy of `scene` (a path under the source tree) in `dir` as `name`, its integrator
// object replaced by `integrator` (JSON text).
std::filesystem::path scene_with_integrator(const std::filesystem::path& dir,
                                            const std::string& scene, const std::string& name,
                                            const std::string& integrator);

// One device line of `lantern devices`: "<* or space> <index>: <name> (<type>, Vulkan ...)".
struct ListedDevice {
    std::string index;
    std::string name;
    bool has_compute = true;
    bool is_default = false; // marked with '*'
};

// The device lines of `lantern devices`' output, in order (other lines are skipped).
std::vector<ListedDevice> parse_device_list(const std::string& output);

// Files in `dir` whose name contains ".tmp" (what an atomic write leaves if it fails).
std::vector<std::string> temporary_files(const std::filesystem::path& dir);

} // namespace lantern::test
