// Small images made by the tests themselves: PNG bytes (through stb_image_write), files in a
// temp directory, and base64 for glTF data URIs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lantern::test {

// A PNG of width × height pixels with `channels` (1..4) 8-bit channels, row 0 first.
std::string png_bytes(int width, int height, int channels, const std::vector<uint8_t>& pixels);

std::string base64(const std::string& bytes);

// "data:image/png;base64,..." for a glTF image uri.
inline std::string png_data_uri(const std::string& png) {
    return "data:image/png;base64," + base64(png);
}

} // namespace lantern::test
