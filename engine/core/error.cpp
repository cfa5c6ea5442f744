#include "core/error.h"

namespace lantern {

std::string format_input_error(const std::string& file, const std::string& json_path, int line,
                               int column, const std::string& message) {
    std::string out;
    if (!file.empty()) {
        out += file;
        if (line > 0) out += ":" + std::to_string(line) + ":" + std::to_string(column);
        out += ": ";
    }
    if (!json_path.empty()) out += "at " + json_path + ": ";
    out += message;
    return out;
}

InputError::InputError(std::string file_, std::string json_path_, int line_, int column_,
                       std::string message)
    : std::runtime_error(format_input_error(file_, json_path_, line_, column_, message)),
      file(std::move(file_)), json_path(std::move(json_path_)), line(line_), column(column_),
      what_is_wrong(std::move(message)) {}

} // namespace lantern
