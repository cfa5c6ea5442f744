#include "scene/file.h"

#include "core/error.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace lantern {

std::string read_whole_file(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw InputError(path, "", 0, 0, "cannot open file (it is a directory)");
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw InputError(path, "", 0, 0,
                         std::string("cannot open file (") + std::strerror(errno) + ")");
    }
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (in.bad()) throw InputError(path, "", 0, 0, "cannot open file (read error)");
    return bytes.str();
}

std::string lowercase_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

} // namespace lantern
