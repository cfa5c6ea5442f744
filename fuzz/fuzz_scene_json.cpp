// Fuzzes the JSON scene parser and schema readers: any input must give a Scene or an
// InputError — never a crash, a hang, an out-of-bounds access or another exception.
// Accepted scenes are flattened too, since a value that passes validation but breaks the
// arrays the renderers trace is a bug of the same kind, and their Bezier patches, NURBS,
// Bezier curves and implicit surfaces are tessellated (in C++, as for Embree; implicit ones
// cut down to 16 balls and 32 cells across, curves to 16 per shape and 16 segments per
// cubic, to keep each execution short).
#include "core/error.h"
#include "geometry/bezier_tessellation.h"
#include "geometry/curve_tessellation.h"
#include "geometry/implicit_polygonise.h"
#include "geometry/nurbs_tessellation.h"
#include "render/flat_scene.h"
#include "scene/loader.h"

#include "fuzz_support.h"

#include <cstddef>
#include <algorithm>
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
        for (const lantern::NurbsSurface& surface : scene.nurbs_surfaces)
            lantern::tessellate_nurbs_on_cpu(
                surface, lantern::plan_nurbs(surface, scene.camera, scene.film, scene.source));
        // Implicit shapes cost balls × cells: only small ones, so that every execution stays
        // well inside the time limit (a legitimate large one takes seconds).
        // Curves likewise: at most 16 of a shape, at most 16 segments per cubic.
        for (lantern::BezierCurveSet set : scene.bezier_curves) {
            if (set.curves.size() > 16) set.curves.resize(16);
            set.tessellation.segments = std::min(set.tessellation.segments, 16u);
            set.tessellation.max_segments = std::min(set.tessellation.max_segments, 16u);
            lantern::tessellate_curves(set, scene.camera, scene.film, scene.source);
        }
        for (lantern::ImplicitSurface surface : scene.implicit_surfaces) {
            if (surface.balls.size() > 16) surface.balls.resize(16);
            surface.resolution = std::min(surface.resolution, 32u);
            lantern::polygonise_on_cpu(surface, lantern::plan_implicit(surface), scene.source);
        }
    } catch (const lantern::InputError&) {
        // The expected way to refuse bad input.
    }
    return 0;
}
