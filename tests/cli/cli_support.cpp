#include "cli_support.h"
#include "support.h"

#include <catch2/catch.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <cerrno>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace lantern::test {

RunResult run_lantern(const std::string& args, const std::string& env) {
    // wait4 reports the shell's peak memory or its children's, whichever is larger: lantern's.
    const std::string cmd =
        env + (env.empty() ? "" : " ") + "\"" + LANTERN_CLI_PATH + "\" " + args + " 2>&1";
    RunResult r;
    auto t0 = std::chrono::steady_clock::now();
    int fds[2];
    REQUIRE(pipe(fds) == 0);
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        dup2(fds[1], STDOUT_FILENO);
        close(fds[0]);
        close(fds[1]);
        execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    close(fds[1]);
    std::array<char, 4096> buf;
    ssize_t n;
    while ((n = read(fds[0], buf.data(), buf.size())) > 0 || (n < 0 && errno == EINTR))
        if (n > 0) r.output.append(buf.data(), size_t(n));
    close(fds[0]);
    int status = 0;
    rusage usage{};
    while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
    }
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.max_rss_kib = usage.ru_maxrss;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

std::string quoted(const fs::path& p) {
    return "\"" + p.string() + "\"";
}

std::vector<ListedDevice> parse_device_list(const std::string& output) {
    std::vector<ListedDevice> out;
    std::istringstream lines(output);
    std::string line;
    const std::regex device_line(
        R"(^([* ]) (\d+): (.+) \((cpu|discrete|integrated|virtual|other)[^()]*, Vulkan .*\)( \[no compute queue\])?$)");
    while (std::getline(lines, line)) {
        std::smatch m;
        if (std::regex_match(line, m, device_line))
            out.push_back(ListedDevice{m[2], m[3], !m[5].matched, m[1] == "*"});
    }
    return out;
}

std::vector<std::string> temporary_files(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp") != std::string::npos)
            out.push_back(e.path().string());
    return out;
}

std::filesystem::path scene_with_integrator(const std::filesystem::path& dir,
                                            const std::string& scene, const std::string& name,
                                            const std::string& integrator) {
    std::string text = read_file(source_path(scene));
    text = std::regex_replace(text, std::regex(R"("integrator": \{[^}]*\})"),
                              "\"integrator\": " + integrator);
    std::filesystem::path p = dir / name;
    write_file(p, text);
    return p;
}

} // namespace lantern::test
