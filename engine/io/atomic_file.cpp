#include "io/atomic_file.h"

#include "core/error.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#ifdef _WIN32
#include <process.h>
#else
#include <fcntl.h>
#include <unistd.h>
#endif

namespace fs = std::filesystem;

namespace lantern {
namespace {

long process_id() {
#ifdef _WIN32
    return long(_getpid());
#else
    return long(getpid());
#endif
}

// Without this a power loss shortly after the rename can leave a zero-length file on
// filesystems that reorder data and metadata writes, which is exactly the clobbering we
// promise to avoid.
void flush_to_disk(const std::string& path) {
#ifndef _WIN32
    int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) {
        throw std::runtime_error("cannot open " + path + " to flush it: " + std::strerror(errno));
    }
    int rc = ::fsync(fd);
    int fsync_errno = errno;
    ::close(fd);
    if (rc != 0) {
        throw std::runtime_error("cannot flush " + path + " to disk: " + std::strerror(fsync_errno));
    }
#else
    (void)path;
#endif
}

void check_output_directory(const std::string& final_path) {
    fs::path path(final_path);
    if (path.filename().empty()) {
        throw InputError(final_path, "", 0, 0, "output path names a directory, not a file");
    }
    fs::path dir = path.parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (fs::is_directory(dir, ec)) return;
    if (fs::exists(dir, ec)) {
        throw InputError(final_path, "", 0, 0,
                         "output directory '" + dir.string() + "' is not a directory");
    }
    throw InputError(final_path, "", 0, 0,
                     "output directory '" + dir.string() + "' does not exist");
}

void remove_quietly(const std::string& path) {
    std::error_code ignored;
    fs::remove(path, ignored);
}

} // namespace

std::string temporary_path_for(const std::string& final_path) {
    static std::atomic<unsigned long> counter{0};
    fs::path path(final_path);
    std::string name = path.stem().string() + ".tmp-" + std::to_string(process_id()) + "-" +
                       std::to_string(counter++) + path.extension().string();
    return (path.parent_path() / name).string();
}

void write_atomically(const std::string& final_path,
                      const std::function<void(const std::string& temp_path)>& writer) {
    check_output_directory(final_path);
    const std::string temp_path = temporary_path_for(final_path);
    try {
        writer(temp_path);
        std::error_code ec;
        if (!fs::is_regular_file(temp_path, ec)) {
            throw std::runtime_error("writing " + final_path + " produced no file");
        }
        flush_to_disk(temp_path);
        fs::rename(temp_path, final_path, ec);
        if (ec) {
            throw std::runtime_error("cannot move " + temp_path + " to " + final_path + ": " +
                                     ec.message());
        }
    } catch (...) {
        remove_quietly(temp_path);
        throw;
    }
}

} // namespace lantern
