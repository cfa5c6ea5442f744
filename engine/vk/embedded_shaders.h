// The GLSL sources of shaders/ embedded in the binary at build time
// (cmake/embed_shader_sources.cmake), for the load-time compiler.
#pragma once

#include <cstddef>

namespace lantern::vk {

struct EmbeddedShaderFile {
    const char* path; // relative to shaders/, as #include names it: "shared/math/rng.h"
    const char* text;
};

extern const EmbeddedShaderFile embedded_shader_files[];
extern const size_t embedded_shader_file_count;
extern const char* const embedded_shader_tree_hash; // SHA-256 of every path and text

} // namespace lantern::vk
