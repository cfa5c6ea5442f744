#include "gpu/photon_mapper.h"

#include "core/error.h"
#include "gpu/accumulation_image.h"
#include "gpu/passes.h"
#include "gpu/path_tracer.h"
#include "gpu/scene_kernel.h"
#include "shared/data/bindings.h"
#include "shared/data/photon_bindings.h"
#include "vk/timer.h"

#include "shaders/photon_count.spv.h"
#include "shaders/photon_gather.spv.h"
#include "shaders/photon_scan.spv.h"
#include "shaders/photon_scan_add.spv.h"
#include "shaders/photon_scatter.spv.h"
#include "shaders/photon_sort.spv.h"
#include "shaders/photon_stage_emit.spv.h"
#include "shaders/photon_stage_extend.spv.h"
#include "shaders/photon_stage_scatter.spv.h"
#include "shaders/photon_trace.spv.h"
#include "shaders/wavefront_args.spv.h"
#include "shared/data/wavefront.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>

namespace lantern::gpu {

namespace {

// Photons per trace dispatch and dispatches per submission (DESIGN decision 5): a batch is
// a few tens of milliseconds on lavapipe, a submission about a million photons.
constexpr uint32_t kPhotonBatch = 1u << 16;
constexpr uint32_t kBatchesPerSubmit = 16;

// Photons one map's buffer may hold: the device's storage-buffer range.
uint32_t max_map_photons(const vk::Context& ctx) {
    return uint32_t(std::min<uint64_t>(
        ctx.properties().limits.maxStorageBufferRange / sizeof(shader::GpuPhoton), UINT32_MAX));
}

uint32_t groups(uint64_t n, uint32_t size) {
    return uint32_t((n + size - 1) / size);
}

// The levels of the multi-level prefix sum over `n` values: where each level's values
// start and how many there are; the last level fits one block.
struct ScanLevel {
    uint32_t offset;
    uint32_t count;
};

std::vector<ScanLevel> scan_levels(uint32_t n) {
    std::vector<ScanLevel> levels{{0, n}};
    while (levels.back().count > PHOTON_SCAN_BLOCK)
        levels.push_back({levels.back().offset + levels.back().count,
                          groups(levels.back().count, PHOTON_SCAN_BLOCK)});
    return levels;
}

// uints the cell buffer needs for a table of `table_size` entries: the counts (+ the end
// offset) and every level's block sums, plus the top level's single total.
uint32_t cell_words(uint32_t table_size) {
    const ScanLevel top = scan_levels(table_size + 1).back();
    return top.offset + top.count + 1;
}

void fill_zero(VkCommandBuffer cmd, const vk::Buffer& b) {
    vkCmdFillBuffer(cmd, b.handle(), 0, VK_WHOLE_SIZE, 0);
}

// The photon stages' push constants (kernels/photon_stages.glsl): the stages' part first,
// which kernels/wavefront_args.comp reads alone.
struct StageParams {
    shader::WavefrontParams wf;
    shader::PhotonParams photon;
};
static_assert(sizeof(StageParams) == 96, "the photon stages' push constants");

} // namespace

// The photon stages: their kernels (each scattering kernel compiled for one material type,
// as the path tracer's shading kernels are) and state for a batch of kPhotonBatch photons.
struct PhotonMapper::Stages {
    std::unique_ptr<vk::ComputePipeline> emit, extend, args;
    std::vector<uint32_t> bins; // material types the scene has
    std::vector<std::unique_ptr<vk::ComputePipeline>> scatter; // per entry of bins
    vk::Buffer state, hits, queues, counts;

    explicit Stages(const PreparedScene& scene) {
        vk::Context& ctx = scene.ctx();
        const FlatScene& flat = scene.flat();
        auto kernel = [&](const char* source, const uint32_t* spirv, size_t bytes,
                          const char* name, std::optional<uint32_t> types, bool optimize) {
            return make_scene_kernel(ctx, scene_kernel_files(flat, true, kAnyIntegrator, types),
                                     {source, spirv, bytes, PHOTON_STAGE_BINDING_COUNT,
                                      sizeof(StageParams), name, optimize});
        };
        // (Emission reads the emitters' textures: the scene's features.)
        emit = kernel("kernels/photon_stage_emit.comp", lantern_spv_photon_stage_emit,
                      sizeof(lantern_spv_photon_stage_emit), "photon_stage_emit", {}, false);
        extend = kernel("kernels/photon_stage_extend.comp", lantern_spv_photon_stage_extend,
                        sizeof(lantern_spv_photon_stage_extend), "photon_stage_extend", 0u, false);
        const uint32_t types = scene_features(flat).material_types;
        for (uint32_t b = 0; b < shader::WAVEFRONT_BINS; ++b) {
            if (!(types & (1u << b))) continue;
            bins.push_back(b);
            scatter.push_back(kernel("kernels/photon_stage_scatter.comp",
                                     lantern_spv_photon_stage_scatter,
                                     sizeof(lantern_spv_photon_stage_scatter),
                                     "photon_stage_scatter", 1u << b, true));
        }
        args = std::make_unique<vk::ComputePipeline>(
            ctx, lantern_spv_wavefront_args, sizeof(lantern_spv_wavefront_args),
            WAVEFRONT_BINDING_COUNT, uint32_t(sizeof(shader::WavefrontParams)), "wavefront_args");
        const uint64_t slots = kPhotonBatch;
        state = vk::Buffer(ctx, slots * PHOTON_STAGE_STATE_VEC4S * 16, "the photon stages' photons");
        hits = vk::Buffer(ctx, slots * shader::WF_HIT_VEC4S * 16, "the photon stages' hits");
        queues = vk::Buffer(ctx, slots * shader::WF_QUEUE_WORDS_PER_SLOT * 4,
                            "the photon stages' queues");
        counts = vk::Buffer(ctx, shader::WF_COUNTER_WORDS * 4, "the photon stages' counters");
    }
};

// One map on the device: its photons as traced, and the grid built over them.
struct PhotonMapper::DeviceMap {
    uint32_t capacity = 0;   // photons the buffers hold
    uint32_t table_size = 0; // of the last build
    vk::Buffer photons, bucket, index, cells, cursor;

    DeviceMap(vk::Context& ctx, uint32_t cap) : capacity(cap) {
        const uint32_t table = photon_table_size(cap);
        photons = vk::Buffer(ctx, VkDeviceSize(cap) * sizeof(shader::GpuPhoton), "a photon map");
        bucket = vk::Buffer(ctx, VkDeviceSize(cap) * 4, "the photons' grid entries");
        index = vk::Buffer(ctx, VkDeviceSize(cap) * 4, "a photon map's cell order");
        cells = vk::Buffer(ctx, VkDeviceSize(cell_words(table)) * 4, "a photon grid's cells");
        cursor = vk::Buffer(ctx, VkDeviceSize(table) * 4, "a photon grid's cursors");
    }
};

PhotonMapper::PhotonMapper(const PreparedScene& scene)
    : scene_(scene), ctx_(scene.ctx()),
      setup_(prepare_photons(scene.scene(), scene.flat(), scene.frame())) {
    vk::Context& ctx = ctx_;
    lights_ = vk::make_buffer(ctx, setup_.lights, "the photon lights");
    counters_ = vk::Buffer(ctx, 16, "the photon counters");
    // Room for a few stored photons per emitted one; trace_pass grows a map that overflows.
    const uint64_t most = max_map_photons(ctx);
    maps_[0] = std::make_unique<DeviceMap>(
        ctx, uint32_t(std::clamp<uint64_t>(uint64_t(settings_.photons) * 2, 1024, most)));
    maps_[1] = std::make_unique<DeviceMap>(
        ctx, uint32_t(std::clamp<uint64_t>(settings_.photons / 2, 1024, most)));
    auto make = [&](const uint32_t* spv, size_t bytes, uint32_t bindings, uint32_t push,
                    const char* name) {
        return std::make_unique<vk::ComputePipeline>(ctx, spv, bytes, bindings, push, name);
    };
    // The kernels that trace rays see the scene's SDF objects (gpu/scene_kernel.h);
    // photon_trace, like the photon stages, is compiled on first use: a render uses one.
    count_ = make(lantern_spv_photon_count, sizeof(lantern_spv_photon_count),
                  PHOTON_BUILD_BINDING_COUNT, sizeof(shader::GridParams), "photon_count");
    scan_ = make(lantern_spv_photon_scan, sizeof(lantern_spv_photon_scan),
                 PHOTON_BUILD_BINDING_COUNT, sizeof(shader::ScanParams), "photon_scan");
    scan_add_ = make(lantern_spv_photon_scan_add, sizeof(lantern_spv_photon_scan_add),
                     PHOTON_BUILD_BINDING_COUNT, sizeof(shader::ScanParams), "photon_scan_add");
    scatter_ = make(lantern_spv_photon_scatter, sizeof(lantern_spv_photon_scatter),
                    PHOTON_BUILD_BINDING_COUNT, sizeof(shader::GridParams), "photon_scatter");
    sort_ = make(lantern_spv_photon_sort, sizeof(lantern_spv_photon_sort),
                 PHOTON_BUILD_BINDING_COUNT, sizeof(shader::GridParams), "photon_sort");
    gather_ = make_scene_kernel(ctx, scene.flat(),
                                {"kernels/photon_gather.comp", lantern_spv_photon_gather,
                                 sizeof(lantern_spv_photon_gather), PHOTON_GATHER_BINDING_COUNT,
                                 sizeof(shader::GatherParams), "photon_gather"});
}

PhotonMapper::~PhotonMapper() = default;

void PhotonMapper::trace_pass(uint32_t pass, PhotonStats& stats) {
    stored_[0] = stored_[1] = 0;
    if (setup_.lights.empty()) return; // nothing emits: empty maps
    const uint64_t max_photons = max_map_photons(ctx_);
    const uint32_t per_submit = kPhotonBatch * kBatchesPerSubmit;
    vk::GpuTimer timer(ctx_);
    for (;;) {
        auto bindings = scene_.buffers().bindings();
        bindings.push_back(&lights_);
        bindings.push_back(&maps_[0]->photons);
        bindings.push_back(&maps_[1]->photons);
        bindings.push_back(&counters_);
        if (staged_) {
            Stages& st = stages();
            for (const vk::Buffer* b : {&st.state, &st.queues, &st.counts, &st.hits})
                bindings.push_back(b);
            st.emit->bind(bindings);
            st.extend->bind(bindings);
            st.args->bind(bindings);
            for (auto& k : st.scatter) k->bind(bindings);
        } else {
            if (!trace_)
                trace_ = make_scene_kernel(ctx_, scene_.flat(),
                                           {"kernels/photon_trace.comp", lantern_spv_photon_trace,
                                            sizeof(lantern_spv_photon_trace),
                                            PHOTON_TRACE_BINDING_COUNT,
                                            sizeof(shader::PhotonParams), "photon_trace"});
            trace_->bind(bindings);
        }
        for (uint32_t first = 0; first < settings_.photons; first += per_submit) {
            const uint32_t last =
                settings_.photons - first > per_submit ? first + per_submit : settings_.photons;
            ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
                timer.record_begin(cmd);
                if (first == 0) {
                    fill_zero(cmd, counters_);
                    vk::full_barrier(cmd);
                }
                record_trace(cmd, pass, first, last);
                timer.record_end(cmd);
            });
            stats.trace_ms += timer.elapsed_ms();
        }
        uint32_t counts[4];
        counters_.download(counts, sizeof counts);
        bool grown = false;
        for (int m = 0; m < 2; ++m) {
            if (counts[m] <= maps_[m]->capacity) continue;
            if (counts[m] > max_photons)
                throw DeviceError("photon pass " + std::to_string(pass) + " stores " +
                                  std::to_string(counts[m]) + " photons in one map, more than " +
                                  std::to_string(max_photons) +
                                  " the device's storage buffers hold; lower integrator.photons");
            uint32_t cap = uint32_t(std::min<uint64_t>(max_photons, uint64_t(counts[m]) * 5 / 4));
            maps_[m] = std::make_unique<DeviceMap>(ctx_, cap);
            grown = true;
        }
        if (!grown) {
            stored_[0] = counts[0];
            stored_[1] = counts[1];
            break;
        }
    }
    stats.photons_traced += settings_.photons;
    stats.photons_stored += uint64_t(stored_[0]) + stored_[1];
}

PhotonMapper::Stages& PhotonMapper::stages() {
    if (!stages_) stages_ = std::make_unique<Stages>(scene_);
    return *stages_;
}

void PhotonMapper::record_trace(VkCommandBuffer cmd, uint32_t pass, uint32_t first,
                                uint32_t last) const {
    for (uint32_t begin = first; begin < last; begin += kPhotonBatch) {
        shader::PhotonParams p{};
        p.photon_begin = begin;
        p.photon_count = std::min(kPhotonBatch, last - begin);
        p.photons_per_pass = settings_.photons;
        p.pass = pass;
        p.global_capacity = maps_[0]->capacity;
        p.caustic_capacity = maps_[1]->capacity;
        p.light_count = uint32_t(setup_.lights.size());
        p.max_bounces = setup_.max_bounces;
        p.bounds = setup_.bounds;
        if (!staged_) {
            trace_->record_dispatch(cmd, groups(p.photon_count, PHOTON_TRACE_GROUP_SIZE), 1, 1, &p);
            continue;
        }
        // The stages: emission into active queue 0, then per bounce the extension and one
        // scattering kernel per bin, each launched by an indirect dispatch from its queue's
        // length (kernels/wavefront_args.comp), as the path tracer's wavefront does.
        const Stages& st = *stages_;
        StageParams sp{};
        sp.photon = p;
        sp.wf.capacity = kPhotonBatch;
        fill_zero(cmd, st.counts);
        vk::full_barrier(cmd);
        st.emit->record_dispatch(cmd, groups(p.photon_count, shader::WAVEFRONT_GROUP), 1, 1, &sp);
        for (uint32_t bounce = 0; bounce < p.max_bounces; ++bounce) {
            sp.wf.bounce = bounce;
            sp.wf.queue = bounce & 1u;
            sp.wf.mode = shader::WF_MODE_BEFORE_EXTEND;
            st.args->record_dispatch(cmd, 1, 1, 1, &sp.wf);
            st.extend->record_dispatch_indirect(cmd, st.counts, shader::WF_ARGS * 4, &sp);
            sp.wf.mode = shader::WF_MODE_BEFORE_SHADE;
            st.args->record_dispatch(cmd, 1, 1, 1, &sp.wf);
            for (size_t k = 0; k < st.bins.size(); ++k) {
                sp.wf.mode = st.bins[k];
                st.scatter[k]->record_dispatch_indirect(
                    cmd, st.counts, (shader::WF_ARGS_BIN + 3 * st.bins[k]) * 4, &sp);
            }
        }
    }
}

void PhotonMapper::build_map(DeviceMap& map, uint32_t count, float cell_size, VkCommandBuffer cmd) {
    map.table_size = photon_table_size(count);
    fill_zero(cmd, map.cells);
    fill_zero(cmd, map.cursor);
    vk::full_barrier(cmd);
    if (count == 0) return;
    const uint32_t max_groups = vk::max_groups_per_dispatch(ctx_);
    const uint32_t chunk = max_groups * PHOTON_BUILD_GROUP_SIZE;
    for (uint32_t first = 0; first < count; first += chunk) {
        shader::GridParams g{first, std::min(chunk, count - first), map.table_size, cell_size};
        count_->record_dispatch(cmd, groups(g.count, PHOTON_BUILD_GROUP_SIZE), 1, 1, &g);
    }
    // Exclusive prefix sum of the table_size + 1 counts: scan every level up, add back down.
    const std::vector<ScanLevel> levels = scan_levels(map.table_size + 1);
    for (size_t k = 0; k < levels.size(); ++k) {
        uint32_t sums = levels[k].offset + levels[k].count;
        shader::ScanParams s{levels[k].offset, levels[k].count, sums, 0};
        scan_->record_dispatch(cmd, groups(s.count, PHOTON_SCAN_BLOCK), 1, 1, &s);
    }
    for (size_t k = levels.size() - 1; k-- > 0;) {
        shader::ScanParams s{levels[k].offset, levels[k].count, levels[k + 1].offset, 0};
        scan_add_->record_dispatch(cmd, groups(s.count, PHOTON_SCAN_BLOCK), 1, 1, &s);
    }
    for (uint32_t first = 0; first < count; first += chunk) {
        shader::GridParams g{first, std::min(chunk, count - first), map.table_size, cell_size};
        scatter_->record_dispatch(cmd, groups(g.count, PHOTON_BUILD_GROUP_SIZE), 1, 1, &g);
    }
    // Each entry's photons in id order: the same sums on every run (photon_sort.comp).
    for (uint32_t first = 0; first < map.table_size; first += chunk) {
        shader::GridParams g{first, std::min(chunk, map.table_size - first), map.table_size,
                             cell_size};
        sort_->record_dispatch(cmd, groups(g.count, PHOTON_BUILD_GROUP_SIZE), 1, 1, &g);
    }
}

void PhotonMapper::build_maps(float radius, PhotonStats& stats) {
    vk::GpuTimer timer(ctx_);
    // The build kernels share one binding layout; each map is bound (and built) in turn, so
    // each gets its own submission.
    for (int m = 0; m < 2; ++m) {
        DeviceMap& map = *maps_[m];
        const std::vector<const vk::Buffer*> b = {&map.photons, &map.cells, &map.bucket,
                                                  &map.cursor, &map.index};
        count_->bind(b);
        scan_->bind(b);
        scan_add_->bind(b);
        scatter_->bind(b);
        sort_->bind(b);
        ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
            timer.record_begin(cmd);
            build_map(map, stored_[m], 2.0f * radius, cmd);
            timer.record_end(cmd);
        });
        stats.build_ms += timer.elapsed_ms();
    }
}

void PhotonMapper::gather(WindowAccumulation& accumulation, uint32_t sample, float radius,
                          PhotonStats& stats) {
    auto bindings = scene_.buffers().bindings();
    bindings.push_back(&accumulation.image(0));
    for (int m = 0; m < 2; ++m) {
        bindings.push_back(&maps_[m]->photons);
        bindings.push_back(&maps_[m]->cells);
        bindings.push_back(&maps_[m]->index);
    }
    gather_->bind(bindings);
    vk::GpuTimer timer(ctx_);
    shader::GatherParams g{};
    g.sample_index = sample;
    g.final_gather = settings_.final_gather;
    g.radius = radius;
    g.cell_size = 2.0f * radius;
    g.global_table_size = maps_[0]->table_size;
    g.caustic_table_size = maps_[1]->table_size;
    g.global_count = stored_[0];
    g.caustic_count = stored_[1];
    for (size_t b = 0; b < accumulation.bands().size(); ++b) {
        const PixelRect& band = accumulation.bands()[b];
        g.accum = accum_window(band);
        accumulation.begin_band(b);
        ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
            timer.record_begin(cmd);
            record_tiles(cmd, *gather_, band, PATHTRACE_GROUP_X, PATHTRACE_GROUP_Y, g);
            timer.record_end(cmd);
        });
        stats.gather_ms += timer.elapsed_ms();
        accumulation.end_band(b);
    }
    stats.gather_queries += accumulation.window().pixel_count();
}

Image PhotonMapper::render(const RenderOptions& options, RenderStats* stats,
                           PhotonStats* photon_stats, ExactFilm* film) {
    auto t0 = std::chrono::steady_clock::now();
    const shader::FrameParams& frame = scene_.frame();
    const uint32_t w = frame.width, h = frame.height;
    const PixelRect window = resolve_crop(options, w, h);
    WindowAccumulation accumulation(ctx_, window, {PATH_SUM_BEAUTY}, options.band_pixels);
    RenderOptions plan = options;
    plan.samples_per_pass = 1; // every camera sample has its own photon pass
    // The photon stages where asked for, or for `auto` where they measured faster: on a CPU
    // device with many material types (gpu::default_path_kernel; docs/performance.md,
    // "Photon tracing as stages"). Either form's kernels are compiled on first use.
    staged_ = options.path_kernel == PathKernel::wavefront ||
              (options.path_kernel == PathKernel::automatic &&
               default_path_kernel(ctx_, scene_.flat(), 0, false) == PathKernel::wavefront);
    RenderStats local;
    local.window = window;
    PhotonStats ps;
    run_passes(
        plan, w, h,
        [&](uint32_t begin, uint32_t count, uint32_t index) {
            try {
                for (uint32_t s = begin; s < begin + count; ++s) {
                    const float radius = progressive_radius(setup_.radius0, settings_.alpha, s);
                    trace_pass(s, ps);
                    build_maps(radius, ps);
                    gather(accumulation, s, radius, ps);
                }
            } catch (const DeviceError& e) {
                throw DeviceError(
                    std::string(e.what()) + "; during photon pass " + std::to_string(index + 1) +
                    " (" + std::to_string(settings_.photons) + " photons in batches of " +
                    std::to_string(kPhotonBatch) + ", " + std::to_string(window.width) + "x" +
                    std::to_string(window.height) +
                    " pixels; integrator.photons lowers the work per pass)");
            }
        },
        local);
    local.device_ms = ps.trace_ms + ps.build_ms + ps.gather_ms;
    local.bands = uint32_t(accumulation.bands().size());
    ExactFilm sums = radiance_film(accumulation);
    Image image = develop(sums).beauty;
    if (film) *film = std::move(sums);
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = local;
    if (photon_stats) *photon_stats = ps;
    return image;
}

PhotonMaps PhotonMapper::trace(uint32_t pass, bool staged) {
    staged_ = staged;
    PhotonStats ps;
    trace_pass(pass, ps);
    PhotonMaps maps;
    maps.global = maps_[0]->photons.download_vector<shader::GpuPhoton>(stored_[0]);
    maps.caustic = maps_[1]->photons.download_vector<shader::GpuPhoton>(stored_[1]);
    maps.emitted = total_photon_power(setup_.lights);
    return maps;
}

void PhotonMapper::trace_and_build(uint32_t pass, float radius, PhotonStats& stats, bool staged) {
    staged_ = staged;
    trace_pass(pass, stats);
    build_maps(radius, stats);
}

} // namespace lantern::gpu
