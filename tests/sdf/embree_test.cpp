// SDF objects in the Embree reference: user geometry beside triangles, the nearest hit
// wins either way round, shadow rays stop at SDFs unless asked to pass them.
#include "cpu/embree_scene.h"
#include "render/flat_scene.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

using namespace lantern;

TEST_CASE("sdf embree: SDF and triangle geometry in one scene, nearest hit wins", "[sdf]") {
    Scene scene = load_scene_json(R"({
      "materials": {"m": {"type": "diffuse"}, "s": {"type": "mirror"}},
      "shapes": [{"type": "quad", "material": "m",
                  "corners": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]}],
      "sdf": [{"material": "s", "root": {"type": "sphere", "radius": 0.5,
                                         "transform": {"translate": [0, 0, 2]}}}]})",
                                  "mixed.json", "");
    FlatScene flat = flatten_scene(scene);
    REQUIRE(flat.triangle_count == 2);
    REQUIRE(flat.primitives.size() == 3);
    cpu::EmbreeScene embree(flat);
    float t, u, v;
    uint32_t prim;
    // From the front the quad hides the sphere; from behind the sphere hides the quad.
    REQUIRE(embree.closest({0, 0, -5}, {0, 0, 1}, 1e30f, t, prim, u, v));
    CHECK(prim < 2u);
    CHECK(t == Approx(5.0f));
    REQUIRE(embree.closest({0, 0, 5}, {0, 0, -1}, 1e30f, t, prim, u, v));
    CHECK(prim == 2u);
    CHECK(t == Approx(2.5f).margin(1e-3));
    CHECK(v == 1.0f); // the SDF's material index, mirror "s"
    // Beside the quad's plane, only the sphere is there.
    REQUIRE(embree.closest({3, 0, 2}, {-1, 0, 0}, 1e30f, t, prim, u, v));
    CHECK(prim == 2u);
    CHECK(t == Approx(2.5f).margin(1e-3));
    CHECK(embree.occluded({0, 0, 5}, {0, 0, -1}, 3.0f));
    CHECK_FALSE(embree.occluded({0, 0, 5}, {0, 0, -1}, 2.0f));
    CHECK_FALSE(embree.occluded_surfaces({0, 0, 5}, {0, 0, -1}, 3.0f));
    CHECK(embree.occluded_surfaces({0, 0, 5}, {0, 0, -1}, 6.0f)); // the quad
}
