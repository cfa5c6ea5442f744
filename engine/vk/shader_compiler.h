// Load-time compilation of the kernels with the glslang library, for kernels whose source
// depends on the scene (the SDF distance functions a scene file defines). Sources come from
// the shaders/ tree embedded at build time (vk/embedded_shaders.h), so `lantern` needs no
// files beside it; `files` replace or add files by path, which is how generated code enters.
// The options match the build-time compile (glslangValidator -V --target-env vulkan1.1), so
// a kernel compiled here without replacements is the kernel embedded as SPIR-V.
//
// Results are cached by a hash of the embedded tree, the kernel path and the replaced files:
// in memory for the process (the 64 most recent) and on disk in $LANTERN_SHADER_CACHE, else
// $XDG_CACHE_HOME/lantern/spirv, else $HOME/.cache/lantern/spirv ("off" disables the disk
// cache; a cache directory that cannot be written is skipped silently).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lantern::vk {

struct ShaderFile {
    std::string path; // as #include names it, e.g. "generated/sdf_scene.glsl"
    std::string text;
};

// Compiles kernel_path (relative to shaders/, e.g. "kernels/pathtrace.comp"). Throws
// std::runtime_error with glslang's log (file names and lines) when it does not compile.
// With `optimize`, SPIRV-Tools' performance passes run on glslang's output (kept
// unoptimised when they fail): glslang leaves the code behind compile-time-false branches
// in, and lavapipe spends seconds of its pipeline creation removing it (a wavefront shading
// kernel: 245 KB of SPIR-V, 1.4 s; optimised, 51 KB, 0.06 s). The passes take seconds
// themselves, and the result is cached like the rest.
std::vector<uint32_t> compile_kernel(const std::string& kernel_path,
                                     const std::vector<ShaderFile>& files = {},
                                     bool optimize = false);

// What compile_kernel did since the process started (for tests and --verbose output).
struct ShaderCompilerStats {
    uint32_t compiled = 0;    // by glslang
    uint32_t memory_hits = 0; // from the in-process cache
    uint32_t disk_hits = 0;   // from the on-disk cache
    uint32_t optimized = 0;   // of those compiled, optimised by SPIRV-Tools
};
ShaderCompilerStats shader_compiler_stats();

// The on-disk cache directory compile_kernel uses now ("" when disabled).
std::string shader_cache_directory();

// Lantern's cache directory for `kind` ("spirv": compile_kernel's; "pipelines": the
// Vulkan pipeline caches of vk::Context): $LANTERN_SHADER_CACHE (off: none; a directory:
// the SPIR-V there, the rest below it), else $XDG_CACHE_HOME/lantern/KIND, else
// ~/.cache/lantern/KIND; "" when disabled.
std::string cache_directory(const std::string& kind);

// Writes `bytes` to `file` in `dir` (created) beside its final name and renames it over
// that, so that a reader never sees half a file; false when it could not.
bool write_cache_file(const std::string& dir, const std::string& file, const void* data,
                      size_t bytes);

} // namespace lantern::vk
