// `lantern farm`: a frame, or frames of a camera animation, rendered on a Slurm cluster as
// a job array of (frame, tile, pass) pieces — `lantern render [--frame f] --tile i/T --spp
// N/P --seed-offset k·N/P` each — and one job, dependent on the array (afterok), that
// merges each tile's passes and assembles each frame's tiles.
// Slurm does the scheduling; this file writes the batch scripts, submits them with sbatch,
// and reads the farm's state back from its folder and squeue. The farm folder, beside the
// output (OUT.farm/ for OUT.exr), holds:
//   farm.json      what was asked, and the job ids
//   task.sh        the array's script; merge.sh, the final job's
//   parts/         [f<frame>-]t<i>-p<k>.exr, each renamed into place when its render succeeded
//   status/        the same names: one line per attempt, "exit start end restarts"; merge:
//                  its exit
// Frames A-B write OUT.<frame, 4 digits>.exr beside OUT (OUT.exr names the farm folder).
//   logs/          Slurm's output of every task
// A task whose part exists does nothing, so `lantern farm resume` submits only what is
// missing. A failed task asks Slurm to requeue it (scontrol requeue) while it has retries
// left; it is also requeued when its node fails (--requeue) or its time limit nears
// (SIGUSR1 ahead of it, --signal). docs/farm.md tells the rest.
#include "commands.h"
#include "progress.h"

#include "core/error.h"
#include "integrator/integrator.h"
#include "scene/loader.h"

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using nlohmann::json;

namespace lantern::cli {

namespace {

struct Captured {
    int exit_code = -1;
    std::string output; // stdout (stderr joined when asked)
};

// Runs a shell command line, capturing its stdout (and stderr with `with_stderr`).
Captured capture(const std::string& command, bool with_stderr = true) {
    Captured c;
    std::string line = command + (with_stderr ? " 2>&1" : " 2>/dev/null");
    FILE* pipe = popen(line.c_str(), "r");
    if (!pipe) return c;
    char buffer[4096];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) c.output.append(buffer, n);
    int status = pclose(pipe);
    c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return c;
}

// 'text' for a POSIX shell.
std::string sh_quote(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string trim(std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    size_t i = 0;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    return s.substr(i);
}

bool on_path(const std::string& program) {
    return capture("command -v " + program, false).exit_code == 0;
}

std::string self_path() {
    std::error_code ec;
    fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("lantern") : p.string();
}

void write_text(const fs::path& path, const std::string& text, bool executable = false) {
    fs::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary);
        f << text;
        if (!f) throw std::runtime_error("cannot write " + tmp.string());
    }
    if (executable) fs::permissions(tmp, fs::perms::owner_all | fs::perms::group_read |
                                             fs::perms::group_exec | fs::perms::others_read |
                                             fs::perms::others_exec);
    fs::rename(tmp, path);
}

std::string read_text(const fs::path& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

fs::path farm_folder_for(const std::string& output) {
    fs::path out = fs::absolute(output);
    fs::path dir = out;
    dir.replace_extension(".farm");
    return dir;
}


// What `farm submit` asked, as farm.json keeps it.
struct Plan {
    std::string scene;
    std::string output;
    uint32_t spp = 0;
    uint32_t tiles = 1;
    uint32_t passes = 1;
    std::string resolution;
    int64_t seed = -1;
    std::string backend;
    std::string partition;
    uint32_t time_limit = 0;
    uint32_t gpus_per_task = 0;
    uint32_t retries = 0;
    bool exact_sums = false; // passes store exact sums (render --sums), so merge is bit for bit
    std::string lantern;
    uint64_t pixels = 0; // of the frame
    int64_t first_frame = -1, last_frame = -1; // -1: the still camera, one frame
    std::vector<std::string> jobs; // array jobs, then merge jobs, as submitted
    bool animated() const { return first_frame >= 0; }
    uint32_t frames() const { return animated() ? uint32_t(last_frame - first_frame + 1) : 1; }
    uint32_t pieces() const { return frames() * tiles * passes; }
};

// Piece `id` of the array: frame first + id / (T·P), then tile and pass within it.
std::string piece_name(const Plan& p, uint32_t id) {
    const uint32_t per_frame = p.tiles * p.passes, rest = id % per_frame;
    const std::string piece =
        "t" + std::to_string(rest / p.passes + 1) + "-p" + std::to_string(rest % p.passes);
    if (!p.animated()) return piece;
    return "f" + std::to_string(p.first_frame + id / per_frame) + "-" + piece;
}

// OUT.exr for a still frame; OUT.0012.exr for frame 12.
std::string frame_output(const std::string& output, int64_t frame) {
    if (frame < 0) return output;
    char digits[32];
    std::snprintf(digits, sizeof digits, ".%04lld.exr", static_cast<long long>(frame));
    return output.substr(0, output.size() - 4) + digits;
}

std::vector<std::string> outputs_of(const Plan& p) {
    std::vector<std::string> out;
    for (uint32_t f = 0; f < p.frames(); ++f)
        out.push_back(frame_output(p.output, p.animated() ? p.first_frame + f : -1));
    return out;
}

bool all_written(const Plan& p) {
    for (const std::string& o : outputs_of(p))
        if (!fs::exists(o)) return false;
    return true;
}

// "OUT.exr", or "OUT.0012.exr to OUT.0013.exr (2 frames)".
std::string outputs_text(const Plan& p) {
    const std::vector<std::string> o = outputs_of(p);
    if (o.size() == 1) return o[0];
    return o.front() + " to " + fs::path(o.back()).filename().string() + " (" +
           std::to_string(o.size()) + " frames)";
}

json to_json(const Plan& p) {
    return json{{"scene", p.scene},         {"output", p.output},
                {"spp", p.spp},             {"tiles", p.tiles},
                {"passes", p.passes},       {"resolution", p.resolution},
                {"seed", p.seed},           {"backend", p.backend},
                {"partition", p.partition}, {"time_limit_minutes", p.time_limit},
                {"gpus_per_task", p.gpus_per_task}, {"retries", p.retries},
                {"exact_sums", p.exact_sums},
                {"lantern", p.lantern},     {"pixels", p.pixels},
                {"first_frame", p.first_frame}, {"last_frame", p.last_frame},
                {"jobs", p.jobs}};
}

Plan read_plan(const fs::path& dir) {
    fs::path file = dir / "farm.json";
    if (!fs::exists(file))
        throw InputError(dir.string() + ": not a farm folder (no farm.json; `lantern farm "
                                        "submit` writes one beside its output)");
    try {
        json j = json::parse(read_text(file));
        Plan p;
        p.scene = j.at("scene");
        p.output = j.at("output");
        p.spp = j.at("spp");
        p.tiles = j.at("tiles");
        p.passes = j.at("passes");
        p.resolution = j.at("resolution");
        p.seed = j.at("seed");
        p.backend = j.at("backend");
        p.partition = j.at("partition");
        p.time_limit = j.at("time_limit_minutes");
        p.gpus_per_task = j.at("gpus_per_task");
        p.retries = j.at("retries");
        p.exact_sums = j.value("exact_sums", false);
        p.lantern = j.at("lantern");
        p.pixels = j.at("pixels");
        p.first_frame = j.at("first_frame");
        p.last_frame = j.at("last_frame");
        p.jobs = j.at("jobs").get<std::vector<std::string>>();
        if (p.tiles == 0 || p.passes == 0 || p.last_frame < p.first_frame)
            throw std::runtime_error("no pieces");
        return p;
    } catch (const std::exception& e) {
        throw InputError(file.string() + ": not a farm description (" + e.what() + ")");
    }
}

// The array task's script: piece SLURM_ARRAY_TASK_ID = (frame - first) · T · P +
// (tile - 1) · P + pass.
std::string task_script(const Plan& p, const fs::path& dir) {
    const uint32_t per_pass = p.spp / p.passes;
    std::string render = sh_quote(p.lantern) + " render " + sh_quote(p.scene) +
                         " --spp " + std::to_string(per_pass) + " --backend " + p.backend +
                         " --progress lines --no-png" + (p.exact_sums ? " --sums" : "");
    if (!p.resolution.empty()) render += " --res " + p.resolution;
    if (p.seed >= 0) render += " --seed " + std::to_string(p.seed);
    std::ostringstream s;
    s << "#!/bin/bash\n"
      << "# Written by `lantern farm submit`: one (frame, tile, pass) piece of "
      << outputs_text(p) << ".\n"
      << "#SBATCH --job-name=lantern-farm\n"
      << "#SBATCH --output=" << (dir / "logs" / "task-%A_%a.txt").string() << "\n"
      << "#SBATCH --requeue\n"
      << "#SBATCH --signal=B:USR1@30\n"
      << "set -u\n"
      << "dir=" << sh_quote(dir.string()) << "\n"
      << "passes=" << p.passes << "\n"
      << "retries=" << p.retries << "\n"
      << "id=${SLURM_ARRAY_TASK_ID:?not a Slurm array task}\n"
      << "per_frame=" << p.tiles * p.passes << "\n"
      << "rest=$(( id % per_frame ))\n"
      << "tile=$(( rest / passes + 1 ))\n"
      << "pass=$(( rest % passes ))\n";
    if (p.animated())
        s << "frame=$(( " << p.first_frame << " + id / per_frame ))\n"
          << "piece=f$frame-t$tile-p$pass\n";
    else
        s << "piece=t$tile-p$pass\n";
    s
      << "part=\"$dir/parts/$piece.exr\"\n"
      << "if [ -f \"$part\" ]; then echo \"lantern farm: $piece is rendered already\"; exit 0; fi\n"
      << "tmp=\"$dir/parts/.$piece.$SLURM_JOB_ID.exr\"\n"
      << "restarts=${SLURM_RESTART_COUNT:-0}\n"
      << "requeue() {\n"
      << "  if [ \"$restarts\" -lt \"$retries\" ]; then\n"
      << "    echo \"lantern farm: $piece failed ($1); requeued (retry $((restarts + 1)) of $retries)\"\n"
      << "    scontrol requeue \"$SLURM_JOB_ID\"\n"
      << "  else\n"
      << "    echo \"lantern farm: $piece failed ($1) with no retries left\"\n"
      << "  fi\n"
      << "}\n"
      << "on_time_limit() {\n"
      << "  kill \"$child\" 2>/dev/null; wait \"$child\" 2>/dev/null\n"
      << "  echo \"124 $start $(date +%s.%N) $restarts\" >> \"$dir/status/$piece\"\n"
      << "  rm -f \"$tmp\"; requeue \"the time limit\"; exit 124\n"
      << "}\n"
      << "trap on_time_limit USR1\n";
    if (p.gpus_per_task > 0)
        // Slurm names the task's GPUs in CUDA_VISIBLE_DEVICES (GPU_DEVICE_ORDINAL, or
        // ROCR_VISIBLE_DEVICES on AMD): indices of the GPUs by PCI address, relative to the
        // allocation when cgroups hide the others from the task, which is what gpu:K counts.
        s << "gpus=${CUDA_VISIBLE_DEVICES:-${GPU_DEVICE_ORDINAL:-${ROCR_VISIBLE_DEVICES:-}}}\n"
          << "if [[ \"$gpus\" =~ ^[0-9]+ ]]; then\n"
          << "  export LANTERN_DEVICE=gpu:${BASH_REMATCH[0]}\n"
          << "  echo \"lantern farm: $piece on Slurm's GPU $LANTERN_DEVICE (of $gpus)\"\n"
          << "else\n"
          << "  echo \"lantern farm: $piece: Slurm named no GPU index ('$gpus'); the default "
             "device renders it\"\n"
          << "fi\n";
    // Fault injection for tests: the first attempt of the piece LANTERN_FARM_FAIL_ONCE names
    // renders with an injected device loss (a GPU backend's error, exit 1).
    s << "if [ \"${LANTERN_FARM_FAIL_ONCE:-}\" = \"$piece\" ] && [ ! -s \"$dir/status/$piece\" ]; then\n"
      << "  echo \"lantern farm: $piece: LANTERN_FARM_FAIL_ONCE injects a device loss into its "
         "first attempt\"\n"
      << "  export LANTERN_INJECT_FAULT=device-lost\n"
      << "fi\n";
    s
      << "start=$(date +%s.%N)\n"
      << render << (p.animated() ? " --frame $frame" : "") << " --tile $tile/" << p.tiles << " --seed-offset $(( pass * " << per_pass
      << " )) -o \"$tmp\" &\n"
      << "child=$!\n"
      << "wait \"$child\"\n"
      << "code=$?\n"
      << "echo \"$code $start $(date +%s.%N) $restarts\" >> \"$dir/status/$piece\"\n"
      << "if [ \"$code\" -eq 0 ] && [ -f \"$tmp\" ]; then mv -f \"$tmp\" \"$part\"; exit 0; fi\n"
      << "rm -f \"$tmp\"\n"
      << "requeue \"exit $code\"\n"
      << "exit \"$code\"\n";
    return s.str();
}

// The final job: for each frame, merge each tile's passes, assemble the tiles, move the
// frame into place.
std::string merge_script(const Plan& p, const fs::path& dir) {
    const std::string lantern = sh_quote(p.lantern);
    std::ostringstream s;
    s << "#!/bin/bash\n"
      << "# Written by `lantern farm submit`: merges the passes and assembles the tiles of "
      << outputs_text(p) << ".\n"
      << "#SBATCH --job-name=lantern-merge\n"
      << "#SBATCH --output=" << (dir / "logs" / "merge-%j.txt").string() << "\n"
      << "set -euo pipefail\n"
      << "dir=" << sh_quote(dir.string()) << "\n"
      << "trap 'echo $? > \"$dir/status/merge\"' EXIT\n"
      << "mkdir -p \"$dir/merged\"\n";
    if (p.animated())
        s << "for frame in $(seq " << p.first_frame << " " << p.last_frame << "); do\n"
          << "  prefix=f$frame-\n"
          << "  printf -v out '%s.%04d.exr' " << sh_quote(p.output.substr(0, p.output.size() - 4))
          << " \"$frame\"\n";
    else
        s << "for prefix in ''; do\n"
          << "  out=" << sh_quote(p.output) << "\n";
    s << "  tiles=()\n"
      << "  for tile in $(seq 1 " << p.tiles << "); do\n"
      << "    parts=()\n"
      << "    for pass in $(seq 0 " << (p.passes - 1)
      << "); do parts+=(\"$dir/parts/${prefix}t$tile-p$pass.exr\"); done\n"
      << "    if [ " << p.passes << " -gt 1 ]; then\n"
      << "      " << lantern << " merge -q \"${parts[@]}\" -o \"$dir/merged/t$tile.exr\"\n"
      << "    else\n"
      << "      cp \"${parts[0]}\" \"$dir/merged/t$tile.exr\"\n"
      << "    fi\n"
      << "    tiles+=(\"$dir/merged/t$tile.exr\")\n"
      << "  done\n"
      << "  if [ " << p.tiles << " -gt 1 ]; then\n"
      << "    " << lantern << " assemble -q \"${tiles[@]}\" -o \"$dir/merged/frame.exr\"\n"
      << "  else\n"
      << "    cp \"${tiles[0]}\" \"$dir/merged/frame.exr\"\n"
      << "  fi\n"
      << "  mv -f \"$dir/merged/frame.exr\" \"$out\"\n"
      << "  echo \"lantern farm: wrote $out\"\n"
      << "done\n";
    return s.str();
}

// sbatch's options shared by the array and the final job.
std::string sbatch_common(const Plan& p, const fs::path& dir) {
    std::string o = " --parsable --chdir=" + sh_quote(dir.string()) +
                    " --comment=" + sh_quote("lantern-farm:" + dir.string());
    if (!p.partition.empty()) o += " --partition=" + sh_quote(p.partition);
    if (p.time_limit > 0) o += " --time=" + std::to_string(p.time_limit);
    return o;
}

// The array's GPUs per task.
std::string gres_option(const Plan& p) {
    return p.gpus_per_task > 0 ? " --gres=gpu:" + std::to_string(p.gpus_per_task) : "";
}

std::string array_list(const std::vector<uint32_t>& ids) {
    std::string s;
    for (uint32_t id : ids) s += (s.empty() ? "" : ",") + std::to_string(id);
    return s;
}

// The job id `sbatch --parsable` printed ("ID" or "ID;CLUSTER"), or "" when it failed.
std::string submitted_id(const Captured& c) {
    std::string out = trim(c.output);
    if (c.exit_code != 0 || !std::regex_match(out, std::regex(R"(\d+(;\S+)?)"))) return "";
    return out.substr(0, out.find(';'));
}

// Submits the array of `ids` and the merge job after it; returns their ids.
std::pair<std::string, std::string> submit_jobs(const Plan& p, const fs::path& dir,
                                                const std::vector<uint32_t>& ids) {
    std::string array =
        "sbatch" + sbatch_common(p, dir) + gres_option(p) + " --array=" + array_list(ids);
    Captured a = capture(array + " " + sh_quote((dir / "task.sh").string()));
    const std::string array_id = submitted_id(a);
    if (array_id.empty()) throw DeviceError("sbatch refused the array: " + trim(a.output));
    Captured m = capture("sbatch" + sbatch_common(p, dir) + " --dependency=afterok:" + array_id +
                         " --kill-on-invalid-dep=yes " + sh_quote((dir / "merge.sh").string()));
    const std::string merge_id = submitted_id(m);
    if (merge_id.empty()) {
        capture("scancel " + array_id);
        throw DeviceError("sbatch refused the merge job: " + trim(m.output));
    }
    return {array_id, merge_id};
}

// Checks that Slurm can take jobs, and that `partition` (when given) exists, before
// anything is written.
void check_cluster(const std::string& partition) {
    for (const char* tool : {"sbatch", "squeue", "sinfo", "scontrol"})
        if (!on_path(tool))
            throw InputError(std::string(tool) + " is not on PATH: Slurm's clients are needed "
                             "(tools/setup.sh installs them; tools/slurm-local.sh up starts a "
                             "one-node cluster on this machine)");
    Captured c = capture("sinfo -h -o %R");
    if (c.exit_code != 0)
        throw InputError("cannot reach the Slurm controller: " + trim(c.output) +
                         " (is SLURM_CONF right? `eval $(tools/slurm-local.sh env)` for the "
                         "local cluster)");
    if (partition.empty()) return;
    std::istringstream names(c.output);
    std::string name, known;
    for (std::string line; std::getline(names, line);) {
        line = trim(line);
        if (line == partition) return;
        known += (known.empty() ? "" : ", ") + line;
    }
    throw InputError("--partition '" + partition + "': the cluster has no such partition " +
                     "(it has " + (known.empty() ? std::string("none") : known) + ")");
}

// A job array's indices stop below the cluster's MaxArraySize (Slurm's default: 1001).
void check_array_size(uint64_t pieces) {
    Captured c = capture("scontrol show config", false);
    std::smatch m;
    if (!std::regex_search(c.output, m, std::regex(R"(MaxArraySize\s*=\s*(\d+))"))) return;
    const uint64_t max = std::stoull(m[1]);
    if (pieces > max)
        throw InputError(std::to_string(pieces) + " pieces (frames x tiles x passes) are more "
                         "than the cluster's MaxArraySize of " + std::to_string(max) +
                         " array tasks: use fewer, or farm the frames in several ranges");
}

// The pieces whose part exists.
std::vector<bool> done_pieces(const Plan& p, const fs::path& dir) {
    std::vector<bool> done(p.pieces(), false);
    for (uint32_t id = 0; id < p.pieces(); ++id)
        done[id] = fs::exists(dir / "parts" / (piece_name(p, id) + ".exr"));
    return done;
}

struct Attempts {
    uint32_t count = 0;
    int last_exit = 0;
    double first_start = 0.0;
    double last_end = 0.0;
};

Attempts attempts_of(const fs::path& dir, const std::string& piece) {
    Attempts a;
    std::istringstream lines(read_text(dir / "status" / piece));
    for (std::string line; std::getline(lines, line);) {
        std::istringstream f(line);
        int code;
        double start, end;
        if (!(f >> code >> start >> end)) continue;
        if (a.count == 0 || start < a.first_start) a.first_start = start;
        a.last_end = std::max(a.last_end, end);
        a.last_exit = code;
        ++a.count;
    }
    return a;
}

// Slurm's state of each array task still in the queue ("PENDING", "RUNNING", ...), and of
// the merge jobs.
struct QueueState {
    std::map<uint32_t, std::string> tasks;
    std::vector<std::string> held; // requeued tasks Slurm holds back (Reason=BeginTime)
    bool merge_queued = false;
    std::string merge_state;
};

QueueState queue_state(const Plan& p) {
    QueueState q;
    for (size_t i = 0; i + 1 < p.jobs.size(); i += 2) {
        Captured c = capture("squeue -h -r -j " + p.jobs[i] + " -o '%i %T %r'", false);
        std::istringstream lines(c.output);
        for (std::string line; std::getline(lines, line);) {
            std::smatch m;
            if (std::regex_search(line, m, std::regex(R"(^(\d+_(\d+)) (\S+) (\S+))"))) {
                q.tasks[uint32_t(std::stoul(m[2]))] = m[3];
                if (m[3] == "PENDING" && m[4] == "BeginTime") q.held.push_back(m[1]);
            }
        }
        Captured merge = capture("squeue -h -j " + p.jobs[i + 1] + " -o %T", false);
        if (!trim(merge.output).empty()) {
            q.merge_queued = true;
            q.merge_state = trim(merge.output);
        }
    }
    return q;
}

// A farm folder named directly, or found from a job id through the job's comment.
fs::path resolve_farm(const std::string& what) {
    if (fs::is_directory(what)) return fs::absolute(what);
    if (fs::exists(what + ".farm")) return fs::absolute(what + ".farm");
    if (what.size() > 4 && what.substr(what.size() - 4) == ".exr" && fs::is_directory(farm_folder_for(what)))
        return farm_folder_for(what);
    if (std::regex_match(what, std::regex(R"(\d+)"))) {
        Captured c = capture("squeue -h -j " + what + " -o %k", false);
        std::string comment = trim(c.output);
        comment = comment.substr(0, comment.find('\n'));
        const std::string tag = "lantern-farm:";
        if (comment.rfind(tag, 0) == 0) return comment.substr(tag.size());
        throw InputError("job " + what + " is not a queued lantern farm job (finished jobs "
                         "leave the queue: name the farm folder instead, OUT.farm)");
    }
    throw InputError("'" + what + "': neither a farm folder nor a job id");
}

struct Summary {
    uint32_t done = 0, running = 0, pending = 0, failed = 0;
    std::vector<std::string> failed_pieces;
    double samples_per_second = 0.0;
};

Summary summarise(const Plan& p, const fs::path& dir, const QueueState& q) {
    Summary s;
    std::vector<bool> done = done_pieces(p, dir);
    double first = 0.0, last = 0.0;
    uint64_t samples = 0;
    const uint64_t piece_samples =
        p.pixels / p.tiles * (p.spp / p.passes); // (tiles differ by a row at most)
    for (uint32_t id = 0; id < p.pieces(); ++id) {
        std::string name = piece_name(p, id);
        Attempts a = attempts_of(dir, name);
        if (a.count > 0) {
            first = first == 0.0 ? a.first_start : std::min(first, a.first_start);
            last = std::max(last, a.last_end);
        }
        auto queued = q.tasks.find(id);
        if (done[id]) {
            ++s.done;
            samples += piece_samples;
        } else if (queued != q.tasks.end() && queued->second == "RUNNING") {
            ++s.running;
        } else if (queued != q.tasks.end()) {
            ++s.pending;
        } else if (a.count > 0) {
            ++s.failed;
            s.failed_pieces.push_back(name + " (exit " + std::to_string(a.last_exit) + " after " +
                                      std::to_string(a.count) + " attempt" +
                                      (a.count == 1 ? "" : "s") + ")");
        } else {
            ++s.pending; // not started, and not (yet) listed
        }
    }
    if (last > first) s.samples_per_second = double(samples) / (last - first);
    return s;
}

std::string summary_line(const Plan& p, const Summary& s) {
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.2f Msamples/s", s.samples_per_second / 1e6);
    return std::to_string(s.done) + "/" + std::to_string(p.pieces()) + " done, " +
           std::to_string(s.running) + " running, " + std::to_string(s.pending) + " pending, " +
           std::to_string(s.failed) + " failed; " + rate + " across the farm";
}

int merge_exit(const fs::path& dir) {
    std::string t = trim(read_text(dir / "status" / "merge"));
    return t.empty() ? -1 : std::atoi(t.c_str());
}

int run_submit(const FarmArgs& a) {
    if (a.scene.empty()) throw InputError("farm submit: name a scene");
    if (a.output.size() < 5 || a.output.substr(a.output.size() - 4) != ".exr")
        throw InputError("-o '" + a.output + "': the farm writes an EXR (OUT.exr)");
    if (a.tiles == 0 || a.passes == 0)
        throw InputError("--tiles and --passes must be at least 1");
    if (a.backend != "gpu" && a.backend != "embree")
        throw InputError("--backend '" + a.backend + "': expected gpu or embree");
    // The scene must load here, before anything is submitted (the tasks load it again).
    Scene scene = load_scene_file(a.scene);
    int64_t first_frame = -1, last_frame = -1;
    if (!a.frames.empty()) {
        std::smatch m;
        if (!std::regex_match(a.frames, m, std::regex(R"((\d{1,9})(?:-(\d{1,9}))?)")))
            throw InputError("--frames '" + a.frames + "': expected FIRST-LAST or one frame, "
                             "e.g. 0-47");
        first_frame = std::stoll(m[1]);
        last_frame = m[2].matched ? std::stoll(m[2]) : first_frame;
        if (last_frame < first_frame)
            throw InputError("--frames '" + a.frames + "': the last frame comes before the first");
        Scene probe = scene; // the clear errors of a still scene or a frame outside it
        select_frame(probe, uint64_t(first_frame));
        select_frame(probe, uint64_t(last_frame));
    }
    uint32_t width = scene.film.width, height = scene.film.height;
    if (!a.resolution.empty()) {
        std::smatch m;
        if (!std::regex_match(a.resolution, m, std::regex(R"((\d{1,5})x(\d{1,5}))")))
            throw InputError("--res '" + a.resolution + "': expected WIDTHxHEIGHT, e.g. 256x256");
        width = uint32_t(std::stoul(m[1]));
        height = uint32_t(std::stoul(m[2]));
    }
    const uint32_t spp = a.spp ? a.spp : scene.film.spp;
    if (spp == 0 || spp % a.passes != 0)
        throw InputError("--spp " + std::to_string(spp) + " must be a multiple of --passes " +
                         std::to_string(a.passes) + " (each pass renders spp / passes)");
    if (a.tiles > height)
        throw InputError("--tiles " + std::to_string(a.tiles) + ": the frame has only " +
                         std::to_string(height) + " rows");
    Plan p;
    p.scene = fs::absolute(a.scene).string();
    p.output = fs::absolute(a.output).string();
    p.spp = spp;
    p.tiles = a.tiles;
    p.passes = a.passes;
    p.resolution = a.resolution;
    p.seed = a.seed;
    p.backend = a.backend;
    p.partition = a.partition;
    p.time_limit = a.time_limit;
    p.gpus_per_task = a.gpus_per_task;
    p.retries = a.retries;
    p.exact_sums = a.passes > 1 && integrator_keeps_sums(scene.integrator);
    p.lantern = self_path();
    p.pixels = uint64_t(width) * height;
    p.first_frame = first_frame;
    p.last_frame = last_frame;
    const fs::path dir = farm_folder_for(a.output);
    std::vector<uint32_t> ids(p.pieces());
    for (uint32_t i = 0; i < p.pieces(); ++i) ids[i] = i;
    if (a.dry_run) {
        std::printf("# %s/task.sh\n%s\n# %s/merge.sh\n%s\n# submitted as (nothing is):\n"
                    "sbatch%s%s --array=0-%u %s\nsbatch%s --dependency=afterok:ARRAY "
                    "--kill-on-invalid-dep=yes %s\n",
                    dir.c_str(), task_script(p, dir).c_str(), dir.c_str(),
                    merge_script(p, dir).c_str(), sbatch_common(p, dir).c_str(),
                    gres_option(p).c_str(), p.pieces() - 1, (dir / "task.sh").c_str(), sbatch_common(p, dir).c_str(),
                    (dir / "merge.sh").c_str());
        return kExitOk;
    }
    check_cluster(a.partition);
    check_array_size(uint64_t(p.frames()) * p.tiles * p.passes);
    if (fs::exists(dir))
        throw InputError(dir.string() + " exists: `lantern farm resume " + dir.string() +
                         "` finishes it, or remove it to start again");
    for (const char* sub : {"parts", "status", "logs"}) fs::create_directories(dir / sub);
    write_text(dir / "task.sh", task_script(p, dir), true);
    write_text(dir / "merge.sh", merge_script(p, dir), true);
    write_text(dir / "farm.json", to_json(p).dump(2) + "\n");
    auto [array_id, merge_id] = submit_jobs(p, dir, ids);
    p.jobs = {array_id, merge_id};
    write_text(dir / "farm.json", to_json(p).dump(2) + "\n");
    std::printf("%s\n", merge_id.c_str());
    std::fprintf(stderr,
                 "lantern farm: job %s (%u tasks: %u frame%s x %u tiles x %u passes of %u spp) "
                 "and merge job %s, into %s\nlantern farm: `lantern farm wait %s` follows it\n",
                 array_id.c_str(), p.pieces(), p.frames(), p.frames() == 1 ? "" : "s", p.tiles,
                 p.passes, p.spp / p.passes,
                 merge_id.c_str(), dir.c_str(), merge_id.c_str());
    return kExitOk;
}

int run_resume(const FarmArgs& a) {
    const fs::path dir = resolve_farm(a.target);
    Plan p = read_plan(dir);
    check_cluster(p.partition);
    QueueState q = queue_state(p);
    if (!q.tasks.empty() || q.merge_queued)
        throw InputError(dir.string() + ": its jobs are still queued (`lantern farm wait`)");
    std::vector<bool> done = done_pieces(p, dir);
    std::vector<uint32_t> missing;
    for (uint32_t id = 0; id < p.pieces(); ++id)
        if (!done[id]) missing.push_back(id);
    if (missing.empty() && all_written(p) && merge_exit(dir) == 0) {
        std::fprintf(stderr, "lantern farm: %s is complete\n", outputs_text(p).c_str());
        return kExitOk;
    }
    if (missing.empty()) missing.push_back(0); // (a task with its part only merges after)
    fs::remove(dir / "status" / "merge");
    auto [array_id, merge_id] = submit_jobs(p, dir, missing);
    p.jobs.push_back(array_id);
    p.jobs.push_back(merge_id);
    write_text(dir / "farm.json", to_json(p).dump(2) + "\n");
    std::printf("%s\n", merge_id.c_str());
    std::fprintf(stderr, "lantern farm: resubmitted %zu of %u pieces as job %s, merge job %s\n",
                 missing.size(), p.pieces(), array_id.c_str(), merge_id.c_str());
    return kExitOk;
}

int run_status(const FarmArgs& a) {
    const fs::path dir = resolve_farm(a.target);
    Plan p = read_plan(dir);
    QueueState q = queue_state(p);
    Summary s = summarise(p, dir, q);
    std::printf("%s: %s\n", dir.c_str(), summary_line(p, s).c_str());
    for (const std::string& f : s.failed_pieces) std::printf("  failed: %s\n", f.c_str());
    if (q.merge_queued) std::printf("  merge job: %s\n", q.merge_state.c_str());
    else if (all_written(p) && merge_exit(dir) == 0)
        std::printf("  merged: %s\n", outputs_text(p).c_str());
    return kExitOk;
}

int run_wait(const FarmArgs& a) {
    const fs::path dir = resolve_farm(a.target);
    Plan p = read_plan(dir);
    const bool tty = isatty(STDERR_FILENO);
    std::string last;
    auto started = std::chrono::steady_clock::now();
    for (;;) {
        QueueState q = queue_state(p);
        // Slurm holds a requeued job back for two minutes; with someone waiting on it, the
        // retry starts now.
        for (const std::string& task : q.held)
            capture("scontrol update jobid=" + task + " StartTime=now");
        Summary s = summarise(p, dir, q);
        std::string line = summary_line(p, s);
        if (!a.quiet && line != last) {
            const int width = 30;
            int filled = int(width * s.done / std::max(1u, p.pieces()));
            std::string bar = "[" + std::string(filled, '#') + std::string(width - filled, '.') + "]";
            std::fprintf(stderr, tty ? "\r\033[Klantern farm %s %s" : "lantern farm %s %s\n",
                         bar.c_str(), line.c_str());
            last = line;
        }
        if (!q.merge_queued && q.tasks.empty()) {
            if (tty && !a.quiet) std::fprintf(stderr, "\n");
            int code = merge_exit(dir);
            if (code == 0 && all_written(p)) {
                double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                               started).count();
                if (!a.quiet)
                    std::fprintf(stderr, "lantern farm: wrote %s (waited %s)\n",
                                 outputs_text(p).c_str(), format_seconds(seconds).c_str());
                return kExitOk;
            }
            std::string why;
            for (const std::string& f : s.failed_pieces) why += "\n  failed: " + f;
            if (why.empty() && code > 0) why = "\n  the merge job failed (exit " + std::to_string(code) +
                                               "; see " + (dir / "logs").string() + ")";
            if (why.empty()) why = "\n  the jobs left the queue without a result (cancelled?)";
            std::fprintf(stderr, "lantern farm: %s was not rendered:%s\n  `lantern farm resume %s` "
                                 "renders what is missing\n",
                         outputs_text(p).c_str(), why.c_str(), dir.c_str());
            return kExitDeviceError;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
}

} // namespace

void add_farm_command(CLI::App& app, FarmArgs& a) {
    CLI::App* farm = app.add_subcommand(
        "farm", "Render a frame, or frames of a camera animation, on a Slurm cluster: a job "
                "array of (frame, tile, pass) pieces and a job that merges and assembles them "
                "(docs/farm.md)");
    farm->require_subcommand(1);
    CLI::App* submit = farm->add_subcommand(
        "submit", "Write the batch scripts into OUT.farm/ beside the output and submit them "
                  "with sbatch; prints the merge job's id");
    submit->add_option("scene", a.scene, "Scene file (JSON, glTF or mesh), as for render")->required();
    submit->add_option("-o,--output", a.output,
                       "The frame, OUT.exr; with --frames, OUT.0000.exr, OUT.0001.exr, ... "
                       "(frame numbers of 4 digits or more)")
        ->required();
    submit->add_option("--frames", a.frames,
                       "FIRST-LAST (or one frame): frames of the scene's camera animation, as "
                       "render --frame [default: the still camera]");
    submit->add_option("--spp", a.spp, "Samples per pixel in all [default: the scene's]");
    submit->add_option("--tiles", a.tiles, "Bands of rows, one task each [default: 1]");
    submit->add_option("--passes", a.passes,
                       "Sample passes per tile, one task each, merged exactly (render --sums: "
                       "one render's image bit for bit; ao and ssao to float rounding); must "
                       "divide --spp [default: 1]");
    submit->add_option("--res", a.resolution, "Resolution WIDTHxHEIGHT [default: the scene's]");
    submit->add_option("--seed", a.seed, "Random seed [default: the scene's]");
    submit->add_option("--backend", a.backend, "gpu or embree, as for render [default: gpu]");
    submit->add_option("--partition", a.partition, "Slurm partition [default: the cluster's]");
    submit->add_option("--time-limit", a.time_limit,
                       "Minutes per task; a task near its limit is requeued [default: the "
                       "partition's]");
    submit->add_option("--gpus-per-task", a.gpus_per_task,
                       "GPUs each task asks Slurm for (--gres=gpu:G); a task renders on the "
                       "first GPU Slurm gives it (LANTERN_DEVICE=gpu:K from "
                       "CUDA_VISIBLE_DEVICES) [default: 0]");
    submit->add_option("--retries", a.retries,
                       "Times a failed task is requeued before the farm gives up [default: 2]");
    submit->add_flag("--dry-run", a.dry_run, "Print the scripts and the sbatch commands; submit nothing");
    for (auto [name, help] : {std::pair<const char*, const char*>{
                                  "wait", "Show progress until the merge job ends; exit 1, naming "
                                          "the failed pieces, if the frame was not made"},
                              {"status", "Done, running, pending and failed pieces, and samples "
                                         "per second across the farm"},
                              {"resume", "Submit again only the pieces without a part, and the "
                                         "merge"}}) {
        CLI::App* s = farm->add_subcommand(name, help);
        s->add_option("farm", a.target, "The farm folder (OUT.farm), OUT.exr, or a queued job id")
            ->required();
        if (std::string(name) == "wait") s->add_flag("-q,--quiet", a.quiet, "No progress");
    }
}

int run_farm(CLI::App& farm, const FarmArgs& a) {
    if (farm.got_subcommand("submit")) return run_submit(a);
    if (farm.got_subcommand("wait")) return run_wait(a);
    if (farm.got_subcommand("status")) return run_status(a);
    if (farm.got_subcommand("resume")) return run_resume(a);
    return kExitBadInput;
}

} // namespace lantern::cli
