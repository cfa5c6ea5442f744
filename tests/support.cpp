#include "support.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <vector>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace fs = std::filesystem;

namespace lantern::test {

std::string source_path(const std::string& relative) {
    return (fs::path(LANTERN_SOURCE_DIR) / relative).string();
}

std::string shared_data_path(const std::string& relative) {
    fs::path p = fs::path(LANTERN_SHARED_DIR) / "data" / relative;
    if (!fs::exists(p)) {
        std::fprintf(stderr, "note: %s not found; the test that needs it is skipped\n",
                     p.string().c_str());
        return "";
    }
    return p.string();
}

namespace {

// Every folder temp_dir made, removed with everything in it when the test process ends
// (LANTERN_KEEP_TEST_FILES=1 keeps them, to look at after a failure).
struct TempDirs {
    std::mutex mutex;
    std::vector<fs::path> made;
    ~TempDirs() {
        if (const char* keep = std::getenv("LANTERN_KEEP_TEST_FILES"); keep && *keep == '1') return;
        std::error_code ec;
        for (const fs::path& p : made) fs::remove_all(p, ec);
    }
};

TempDirs& temp_dirs() {
    static TempDirs dirs;
    return dirs;
}

} // namespace

std::string temp_dir(const std::string& tag) {
    static std::atomic<int> counter{0};
    fs::path p = fs::temp_directory_path() /
                 ("lantern-test-" + tag + "-" + std::to_string(getpid()) + "-" +
                  std::to_string(counter++));
    fs::remove_all(p);
    fs::create_directories(p);
    TempDirs& dirs = temp_dirs();
    std::lock_guard<std::mutex> lock(dirs.mutex);
    dirs.made.push_back(p);
    return p.string();
}

void write_file(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

} // namespace lantern::test
