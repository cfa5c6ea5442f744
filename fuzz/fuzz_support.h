// What every fuzz target shares: the memory budget it runs under, a folder under the system
// temp dir for one fuzzer process's input files (the readers take paths), removed with what
// is in it when the process exits, and the write of an input.
#pragma once

#include "core/memory_budget.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace lantern::fuzz {

// The readers refuse what would need more than this (core/memory_budget.h), far inside the
// 2 GiB libFuzzer's -rss_limit_mb allows: a header that claims a large image costs one failed
// check rather than megabytes of page faults per execution (at 64 MiB, fuzz_texture ran at
// 380 executions a second and fuzz_exr at 1100, most of it clearing and copying pages).
// Every seed is a few KB and decodes to a few tens of KB.
constexpr uint64_t kFuzzMemoryBudget = uint64_t(1) << 20;


class ScratchDir {
  public:
    explicit ScratchDir(const std::string& tag)
        : path_(std::filesystem::temp_directory_path() /
                ("lantern-fuzz-" + tag + "-" + std::to_string(getpid()))) {
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

// Writes the fuzzer's input to `path` (the readers take files); false when it cannot.
inline bool write_input(const std::string& path, const uint8_t* data, size_t size) {
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    const bool ok = std::fwrite(data, 1, size, f) == size;
    return std::fclose(f) == 0 && ok;
}

} // namespace lantern::fuzz

// libFuzzer calls this once before the first input; each target includes this header from
// its one source file.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    lantern::set_memory_budget(lantern::fuzz::kFuzzMemoryBudget);
    return 0;
}
