// Helpers shared by the test executables.
#pragma once

#include <string>

namespace lantern::test {

// Absolute path of a file in the source tree.
std::string source_path(const std::string& relative);

// Path of a file under ../shared/data, or "" (after printing why) when ../shared is absent;
// tests that need it call SKIP_WITHOUT(path).
std::string shared_data_path(const std::string& relative);

// A fresh, empty directory under the system temp dir.
std::string temp_dir(const std::string& tag);

} // namespace lantern::test

// Catch2 v2 has no SKIP: report and return early, so the test passes as "skipped".
#define SKIP_WITHOUT(path)                                                                 \
    do {                                                                                   \
        if ((path).empty()) {                                                              \
            WARN("skipped: ../shared/data is absent");                                      \
            return;                                                                        \
        }                                                                                  \
    } while (0)
