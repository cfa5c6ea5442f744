#include "cpu/photon_mapper.h"

#include "cpu/scene_context.h"
#include "shared/math/bsdf.h"
#include "shared/math/camera.h"
#include "shared/math/noise.h"
#include "shared/data/photon_grid.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/rng.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>

namespace lantern::cpu {

using namespace shader;

namespace {

// Photons per task of the parallel trace; each task keeps its photons apart so that the
// maps come out in photon order whatever the threads do.
constexpr uint32_t kPhotonBlock = 1024;

// The C++ context of shared/integrators/photon_trace.h: the scene, the photon lights, and where one
// task's stored photons go.
struct TraceContext : SceneContext {
    const GpuPhotonLight* photon_lights = nullptr;
    std::vector<GpuPhoton>* out[2] = {nullptr, nullptr};

    void store_photon(uint map, GpuPhoton p) { out[map]->push_back(p); }

#include "shared/integrators/texture_eval.h"
#include "shared/integrators/environment.h"
#include "shared/integrators/path_integrator.h"
#include "shared/integrators/photon_trace.h"
};

// The C++ context of shared/integrators/photon_gather.h: the scene and the two grids.
struct GatherContext : SceneContext {
    const GpuPhoton* photons[2] = {nullptr, nullptr};
    const uint32_t* cells[2] = {nullptr, nullptr};
    const uint32_t* index[2] = {nullptr, nullptr};

    uint photon_cell_begin(uint map, uint entry) const { return cells[map][entry]; }
    uint photon_cell_end(uint map, uint entry) const { return cells[map][entry + 1u]; }
    GpuPhoton photon_at(uint map, uint i) const { return photons[map][index[map][i]]; }

#include "shared/integrators/texture_eval.h"
#include "shared/integrators/environment.h"
#include "shared/integrators/path_integrator.h"
#include "shared/integrators/photon_gather.h"
};

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

PhotonGrid build_photon_grid(const std::vector<GpuPhoton>& photons, float cell_size) {
    PhotonGrid g;
    g.table_size = photon_table_size(uint32_t(photons.size()));
    g.cell_size = cell_size;
    g.cells.assign(g.table_size + 1, 0);
    std::vector<uint32_t> bucket(photons.size());
    for (size_t i = 0; i < photons.size(); ++i) {
        bucket[i] = photon_bucket(vec3(photons[i].position), cell_size, g.table_size);
        g.cells[bucket[i]]++;
    }
    uint32_t sum = 0;
    for (auto& c : g.cells) {
        uint32_t n = c;
        c = sum;
        sum += n;
    }
    std::vector<uint32_t> cursor(g.cells.begin(), g.cells.end() - 1);
    g.index.resize(photons.size());
    for (size_t i = 0; i < photons.size(); ++i)
        g.index[cursor[bucket[i]]++] = uint32_t(i);
    return g;
}

PhotonMapper::PhotonMapper(const PreparedScene& scene)
    : scene_(scene), frame_(scene.frame()),
      setup_(prepare_photons(scene.scene(), scene.flat(), scene.frame())) {}

PhotonMapper::~PhotonMapper() = default;

PhotonMaps PhotonMapper::trace(uint32_t pass) const {
    PhotonMaps maps;
    if (setup_.lights.empty()) return maps;
    maps.emitted = total_photon_power(setup_.lights);
    TraceContext base{scene_.context()};
    base.photon_lights = setup_.lights.data();
    PhotonParams params{};
    params.photons_per_pass = settings_.photons;
    params.pass = pass;
    params.light_count = uint32_t(setup_.lights.size());
    params.max_bounces = setup_.max_bounces;
    params.bounds = setup_.bounds;
    const uint32_t blocks = (settings_.photons + kPhotonBlock - 1) / kPhotonBlock;
    std::vector<std::vector<GpuPhoton>> global(blocks), caustic(blocks);
    tbb::parallel_for(uint32_t(0), blocks, [&](uint32_t b) {
        TraceContext ctx = base;
        ctx.out[PHOTON_MAP_GLOBAL] = &global[b];
        ctx.out[PHOTON_MAP_CAUSTIC] = &caustic[b];
        const uint32_t end = std::min(settings_.photons, (b + 1) * kPhotonBlock);
        for (uint32_t i = b * kPhotonBlock; i < end; ++i)
            ctx.trace_photon(params, i, frame_.seed);
    });
    for (uint32_t b = 0; b < blocks; ++b) {
        maps.global.insert(maps.global.end(), global[b].begin(), global[b].end());
        maps.caustic.insert(maps.caustic.end(), caustic[b].begin(), caustic[b].end());
    }
    return maps;
}

void PhotonMapper::trace_and_build(uint32_t pass, float radius, PhotonStats& stats) const {
    auto t0 = std::chrono::steady_clock::now();
    PhotonMaps maps = trace(pass);
    stats.trace_ms += ms_since(t0);
    stats.photons_traced += settings_.photons;
    stats.photons_stored += maps.global.size() + maps.caustic.size();
    t0 = std::chrono::steady_clock::now();
    const PhotonGrid grids[2] = {build_photon_grid(maps.global, 2.0f * radius),
                                 build_photon_grid(maps.caustic, 2.0f * radius)};
    stats.build_ms += ms_since(t0);
    (void)grids; // built to be timed
}

Image PhotonMapper::render(const RenderOptions& options, RenderStats* stats,
                           PhotonStats* photon_stats, ExactFilm* film) {
    auto t0 = std::chrono::steady_clock::now();
    const uint32_t w = frame_.width, h = frame_.height;
    const PixelRect window = resolve_crop(options, w, h);
    ExactFilm sums = make_film(FilmKind::radiance, window.width, window.height);
    RenderOptions plan = options;
    plan.samples_per_pass = 1; // every camera sample has its own photon pass, as on the GPU
    RenderStats local;
    local.window = window;
    PhotonStats ps;
    run_passes(
        plan, w, h,
        [&](uint32_t begin, uint32_t count, uint32_t) {
            for (uint32_t s = begin; s < begin + count; ++s) {
                const float radius = progressive_radius(setup_.radius0, settings_.alpha, s);
                auto tp = std::chrono::steady_clock::now();
                const PhotonMaps maps = trace(s);
                ps.trace_ms += ms_since(tp);
                ps.photons_traced += settings_.photons;
                ps.photons_stored += maps.global.size() + maps.caustic.size();
                tp = std::chrono::steady_clock::now();
                const PhotonGrid grid[2] = {build_photon_grid(maps.global, 2.0f * radius),
                                            build_photon_grid(maps.caustic, 2.0f * radius)};
                ps.build_ms += ms_since(tp);
                tp = std::chrono::steady_clock::now();
                GatherContext ctx{scene_.context()};
                const std::vector<GpuPhoton>* photons[2] = {&maps.global, &maps.caustic};
                GatherContext::PhotonLookup lookup[2];
                for (int m = 0; m < 2; ++m) {
                    ctx.photons[m] = photons[m]->data();
                    ctx.cells[m] = grid[m].cells.data();
                    ctx.index[m] = grid[m].index.data();
                    lookup[m].radius = radius;
                    lookup[m].cell_size = 2.0f * radius;
                    lookup[m].table_size = grid[m].table_size;
                    lookup[m].count = uint32_t(photons[m]->size());
                }
                tbb::parallel_for(
                    tbb::blocked_range<uint32_t>(0, window.height),
                    [&](const tbb::blocked_range<uint32_t>& rows) {
                        GatherContext local_ctx = ctx;
                        for (uint32_t y = rows.begin(); y != rows.end(); ++y)
                            for (uint32_t x = 0; x < window.width; ++x) {
                                vec3 origin, dir;
                                SampleKey key = pixel_sample_ray(frame_, window.x + x, window.y + y,
                                                                 s, origin, dir);
                                vec3 c = local_ctx.photon_radiance(
                                    origin, dir, key, settings_.final_gather,
                                    lookup[PHOTON_MAP_GLOBAL], lookup[PHOTON_MAP_CAUSTIC]);
                                c = finite_or_black(c);
                                glm::i64vec2* pixel = sums.sums.data() +
                                                    (size_t(y) * window.width + x) * PATH_SUM_BEAUTY;
                                for (int k = 0; k < 3; ++k)
                                    pixel[k] = exact_add(pixel[k], exact_from_float(c[k]));
                                pixel[PATH_SUM_COUNT] =
                                    exact_add(pixel[PATH_SUM_COUNT], exact_from_count(1u));
                            }
                    });
                ps.gather_ms += ms_since(tp);
                ps.gather_queries += window.pixel_count();
            }
        },
        local);
    Image image = develop(sums).beauty;
    if (film) *film = std::move(sums);
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    if (photon_stats) *photon_stats = ps;
    return image;
}

} // namespace lantern::cpu
