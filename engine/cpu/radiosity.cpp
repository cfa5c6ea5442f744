#include "cpu/radiosity.h"
#include "cpu/scene_context.h"

#include "shared/math/camera.h"
#include "shared/data/radiosity_data.h"
#include "shared/math/rng.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

#include <tbb/parallel_for.h>

#include <chrono>

namespace lantern::cpu {

using namespace shader;

namespace {

// The C++ context of the shared display (see shared/integrators/radiosity_display.h).
struct DisplayContext : EmbreeQueries {
    FrameParams frame;
    const GpuPrimitive* primitives;
    const GpuMaterial* materials;
    const uint32_t* patch_roots;
    const GpuPatchNode* patch_nodes;
    const GpuElementShading* element_shading;
    const vec4* vertex_radiance;

    GpuPrimitive traced_primitive(uint32_t i) const { return primitives[i]; }

#include "shared/integrators/patch_lookup.h"
#include "shared/integrators/radiosity_display.h"
};

} // namespace

Radiosity::Radiosity(const PreparedScene& scene) : scene_(scene), frame_(scene.frame()) {
    form_factors_ = std::make_unique<RadiosityFormFactors>(
        scene.embree(), scene.flat(), scene.scene().radiosity, scene.scene().film.seed);
}

Radiosity::~Radiosity() = default;

const radiosity::RadiositySolution& Radiosity::solve() {
    if (!solution_) solution_ = radiosity::solve_radiosity(scene_.scene(), scene_.flat(), *form_factors_);
    return *solution_;
}

Image Radiosity::render(const RenderOptions& options, RenderStats* stats, ExactFilm* film) {
    auto t0 = std::chrono::steady_clock::now();
    const radiosity::RadiositySolution& sol = solve();
    std::vector<GpuPatchNode> nodes = radiosity::gpu_patch_nodes(sol.mesh);
    const DisplayContext ctx{{&scene_.embree()},
                             frame_,
                             scene_.flat().primitives.data(),
                             scene_.flat().materials.data(),
                             sol.mesh.root_node_of_prim.data(),
                             nodes.data(),
                             sol.shading.elements.data(),
                             sol.shading.vertex_radiance.data()};
    const uint32_t mode = scene_.scene().radiosity.final_gather ? DISPLAY_FINAL_GATHER : DISPLAY_GOURAUD;
    const uint32_t w = frame_.width, h = frame_.height;
    const PixelRect window = resolve_crop(options, w, h);
    ExactFilm sums = make_film(FilmKind::radiance, window.width, window.height);
    RenderStats local;
    local.window = window;
    run_passes(
        options, w, h,
        [&](uint32_t begin, uint32_t count, uint32_t) {
            tbb::parallel_for(tbb::blocked_range<uint32_t>(0, window.height),
                              [&](const tbb::blocked_range<uint32_t>& rows) {
                                  DisplayContext c = ctx;
                                  for (uint32_t y = rows.begin(); y != rows.end(); ++y)
                                      for (uint32_t x = 0; x < window.width; ++x) {
                                          i64vec2 pass[PATH_SUM_BEAUTY];
                                          c.radiosity_pixel_sums(window.x + x, window.y + y,
                                                                 begin, count, mode, pass[0],
                                                                 pass[1], pass[2]);
                                          pass[PATH_SUM_COUNT] = exact_from_count(count);
                                          glm::i64vec2* pixel =
                                              sums.sums.data() + (size_t(y) * window.width + x) *
                                                                     PATH_SUM_BEAUTY;
                                          for (uint32_t k = 0; k < PATH_SUM_BEAUTY; ++k)
                                              pixel[k] = exact_add(pixel[k], pass[k]);
                                      }
                              });
        },
        local);
    Image image = develop(sums).beauty;
    if (film) *film = std::move(sums);
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    return image;
}

} // namespace lantern::cpu
