// Bezier curves as tubes on both backends: the demo renders on the GPU as on Embree (both
// draw the same triangles, cut on the host: engine/geometry/curve_tessellation.h).
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

using namespace lantern;

TEST_CASE("curves: the demo renders on the GPU as on Embree", "[curves]") {
    // Measured on lavapipe, 48x36 at 4 spp: Whitted 1.9e-12 (the camera rays hit the same
    // triangles, t to 4.9e-7); path tracing 4.6e-5, means 2.1e-4 apart: the bounces part on
    // float rounding (GLSL against C++ maths) where a slightly different direction meets or
    // misses a hair 0.008 across (the helix alone: 6.3e-6). Not the loop limit (one sample
    // per pass gives the same).
    test::check_scene_file_agrees("scenes/geometry/curves.json", 48, 36, 4, {{"whitted", 1e-11}});
    test::check_scene_file_agrees_within("scenes/geometry/curves.json", 48, 36, 4, "path", 1e-4, 5e-4);
}
