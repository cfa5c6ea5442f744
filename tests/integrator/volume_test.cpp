// Attenuation inside transmissive objects (glTF KHR_materials_volume, JSON glass
// attenuation_color / attenuation_distance): a glass cube of IOR 1 (no refraction, no
// Fresnel reflection) in front of a uniform background of 1 lets through exactly
// exp(-sigma d) = attenuation_color^(d / attenuation_distance) along a path of length d
// inside it, on both backends and for both integrators that trace through glass.
#include "render_support.h"
#include "support.h"

#include "scene/loader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace lantern;

namespace {

// A unit cube centred on the origin, seen head-on from 20 units away through a 3 degree
// field of view: the central pixels' rays cross it within 1e-5 of length 1.
Scene glass_cube(const std::string& integrator, const std::string& volume) {
    std::string faces;
    const char* quads[6] = {
        "[[-0.5,-0.5,-0.5],[-0.5,0.5,-0.5],[0.5,0.5,-0.5],[0.5,-0.5,-0.5]]",
        "[[-0.5,-0.5,0.5],[0.5,-0.5,0.5],[0.5,0.5,0.5],[-0.5,0.5,0.5]]",
        "[[-0.5,-0.5,-0.5],[-0.5,-0.5,0.5],[-0.5,0.5,0.5],[-0.5,0.5,-0.5]]",
        "[[0.5,-0.5,-0.5],[0.5,0.5,-0.5],[0.5,0.5,0.5],[0.5,-0.5,0.5]]",
        "[[-0.5,-0.5,-0.5],[0.5,-0.5,-0.5],[0.5,-0.5,0.5],[-0.5,-0.5,0.5]]",
        "[[-0.5,0.5,-0.5],[-0.5,0.5,0.5],[0.5,0.5,0.5],[0.5,0.5,-0.5]]"};
    for (int i = 0; i < 6; ++i)
        faces += std::string(i ? "," : "") + R"({"type": "quad", "material": "glass", "corners": )" +
                 quads[i] + "}";
    return load_scene_json(R"({
      "camera": {"position": [0, 0, -20], "look_at": [0, 0, 0], "fov": 3},
      "film": {"width": 8, "height": 8, "spp": 4},
      "integrator": {"type": ")" + integrator + R"(", "max_depth": 8},
      "background": [1, 1, 1],
      "materials": {"glass": {"type": "glass", "ior": 1)" + volume + R"(}},
      "shapes": [)" + faces + "]}",
                           "cube.json", "");
}

} // namespace

TEST_CASE("volume: a glass cube attenuates what crosses it by exp(-sigma d)") {
    const Backend backend = test::each_backend();
    for (const char* integrator : {"path", "whitted"}) {
        INFO(integrator);
        // attenuation_color after attenuation_distance 2: over the cube's length 1,
        // its square root.
        Image image = test::render_image(
            backend,
            glass_cube(integrator,
                       R"(, "attenuation_color": [0.25, 0.64, 1], "attenuation_distance": 2)"),
            4);
        const glm::vec3 centre = image.at(4, 4);
        INFO("centre pixel " << centre.x << " " << centre.y << " " << centre.z);
        CHECK(centre.x == Approx(0.5f).epsilon(1e-4));
        CHECK(centre.y == Approx(0.8f).epsilon(1e-4));
        CHECK(centre.z == Approx(1.0f).epsilon(1e-4));
        // Without a volume the cube is invisible.
        const glm::vec3 clear = test::render_image(backend, glass_cube(integrator, ""), 4).at(4, 4);
        CHECK(clear.x == Approx(1.0f).epsilon(1e-4));
    }
}
