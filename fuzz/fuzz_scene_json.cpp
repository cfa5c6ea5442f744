// Fuzzes the JSON scene parser and schema readers: any input must give a Scene or an
// InputError — never a crash, a hang, an out-of-bounds access or another exception.
// Accepted scenes are flattened too, since a value that passes validation but breaks the
// arrays the renderers trace is a bug of the same kind, and their Bezier patches are
// tessellated (in C++, as for Embree).
#include "core/error.h"
#include "geometry/bezier_tessellation.h"
#include "render/flat_scene.h"
#include "scene/loader.h"

#include "fuzz_support.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        // Model files named by the input resolve inside a directory that does not exist.
        lantern::Scene scene =
            lantern::load_scene_json(text, "fuzz.json", "/nonexistent-lantern-fuzz-dir");
        lantern::flatten_scene(scene);
        for (const lantern::BezierPatchSet& set : scene.bezier_patches)
            lantern::tessellate_on_cpu(
                set, lantern::plan_tessellation(set, scene.camera, scene.film, scene.source));
    } catch (const lantern::InputError&) {
        // The expected way to refuse bad input.
    }
    return 0;
}
