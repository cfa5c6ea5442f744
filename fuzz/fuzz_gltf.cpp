// Fuzzes glTF import (tinygltf plus our accessor and node checks) through the same entry
// point `lantern render model.glb` uses. Any input must give a Scene or an InputError. The
// input is written to a file because the importer reads files (and resolves external
// buffers beside them). With LANTERN_FUZZ_VERBOSE set, each input's InputError (or "ok") is
// printed, to check what a seed reaches.
#include "core/error.h"
#include "render/flat_scene.h"
#include "scene/loader.h"

#include <unistd.h>

#include "fuzz_support.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

const std::string& input_path() {
    static const lantern::fuzz::ScratchDir dir("gltf");
    static const std::string path = (dir.path() / "input.gltf").string();
    return path;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string& path = input_path();
    if (!lantern::fuzz::write_input(path, data, size)) return 0;
    try {
        // Collected, not printed: a warning per input would fill the log and slow the run.
        std::vector<std::string> warnings;
        lantern::Scene scene = lantern::load_model_scene(path, &warnings);
        lantern::flatten_scene(scene);
        if (std::getenv("LANTERN_FUZZ_VERBOSE")) std::fprintf(stderr, "fuzz_gltf: ok\n");
    } catch (const lantern::InputError& e) {
        if (std::getenv("LANTERN_FUZZ_VERBOSE")) std::fprintf(stderr, "fuzz_gltf: %s\n", e.what());
    }
    return 0;
}
