// Errors about what the user gave us (a scene file, a model, a command-line value). They
// carry the place they refer to so that every message can name the file, the JSON path and
// the line:column. The CLI turns them into exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace lantern {

struct InputError : std::runtime_error {
    std::string file;      // may be empty (command-line values)
    std::string json_path; // like "shapes[3].material", may be empty
    int line = 0;          // 1-based; 0 when unknown
    int column = 0;        // 1-based; 0 when unknown
    std::string what_is_wrong;

    InputError(std::string file, std::string json_path, int line, int column, std::string message);
    explicit InputError(std::string message) : InputError("", "", 0, 0, std::move(message)) {}
};

// "file:line:col: at json_path: message" with the parts that are known.
std::string format_input_error(const std::string& file, const std::string& json_path, int line,
                               int column, const std::string& message);

// Errors from the GPU or the platform (device lost, out of memory, missing driver).
struct DeviceError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace lantern
