// Fuzzes the Bezier patch file reader (scene/bpt_file.h) and the tessellation of what it
// accepts (geometry/bezier_tessellation.h: the plan by the notes' flatness test and the
// shared cutting code), in each of its modes. Any input must give a mesh or an InputError;
// the plan's budget check (1 MiB here) bounds what a file can make it allocate.
#include "core/error.h"
#include "geometry/bezier_tessellation.h"
#include "scene/bpt_file.h"

#include "fuzz_support.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        lantern::BezierPatchSet set;
        set.name = "fuzz";
        set.control_points = lantern::parse_bpt(text, "fuzz.bpt");
        lantern::Camera camera;
        camera.position = glm::vec3(0.0f, 0.0f, -5.0f);
        const lantern::Film film;
        for (lantern::TessellationMode mode :
             {lantern::TessellationMode::segments, lantern::TessellationMode::world,
              lantern::TessellationMode::pixels}) {
            set.tessellation.mode = mode;
            set.tessellation.segments = 3;
            set.tessellation.tolerance = mode == lantern::TessellationMode::world ? 0.05f : 1.0f;
            set.tessellation.max_segments = 16;
            const lantern::TessellationPlan plan =
                lantern::plan_tessellation(set, camera, film, "fuzz.bpt");
            lantern::tessellate_on_cpu(set, plan);
        }
    } catch (const lantern::InputError&) {
        // The expected way to refuse bad input.
    }
    return 0;
}
