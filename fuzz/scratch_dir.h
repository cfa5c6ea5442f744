// A folder under the system temp dir for one fuzzer process's input files (the readers take
// paths), removed with what is in it when the process exits.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace lantern::fuzz {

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

} // namespace lantern::fuzz
