// The radiosity Cornell box against the path tracer (diffuse transport, all bounces), on
// the Embree reference: the images' means agree.
#include "integrator/integrator.h"
#include "cpu/path_tracer.h"
#include "cpu/radiosity.h"
#include "io/compare.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

using namespace lantern;

TEST_CASE(
    "radiosity Cornell box: image mean within 3 % of the path tracer's, Gouraud or gathered") {
    Scene scene = builtin_cornell_box();
    scene.film.width = scene.film.height = 48;
    scene.max_depth = 64; // radiosity has every bounce; Russian roulette keeps this cheap
    scene.radiosity.patch_size = 240.0f;
    scene.radiosity.samples = 8;
    scene.radiosity.adaptive = false;
    RenderOptions o;
    o.spp = 4;
    cpu::PreparedScene radiosity_scene(scene);
    cpu::Radiosity radiosity(radiosity_scene);
    Image r = radiosity.render(o);
    const auto& stats = radiosity.solve().stats;
    CHECK(stats.converged);
    o.spp = 64;
    PreparedScene path_scene(scene, Backend::embree);
    Image p = make_integrator("path", path_scene)->render(o).beauty;
    glm::dvec3 mr = mean_rgb(r), mp = mean_rgb(p);
    INFO("radiosity " << mr.x << " " << mr.y << " " << mr.z << " (" << stats.elements
                      << " patches), path tracer " << mp.x << " " << mp.y << " " << mp.z);
    for (int c = 0; c < 3; ++c)
        CHECK(std::abs(mr[c] - mp[c]) <= 0.03 * mp[c]);

    // The solution as the diffuse cache of a final gather: one bounce of path tracing into
    // it, so the same transport (with the cache's error one bounce further away).
    scene.radiosity.final_gather = true;
    cpu::PreparedScene gathered_scene(scene);
    cpu::Radiosity gathered(gathered_scene);
    o.spp = 512;
    glm::dvec3 mg = mean_rgb(gathered.render(o));
    INFO("final gather " << mg.x << " " << mg.y << " " << mg.z);
    for (int c = 0; c < 3; ++c)
        CHECK(std::abs(mg[c] - mp[c]) <= 0.03 * mp[c]);
}
