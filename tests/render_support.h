// Rendering helpers for the tests that run once per backend and the GPU-vs-Embree tests:
// every render goes through the engine's registry (integrator/integrator.h), with the
// scene's own integrator.
#pragma once

#include "core/render.h"
#include "integrator/integrator.h"
#include "io/image.h"
#include "scene/scene.h"
#include "shared/data/scene_data.h"

#include <functional>
#include <string>
#include <vector>

namespace lantern::test {

// Both backends, one after the other: a test that calls this runs its body once per backend
// (a Catch2 generator), with the backend's name in every failure message.
Backend each_backend();
// The Vulkan context for `backend` (the tests' shared one), or null for Embree.
vk::Context* context_for(Backend backend);

// A scene file of the source tree at size×size pixels with `photons` photons per pass,
// rendered by the photon mapper.
Scene load_photon_scene(const std::string& relative, uint32_t photons, uint32_t size);

// scenes/materials-showcase.json at size×size pixels, with every analytic sphere removed
// and handed to `replace`, which adds what stands in for it (an SDF object, a CSG shape).
Scene showcase_with_spheres_replaced(uint32_t size,
                                     const std::function<void(Scene&, const Sphere&)>& replace);

// What stands in for a sphere there: the same SDF sphere (an SDF object of one node), or a
// CSG shape whose one solid is the sphere, of the sphere's material (the shape's own
// material is `shape_material`, the sphere's when negative).
void add_sdf_sphere(Scene& scene, const Sphere& sphere);
void add_csg_sphere(Scene& scene, const Sphere& sphere, int shape_material = -1);

// `scene` rendered by its integrator (scene.integrator) on `backend`: spp samples from
// sample_offset, the whole frame.
RenderOutput render(Backend backend, const Scene& scene, uint32_t spp, uint32_t sample_offset = 0);
Image render_image(Backend backend, const Scene& scene, uint32_t spp, uint32_t sample_offset = 0);

// The GPU's image against Embree's: a relative MSE of at most max_rel_mse (the backends
// agree to about 1e-11 where no ray is decided differently) and each channel's mean within
// max_mean_rel of Embree's (relative), so that a uniform bias on one backend fails however
// noisy the image. `why` says what failed (or the figures, when nothing did).
struct Agreement {
    bool ok = false;
    double relative_mse = 0.0;
    std::string why;
};
Agreement backends_agree(const Image& gpu, const Image& embree, double max_rel_mse = 1e-6,
                         double max_mean_rel = 1e-4);

// A scene file of the source tree (`relative`) at width × height, rendered by each named
// integrator on both backends with `spp` samples: each pair must agree within its relative
// MSE limit (and means within 1e-6 relative), and Embree's image must not be dark (mean
// green > 0.05). For the demos of the geometry shapes.
void check_scene_file_agrees(const std::string& relative, uint32_t width, uint32_t height, uint32_t spp,
                             const std::vector<std::pair<std::string, double>>& integrators);
// One integrator, with its own limits on the relative MSE and on the means' relative
// difference (for images whose paths part on rounding); Embree's image must not be dark.
void check_scene_file_agrees_within(const std::string& relative, uint32_t width, uint32_t height,
                                    uint32_t spp, const std::string& integrator,
                                    double max_rel_mse, double max_mean_rel);

// The pixels whose camera ray met a surface: 1 where the first-hit depth layer ("Z") of a
// path-traced render is finite and positive.
std::vector<uint8_t> surface_mask(const RenderOutput& out);
// The same mask for any integrator: the Z layer of a one-sample path-traced render of
// `scene` (the same camera rays) by Embree.
std::vector<uint8_t> surface_mask(const Scene& scene);
// Mean of the luminance-free average (r + g + b) / 3 over the pixels of `mask`.
double masked_mean(const Image& image, const std::vector<uint8_t>& mask);

struct HitAgreement {
    size_t rays = 0;
    size_t same_prim = 0;      // both missed, or both hit the same primitive
    size_t hits = 0;           // rays that hit on both sides
    double max_rel_t_error = 0; // over rays that hit the same primitive
    double same_fraction() const { return rays ? double(same_prim) / double(rays) : 0.0; }
};

// Primary rays through pixel centres, traced on the GPU and by Embree.
HitAgreement compare_primary_hits(const Scene& scene);

} // namespace lantern::test

#define CHECK_BACKENDS_AGREE(...)                                                          \
    do {                                                                                   \
        const lantern::test::Agreement agreement_ = lantern::test::backends_agree(__VA_ARGS__); \
        INFO(agreement_.why);                                                              \
        CHECK(agreement_.ok);                                                              \
    } while (0)
