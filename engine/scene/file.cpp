#include "scene/file.h"

#include "core/error.h"
#include "core/memory_budget.h"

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
    // The size first, so that the file is read in one piece and a file larger than the
    // memory budget is refused before it is read (a pipe or device reads as 0 and is read
    // as a stream instead).
    const uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > 0) {
        check_memory_budget(size, "reading the file", path);
        std::string bytes(size_t(size), '\0');
        in.read(bytes.data(), std::streamsize(size));
        if (in.bad() || size_t(in.gcount()) != bytes.size())
            throw InputError(path, "", 0, 0, "cannot open file (read error)");
        return bytes;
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
