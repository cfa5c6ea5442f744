#include "io/metadata.h"

#include <charconv>

namespace lantern {

std::optional<int64_t> find_int(const ImageMetadata& meta, const std::string& key) {
    if (auto it = meta.ints.find(key); it != meta.ints.end()) return it->second;
    auto it = meta.strings.find(key);
    if (it == meta.strings.end() || it->second.empty()) return std::nullopt;
    const std::string& text = it->second;
    int64_t value = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    // A partly numeric string such as "12abc" is text, not an integer.
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

std::string frame_text(const ImageMetadata& meta) {
    const std::optional<int64_t> frame = find_int(meta, "lantern:frame");
    return frame ? "frame " + std::to_string(*frame) : "no frame";
}

} // namespace lantern
