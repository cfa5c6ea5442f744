// Subdivision surfaces (scene/subdivision.h, refined when the scene loads) on the GPU: the
// demo renders as on Embree.
#include "gpu_support.h"
#include "render_support.h"
#include "support.h"

#include "io/compare.h"
#include "scene/loader.h"

using namespace lantern;

TEST_CASE("subdivision: the demo renders on the GPU as on Embree", "[subdivision]") {
    // Measured: relative MSE 3.3e-10 (path: a few paths part on rounding), 4.5e-14 (whitted).
    test::check_scene_file_agrees("scenes/geometry/subdivision.json", 48, 36, 4, {{"path", 1e-9}, {"whitted", 1e-9}});
}
