// Helpers shared by the test executables.
#pragma once

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

namespace lantern::test {

// Absolute path of a file in the source tree.
std::string source_path(const std::string& relative);

// Path of a file under ../shared/data, or "" (after printing why) when ../shared is absent;
// tests that need it call SKIP_WITHOUT(path).
std::string shared_data_path(const std::string& relative);

// A fresh, empty directory under the system temp dir, removed with its contents when the
// test process exits (unless LANTERN_KEEP_TEST_FILES=1).
std::string temp_dir(const std::string& tag);

// A file's bytes replaced by `bytes`, and a file's bytes ("" when it cannot be read).
void write_file(const std::filesystem::path& path, const std::string& bytes);
std::string read_file(const std::filesystem::path& path);

// Appends v's bytes (host order, little-endian here) to `out`: binary files built in tests.
template <typename T> void put(std::string& out, T v) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    out.append(bytes, sizeof(T));
}

} // namespace lantern::test

// Catch2 v2 has no SKIP: print the word ctest looks for (tests/CMakeLists.txt sets
// SKIP_REGULAR_EXPRESSION to it, so ctest reports the test as skipped, not passed) and
// return early.
#define LANTERN_SKIP(reason)                                                               \
    do {                                                                                   \
        std::printf("LANTERN-SKIPPED: %s\n", std::string(reason).c_str());                 \
        std::fflush(stdout);                                                               \
        return;                                                                            \
    } while (0)

#define SKIP_WITHOUT(path)                                                                 \
    do {                                                                                   \
        if ((path).empty()) LANTERN_SKIP("../shared/data is absent");                      \
    } while (0)
