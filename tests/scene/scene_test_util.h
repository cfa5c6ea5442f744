// Helpers for the scene tests: fixture paths and checks of the errors bad input must give.
#pragma once

#include "core/error.h"
#include "scene/loader.h"
#include "support.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <cstdint>
#include <string>

namespace lantern::test {

// Each component of `a` within `margin` of `b`'s.
inline void check_near(glm::vec3 a, glm::vec3 b, float margin = 1e-5f) {
    INFO("(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y << ", " << b.z
             << ")");
    CHECK(a.x == Approx(b.x).margin(margin));
    CHECK(a.y == Approx(b.y).margin(margin));
    CHECK(a.z == Approx(b.z).margin(margin));
}

inline std::string scene_fixture(const std::string& name) {
    return source_path("tests/data/scenes/" + name);
}

// Runs `load` and returns the InputError it must throw.
template <typename Load> InputError expect_input_error(Load&& load) {
    try {
        load();
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError, but loading succeeded");
    return InputError("unreachable");
}

// Scene JSON that must be rejected at `path`, `line`:`column`, with `message` in the text.
inline void check_scene_error(const std::string& text, const std::string& path, int line,
                              int column, const std::string& message) {
    INFO("scene: " << text);
    InputError e = expect_input_error([&] { load_scene_json(text, "bad.json", ""); });
    INFO("error: " << e.what());
    CHECK(e.file == "bad.json");
    CHECK(e.json_path == path);
    CHECK(e.line == line);
    CHECK(e.column == column);
    CHECK_THAT(e.what_is_wrong, Catch::Contains(message));
    // The one-line form users see carries everything.
    std::string where = "bad.json:" + std::to_string(line) + ":" + std::to_string(column) + ": ";
    CHECK_THAT(std::string(e.what()), Catch::StartsWith(where));
    if (!path.empty()) CHECK_THAT(std::string(e.what()), Catch::Contains("at " + path + ": "));
}

// The same, with the position given as the first occurrence of `at` in the text, which
// keeps the tests readable and free of hand-counted columns.
inline void check_scene_error_at(const std::string& text, const std::string& path,
                                 const std::string& at, const std::string& message) {
    size_t offset = text.find(at);
    REQUIRE(offset != std::string::npos);
    int line = 1, column = 1;
    for (size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    check_scene_error(text, path, line, column, message);
}

// A binary glTF: the 12-byte header, a JSON chunk and a BIN chunk, each padded to 4 bytes.
inline std::string make_glb(std::string json, std::string bin) {
    while (json.size() % 4) json += ' ';
    while (bin.size() % 4) bin += '\0';
    std::string out;
    auto u32 = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i) out += char((v >> (8 * i)) & 0xFF);
    };
    out += "glTF";
    u32(2);
    u32(uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    u32(uint32_t(json.size()));
    out += "JSON" + json;
    u32(uint32_t(bin.size()));
    out += std::string("BIN\0", 4) + bin;
    return out;
}

} // namespace lantern::test
