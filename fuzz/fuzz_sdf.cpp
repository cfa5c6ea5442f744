// Fuzzes SDF node trees from the scene file through code generation and the shader
// compiler: the input is a JSON scene (seeded with the SDF scenes); a scene the readers
// accept and that has SDF objects is flattened, its GLSL generated (engine/sdf/codegen.cpp)
// and compiled by glslang with kernels/sdf_eval.comp, which calls every function the
// generated file defines. Any input must give an InputError or a kernel that compiles: an
// accepted tree whose generated code glslang refuses is a code generation bug, and aborts
// with the compiler's log so that libFuzzer keeps the input. Hangs (libFuzzer's -timeout) and
// memory beyond -rss_limit_mb are bugs too; the reader's node limit (max_sdf_nodes) is what
// keeps the compile short.
// With LANTERN_FUZZ_VERBOSE set, each input's InputError, or "compiled N objects", is printed.
#include "core/error.h"
#include "render/flat_scene.h"
#include "scene/loader.h"
#include "sdf/codegen.h"
#include "vk/shader_compiler.h"

#include "fuzz_support.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const bool verbose = std::getenv("LANTERN_FUZZ_VERBOSE") != nullptr;
    // Every input compiles afresh: the disk cache would only fill up with fuzz kernels.
    static const bool no_disk_cache = setenv("LANTERN_SHADER_CACHE", "off", 1) == 0;
    (void)no_disk_cache;
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::string glsl;
    size_t objects = 0;
    try {
        lantern::Scene scene =
            lantern::load_scene_json(text, "fuzz.json", "/nonexistent-lantern-fuzz-dir");
        lantern::FlatScene flat = lantern::flatten_scene(scene);
        objects = flat.sdf_objects.size();
        if (objects == 0) return 0;
        glsl = lantern::sdf::scene_glsl(flat.sdf_objects);
    } catch (const lantern::InputError& e) {
        if (verbose) std::fprintf(stderr, "fuzz_sdf: %s\n", e.what());
        return 0;
    }
    try {
        lantern::vk::compile_kernel("kernels/sdf_eval.comp",
                                    {{lantern::sdf::kGeneratedInclude, glsl}});
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "fuzz_sdf: the generated code does not compile:\n%s\n%s\n", e.what(),
                     glsl.c_str());
        std::abort();
    }
    if (verbose) std::fprintf(stderr, "fuzz_sdf: compiled %zu objects\n", objects);
    return 0;
}
