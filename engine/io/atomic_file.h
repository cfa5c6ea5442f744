// Outputs are replaced all at once or not at all: a crash, a full disk or a failing
// encoder must never leave a truncated file where a previous good render used to be.
#pragma once

#include <functional>
#include <string>

namespace lantern {

// Calls `writer` with a temporary path in the same directory as `final_path` (same
// filesystem, so the rename below is atomic), flushes that file to disk and renames it
// over `final_path`. If `writer` throws, or the file cannot be flushed or renamed, the
// temporary file is removed, `final_path` is left as it was and the exception propagates.
// A missing output directory is reported as an InputError naming that directory.
void write_atomically(const std::string& final_path,
                      const std::function<void(const std::string& temp_path)>& writer);

// The temporary path write_atomically uses next: "<dir>/<stem>.tmp-<pid>-<n><ext>",
// e.g. "out.tmp-123-0.exr". The extension stays last for libraries that pick a format
// from it; pid and counter keep concurrent writers (threads or processes) apart.
std::string temporary_path_for(const std::string& final_path);

} // namespace lantern
