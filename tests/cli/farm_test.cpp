// `lantern farm` on a real Slurm: each test starts its own one-node cluster
// (tools/slurm-local.sh, in a folder of its own), renders through `farm submit` and `farm
// wait`, and stops the cluster, leaving no daemon behind. Skipped where Slurm is not
// installed (tools/setup.sh installs it).
#include "cli_support.h"
#include "support.h"

#include "io/exr.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <thread>

#include <signal.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace lantern;
using test::run_lantern;
using test::RunResult;

namespace {

std::string sq(const fs::path& p) { return test::quoted(p); }

bool slurm_installed() {
    return std::system("command -v sbatch >/dev/null 2>&1 && { command -v slurmctld || test -x "
                       "/usr/sbin/slurmctld; } >/dev/null 2>&1") == 0;
}

// A shell command's output and exit code.
RunResult shell(const std::string& command) {
    RunResult r;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    REQUIRE(pipe);
    char buffer[4096];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
    int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

// The processes running one of `programs` whose command line has every one of `texts`:
// pid and command line.
std::vector<std::pair<pid_t, std::string>> processes(const std::vector<std::string>& programs,
                                                     const std::vector<std::string>& texts) {
    std::vector<std::pair<pid_t, std::string>> found;
    for (const auto& e : fs::directory_iterator("/proc")) {
        const std::string pid = e.path().filename().string();
        if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
        std::string cmdline = test::read_file(e.path() / "cmdline");
        std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
        const std::string name = fs::path(cmdline.substr(0, cmdline.find(' '))).filename().string();
        bool all = std::find(programs.begin(), programs.end(), name) != programs.end();
        for (const std::string& t : texts) all = all && cmdline.find(t) != std::string::npos;
        if (all) found.emplace_back(pid_t(std::stol(pid)), cmdline);
    }
    return found;
}

// The munge and Slurm daemons whose command line mentions `text`, one per line.
std::string daemons_naming(const std::string& text) {
    std::string out;
    for (const auto& [pid, cmdline] :
         processes({"munged", "slurmctld", "slurmd", "slurmstepd"}, {text}))
        out += std::to_string(pid) + ": " + cmdline + "\n";
    return out;
}

// A one-node cluster for one test, stopped (and checked gone) when the test ends.
class LocalCluster {
  public:
    // `gpus` stand-in GPUs (tools/slurm-local.sh's LANTERN_SLURM_GPUS; root only).
    explicit LocalCluster(const fs::path& dir, int gpus = 0) : dir_(dir), gpus_(gpus) {
        RunResult r = run("up");
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        up_ = true;
    }
    ~LocalCluster() {
        if (up_) down();
    }
    // What lantern needs in front of it to find the cluster.
    std::string env() const { return "SLURM_CONF=" + sq(dir_ / "slurm.conf"); }
    void down() {
        RunResult r = run("down");
        up_ = false;
        INFO(r.output);
        CHECK(r.exit_code == 0);
        // No daemon of this cluster is left (their command lines name its folder).
        std::string left = daemons_naming(dir_.string());
        INFO(left);
        CHECK(left.empty());
    }

  private:
    RunResult run(const std::string& what) {
        return shell("LANTERN_SLURM_GPUS=" + std::to_string(gpus_) + " LANTERN_SLURM_DIR=" +
                     sq(dir_) + " " +
                     sq(test::source_path("tools/slurm-local.sh")) + " " + what);
    }
    fs::path dir_;
    int gpus_ = 0;
    bool up_ = false;
};

const std::string kScene = test::source_path("scenes/cornell-box.json");

ExrFile render_reference(const fs::path& out, const std::string& args) {
    RunResult r = run_lantern("render " + sq(kScene) + " " + args + " -q --no-png -o " +
                              sq(out));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    return read_exr(out.string());
}

RunResult farm(const std::string& args, const LocalCluster& cluster, const std::string& env = "") {
    return run_lantern("farm " + args, cluster.env() + (env.empty() ? "" : " " + env));
}

// `farm submit ARGS`, which must succeed, then `farm wait -q` on its folder `farm_dir`.
RunResult submit_and_wait(const std::string& args, const fs::path& farm_dir,
                          const LocalCluster& cluster, const std::string& env = "") {
    RunResult s = farm("submit " + args, cluster, env);
    INFO(s.output);
    REQUIRE(s.exit_code == 0);
    return farm("wait -q " + sq(farm_dir), cluster);
}

// The same pixels, bit for bit: beauty and every layer.
void check_same_pixels(const ExrFile& a, const ExrFile& b) {
    CHECK(a.rgb.rgb == b.rgb.rgb);
    REQUIRE(a.layers.size() == b.layers.size());
    for (size_t l = 0; l < a.layers.size(); ++l) {
        INFO("layer " << a.layers[l].name);
        CHECK(a.layers[l].channels == b.layers[l].channels);
        CHECK(a.layers[l].data == b.layers[l].data);
    }
}

} // namespace

TEST_CASE("cli: farm: tiles and passes on a local Slurm cluster are exactly one render") {
    if (!slurm_installed()) LANTERN_SKIP("Slurm is not installed (tools/setup.sh installs it)");
    fs::path dir = test::temp_dir("cli-farm");
    LocalCluster cluster(dir / "slurm");
    const std::string common = "--res 32x24 --spp 4 --seed 3 --backend embree";
    ExrFile reference = render_reference(dir / "reference.exr", common);

    // 4 tiles of 4 spp: the same pixels, bit for bit.
    RunResult s = farm("submit " + sq(kScene) + " -o " + sq(dir / "tiles.exr") + " " +
                           common + " --tiles 4",
                       cluster);
    INFO(s.output);
    REQUIRE(s.exit_code == 0);
    RunResult w = farm("wait -q " + sq(dir / "tiles.farm"), cluster);
    INFO(w.output);
    REQUIRE(w.exit_code == 0);
    ExrFile tiles = read_exr((dir / "tiles.exr").string());
    check_same_pixels(tiles, reference);
    CHECK(find_int(tiles.meta, "lantern:spp") == 4);

    // 4 tiles x 2 passes of 2 spp: the passes' exact sums (render --sums) merged, so again
    // the same pixels bit for bit.
    s = farm("submit " + sq(kScene) + " -o " + sq(dir / "pieces.exr") + " " + common +
                 " --tiles 4 --passes 2",
             cluster);
    INFO(s.output);
    REQUIRE(s.exit_code == 0);
    w = farm("wait " + sq(dir / "pieces.farm"), cluster);
    INFO(w.output);
    REQUIRE(w.exit_code == 0);
    CHECK(w.output.find("8/8 done") != std::string::npos);
    ExrFile pieces = read_exr((dir / "pieces.exr").string());
    CHECK(find_int(pieces.meta, "lantern:spp") == 4);
    check_same_pixels(pieces, reference);
    CHECK_FALSE(pieces.film); // the sums stay in the parts
    CHECK(read_exr((dir / "pieces.farm" / "parts" / "t1-p1.exr").string()).film);
    // status reads the finished farm from its folder.
    RunResult st = farm("status " + sq(dir / "pieces.farm"), cluster);
    INFO(st.output);
    CHECK(st.exit_code == 0);
    CHECK(st.output.find("8/8 done, 0 running, 0 pending, 0 failed") != std::string::npos);
    // resume finds nothing to do.
    RunResult again = farm("resume " + sq(dir / "pieces.farm"), cluster);
    INFO(again.output);
    CHECK(again.exit_code == 0);
    CHECK(again.output.find("is complete") != std::string::npos);
}

TEST_CASE("cli: farm: a task killed mid-render or failing once is requeued, and failing tasks are named") {
    if (!slurm_installed()) LANTERN_SKIP("Slurm is not installed (tools/setup.sh installs it)");
    fs::path dir = test::temp_dir("cli-farm-faults");
    LocalCluster cluster(dir / "slurm");

    // A render of a few seconds per tile; tile 1's render is killed (SIGKILL) once it runs.
    const std::string slow = "--res 64x48 --spp 256 --seed 1 --backend embree";
    RunResult s = farm("submit " + sq(kScene) + " -o " + sq(dir / "killed.exr") + " " +
                           slow + " --tiles 2 --retries 1",
                       cluster);
    INFO(s.output);
    REQUIRE(s.exit_code == 0);
    bool killed = false;
    for (int i = 0; i < 3000 && !killed; ++i) {
        for (const auto& [pid, cmdline] :
             processes({"lantern"}, {"render", "--tile 1/2", (dir / "killed.farm").string()}))
            killed = kill(pid, SIGKILL) == 0 || killed;
        if (!killed) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    REQUIRE(killed);
    RunResult w = farm("wait -q " + sq(dir / "killed.farm"), cluster);
    INFO(w.output);
    REQUIRE(w.exit_code == 0);
    // Two attempts of the first tile: the killed one (exit 137) and the one that rendered it.
    std::string attempts = test::read_file(dir / "killed.farm" / "status" / "t1-p0");
    INFO(attempts);
    CHECK(attempts.rfind("137 ", 0) == 0);
    CHECK(std::count(attempts.begin(), attempts.end(), '\n') == 2);
    ExrFile reference = render_reference(dir / "reference.exr", slow);
    check_same_pixels(read_exr((dir / "killed.exr").string()), reference);

    // A task whose first attempt fails (the GPU driver's injected device loss, for the piece
    // LANTERN_FARM_FAIL_ONCE names) is requeued, and the image is still one render's.
    const std::string small = "--res 16x16 --spp 2 --seed 5 --backend gpu";
    w = submit_and_wait(sq(kScene) + " -o " + sq(dir / "once.exr") + " " + small +
                            " --tiles 2 --passes 2 --retries 1",
                        dir / "once.farm", cluster, "LANTERN_FARM_FAIL_ONCE=t2-p1");
    INFO(w.output);
    REQUIRE(w.exit_code == 0);
    attempts = test::read_file(dir / "once.farm" / "status" / "t2-p1");
    INFO(attempts);
    CHECK(attempts.rfind("1 ", 0) == 0);
    CHECK(std::count(attempts.begin(), attempts.end(), '\n') == 2);
    const std::string once_other = test::read_file(dir / "once.farm" / "status" / "t1-p1");
    CHECK(std::count(once_other.begin(), once_other.end(), '\n') == 1);
    check_same_pixels(read_exr((dir / "once.exr").string()),
                      render_reference(dir / "once-reference.exr", small));

    // A task that fails every time (the GPU driver's injected device loss) uses its retries,
    // then `wait` names it and exits 1.
    w = submit_and_wait(sq(kScene) + " -o " + sq(dir / "lost.exr") +
                            " --res 16x16 --spp 2 --backend gpu --retries 1",
                        dir / "lost.farm", cluster, "LANTERN_INJECT_FAULT=device-lost");
    INFO(w.output);
    CHECK(w.exit_code == 1);
    CHECK(w.output.find("failed: t1-p0 (exit 1 after 2 attempts)") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "lost.exr"));
}

TEST_CASE("cli: farm: two frames of a camera animation equal the frames rendered one by one") {
    if (!slurm_installed()) LANTERN_SKIP("Slurm is not installed (tools/setup.sh installs it)");
    fs::path dir = test::temp_dir("cli-farm-frames");
    LocalCluster cluster(dir / "slurm");
    const std::string fly = test::source_path("scenes/cornell-box-flythrough.json");
    const std::string common = " --res 24x16 --spp 2 --backend embree";
    RunResult s = farm("submit " + sq(fly) + " -o " + sq(dir / "shot.exr") + common +
                           " --frames 12-13 --tiles 2",
                       cluster);
    INFO(s.output);
    REQUIRE(s.exit_code == 0);
    CHECK(s.output.find("4 tasks: 2 frames x 2 tiles x 1 passes") != std::string::npos);
    RunResult w = farm("wait -q " + sq(dir / "shot.farm"), cluster);
    INFO(w.output);
    REQUIRE(w.exit_code == 0);
    for (int frame : {12, 13}) {
        INFO("frame " << frame);
        const fs::path one = dir / ("one" + std::to_string(frame) + ".exr");
        RunResult r = run_lantern("render " + sq(fly) + common + " --frame " +
                                  std::to_string(frame) + " -q --no-png -o " + sq(one));
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        const ExrFile farmed = read_exr((dir / ("shot.00" + std::to_string(frame) + ".exr")).string());
        CHECK(farmed.rgb.rgb == read_exr(one.string()).rgb.rgb);
        CHECK(find_int(farmed.meta, "lantern:frame") == frame);
    }
    CHECK(read_exr((dir / "shot.0012.exr").string()).rgb.rgb !=
          read_exr((dir / "shot.0013.exr").string()).rgb.rgb);
    CHECK_FALSE(fs::exists(dir / "shot.exr"));
}

TEST_CASE("cli: farm: --gpus-per-task gives concurrent tasks different GPUs, which they render on") {
    if (!slurm_installed()) LANTERN_SKIP("Slurm is not installed (tools/setup.sh installs it)");
    if (geteuid() != 0) LANTERN_SKIP("stand-in GPUs for Slurm need root");
    fs::path dir = test::temp_dir("cli-farm-gpus");
    LocalCluster cluster(dir / "slurm", 2);
    // Two tiles that each hold their GPU for a while, so that they overlap.
    RunResult s = farm("submit " + sq(kScene) + " -o " + sq(dir / "gpus.exr") +
                           " --res 32x32 --spp 2 --backend gpu --tiles 2 --gpus-per-task 1 "
                           "--retries 0",
                       cluster);
    INFO(s.output);
    REQUIRE(s.exit_code == 0);
    RunResult w = farm("wait -q " + sq(dir / "gpus.farm"), cluster);
    INFO(w.output);
    // Each task renders on the GPU Slurm gave it: gpu:K, K from CUDA_VISIBLE_DEVICES.
    std::set<std::string> given;
    std::string logs;
    for (const auto& e : fs::directory_iterator(dir / "gpus.farm" / "logs")) {
        const std::string log = test::read_file(e.path());
        logs += log;
        for (const char* k : {"gpu:0", "gpu:1"})
            if (log.find("on Slurm's GPU " + std::string(k) + " (of ") != std::string::npos)
                given.insert(k);
    }
    INFO(logs);
    CHECK(given == std::set<std::string>{"gpu:0", "gpu:1"});
    // Slurm's GPUs here stand in for real ones: where Vulkan sees no GPU (lavapipe is a CPU
    // device), gpu:K is refused with a message, and the farm names the failed pieces.
    bool vulkan_gpu = false;
    for (const auto& d : test::parse_device_list(run_lantern("devices").output))
        vulkan_gpu = vulkan_gpu || d.name.find("llvmpipe") == std::string::npos;
    if (!vulkan_gpu) {
        CHECK(w.exit_code == 1);
        CHECK(logs.find("device 'gpu:0' (from --device or LANTERN_DEVICE): there is no GPU "
                        "among the Vulkan devices") != std::string::npos);
        CHECK(w.output.find("failed: t1-p0") != std::string::npos);
    }
}

TEST_CASE("cli: farm: bad input is refused before anything is submitted") {
    if (!slurm_installed()) LANTERN_SKIP("Slurm is not installed (tools/setup.sh installs it)");
    fs::path dir = test::temp_dir("cli-farm-bad");
    const std::string out = " -o " + sq(dir / "out.exr") + " --res 8x8 --spp 2";
    auto refused = [&](const RunResult& r, const std::string& message) {
        INFO(r.output);
        CHECK(r.exit_code == 2);
        CHECK(r.output.find(message) != std::string::npos);
        CHECK_FALSE(fs::exists(dir / "out.farm"));
    };
    {
        LocalCluster cluster(dir / "slurm");
        refused(farm("submit " + sq(kScene) + out + " --partition nowhere", cluster),
                "--partition 'nowhere': the cluster has no such partition (it has lantern)");
        refused(farm("submit " + sq(dir / "missing.json") + out, cluster), "missing.json");
        refused(farm("submit " + sq(kScene) + out + " --passes 3", cluster),
                "must be a multiple of --passes 3");
        refused(farm("submit " + sq(kScene) + out, cluster, "PATH=/nonexistent"),
                "sbatch is not on PATH");
        cluster.down();
        // The controller is gone now.
        refused(farm("submit " + sq(kScene) + out, cluster),
                "cannot reach the Slurm controller");
    }
    // Frames need an animated camera, and must lie in its animation.
    const std::string fly = test::source_path("scenes/cornell-box-flythrough.json");
    auto refused_here = [&](const std::string& args, const std::string& message) {
        RunResult r = run_lantern("farm submit " + args + out + " --dry-run");
        refused(r, message);
    };
    refused_here(sq(kScene) + " --frames 0-1", "the scene's camera is not animated");
    refused_here(sq(fly) + " --frames 40-60", "frame 60 is outside the camera animation");
    refused_here(sq(fly) + " --frames 5-2", "the last frame comes before the first");
    RunResult dry = run_lantern("farm submit " + sq(kScene) + out + " --tiles 2 --dry-run");
    INFO(dry.output);
    CHECK(dry.exit_code == 0);
    CHECK(dry.output.find("--tile $tile/2") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out.farm"));
}
