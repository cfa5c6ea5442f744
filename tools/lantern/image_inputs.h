// Reading and writing the EXR files of the image tools (merge, assemble, diff).
#pragma once

#include "io/merge.h"

#include <string>
#include <vector>

namespace lantern::cli {

// Reads every file (InputError naming the first that cannot be read).
std::vector<NamedExr> read_exr_inputs(const std::vector<std::string>& paths);

// Checks that `path` ends in .exr (InputError naming `option` otherwise).
void require_exr_output(const std::string& path, const char* option);

void print_warnings(const std::vector<std::string>& warnings);

} // namespace lantern::cli
