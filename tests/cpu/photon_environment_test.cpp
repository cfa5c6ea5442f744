// The environment as a photon light (engine/render/photon_setup.h, shared/integrators/photon_trace.h):
// a convex white sphere under a uniform sky, constant or as a map, has L = 1 (the gather's
// direct sky term alone: nothing it reflects comes back), and an open box under a sky,
// whose inside is lit mostly by light bounced off its walls (the global map's photons that
// came from the sky), matches the path tracer.
#include "support.h"

#include "cpu/path_tracer.h"
#include "cpu/photon_mapper.h"
#include "io/compare.h"
#include "io/exr.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

#include <string>

using namespace lantern;

namespace {

Image render_photon(const Scene& scene, uint32_t passes) {
    cpu::PreparedScene mapper_scene(scene);
    cpu::PhotonMapper mapper(mapper_scene);
    RenderOptions o;
    o.spp = passes;
    return mapper.render(o);
}

std::string constant_sky_map(const std::string& dir) {
    Image env = make_image(32, 16);
    for (uint32_t y = 0; y < env.height; ++y)
        for (uint32_t x = 0; x < env.width; ++x) env.set(x, y, glm::vec3(1.0f));
    const std::string path = dir + "/sky.exr";
    write_exr(path, env, {}, ImageMetadata{});
    return path;
}

} // namespace

TEST_CASE("photon mapping (Embree): a white sphere under a uniform sky, constant or a map, has L = 1") {
    const std::string dir = test::temp_dir("photon-sky");
    for (const std::string sky :
         {std::string(R"("background": [1, 1, 1])"),
          R"("environment": { "file": ")" + constant_sky_map(dir) + R"(" })"}) {
        const std::string json = R"({
          "camera": { "position": [0, 0, -3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40 },
          "film": { "width": 16, "height": 16, "spp": 8, "seed": 3 },
          "integrator": { "type": "photon", "photons": 20000, "max_depth": 16 },
          )" + sky + R"(,
          "materials": { "white": { "type": "diffuse", "albedo": [1, 1, 1] } },
          "shapes": [ { "type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "white" } ]
        })";
        Scene scene = load_scene_json(json, "sky.json", ".");
        glm::dvec3 m = mean_rgb(render_photon(scene, 16));
        INFO(sky << ": mean " << m.x << " " << m.y << " " << m.z);
        CHECK(std::abs(m.x - 1.0) < 0.02);
        CHECK(std::abs(m.z - 1.0) < 0.02);
    }
}

TEST_CASE("photon mapping (Embree): an open box under a sky matches the path tracer") {
    // tests/data/scenes/open-box-sky.json: the floor of a deep open box, lit by the sky
    // mostly by way of the walls (the global map's photons from the sky). Without the sky's
    // photons the floor rendered at 0.046 where the path tracer gives 0.256.
    Scene scene = load_scene_file(test::source_path("tests/data/scenes/open-box-sky.json"));
    const glm::dvec3 photon = mean_rgb(render_photon(scene, 16));
    cpu::PreparedScene tracer_scene(scene);
    cpu::PathTracer tracer(tracer_scene);
    RenderOptions o;
    o.spp = 512;
    const glm::dvec3 path = mean_rgb(tracer.render(o));
    INFO("photon " << photon.x << " " << photon.z << ", path " << path.x << " " << path.z);
    CHECK(path.x > 0.1);
    CHECK(std::abs(photon.x - path.x) < 0.03 * path.x);
    CHECK(std::abs(photon.z - path.z) < 0.03 * path.z);
}

TEST_CASE("photon mapping (Embree): the white furnace renders L = 1 within 1%") {
    // scenes/furnace/white-furnace.json: albedo-1 objects that shadow each other under a sky
    // of radiance 1; what one hides of the sky the others' photons bring back.
    Scene scene = load_scene_file(test::source_path("scenes/furnace/white-furnace.json"));
    scene.film.width = scene.film.height = 16;
    scene.photon.photons = 20000;
    const glm::dvec3 m = mean_rgb(render_photon(scene, 8));
    INFO("mean " << m.x << " " << m.y << " " << m.z);
    CHECK(std::abs(m.x - 1.0) < 0.01);
    CHECK(std::abs(m.z - 1.0) < 0.01);
}
