// Fuzzes the mesh-file readers — Wavefront OBJ and MTL (tinyobjloader), PLY (ASCII and
// binary) and STL (ASCII and binary) with our own readers, and our checks and ear clipping
// (scene/mesh_file.h) — by the entry point `lantern render model.ply` uses, then flattens
// the scene. Any input must give a scene or an InputError. The file name's extension
// follows the input's first bytes, as a user's file would be named: "ply" is PLY, "solid" or
// a binary STL whose triangle count matches its size is STL, anything else OBJ. An OBJ
// input is written as input.mtl too, so that one that says `mtllib input.mtl` is its own
// material library (the OBJ reader skips MTL lines and the MTL reader OBJ lines). With
// LANTERN_FUZZ_VERBOSE set, each input's InputError (or "ok") is printed.
#include "core/error.h"
#include "render/flat_scene.h"
#include "scene/loader.h"

#include <unistd.h>

#include "fuzz_support.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

const char* extension_of(const uint8_t* data, size_t size) {
    if (size >= 3 && std::memcmp(data, "ply", 3) == 0) return ".ply";
    if (size >= 5 && std::memcmp(data, "solid", 5) == 0) return ".stl";
    if (size >= 84) {
        uint32_t count;
        std::memcpy(&count, data + 80, 4);
        if (84 + uint64_t(count) * 50 == size) return ".stl";
    }
    return ".obj";
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const lantern::fuzz::ScratchDir dir("mesh");
    const std::string path = (dir.path() / (std::string("input") + extension_of(data, size))).string();
    if (!lantern::fuzz::write_input(path, data, size)) return 0;
    const std::string mtl = (dir.path() / "input.mtl").string();
    const bool obj = path.size() > 4 && path.compare(path.size() - 4, 4, ".obj") == 0;
    if (obj && !lantern::fuzz::write_input(mtl, data, size)) return 0;
    const bool verbose = std::getenv("LANTERN_FUZZ_VERBOSE") != nullptr;
    try {
        std::vector<std::string> warnings; // collected, not printed
        lantern::Scene scene = lantern::load_model_scene(path, &warnings);
        lantern::flatten_scene(scene);
        if (verbose) std::fprintf(stderr, "fuzz_mesh: ok\n");
    } catch (const lantern::InputError& e) {
        if (verbose) std::fprintf(stderr, "fuzz_mesh: %s\n", e.what());
    }
    std::remove(path.c_str());
    if (obj) std::remove(mtl.c_str());
    return 0;
}
