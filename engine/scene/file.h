// Small file-system helpers shared by the scene and glTF readers.
#pragma once

#include <string>

namespace lantern {

// The whole file as bytes; InputError(path, "cannot open file (...)") when it cannot be
// read, so that a missing or unreadable file is reported like any other input problem.
std::string read_whole_file(const std::string& path);

// The extension in lower case, with its dot (".glb"); "" when there is none.
std::string lowercase_extension(const std::string& path);

} // namespace lantern
