#include "support.h"

#include <atomic>
#include <cstdio>
#include <filesystem>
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

std::string temp_dir(const std::string& tag) {
    static std::atomic<int> counter{0};
    fs::path p = fs::temp_directory_path() /
                 ("lantern-test-" + tag + "-" + std::to_string(getpid()) + "-" +
                  std::to_string(counter++));
    fs::remove_all(p);
    fs::create_directories(p);
    return p.string();
}

} // namespace lantern::test
