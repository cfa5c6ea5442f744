#include "image_inputs.h"

#include "core/error.h"

#include <cctype>
#include <cstdio>
#include <filesystem>

namespace lantern::cli {

std::vector<NamedExr> read_exr_inputs(const std::vector<std::string>& paths) {
    std::vector<NamedExr> out;
    for (const std::string& p : paths)
        out.push_back({p, read_exr(p)});
    return out;
}

void require_exr_output(const std::string& path, const char* option) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".exr")
        throw InputError(std::string(option) + " '" + path + "': the output must end in .exr");
}

void print_warnings(const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings)
        std::fprintf(stderr, "lantern: warning: %s\n", w.c_str());
}

} // namespace lantern::cli
