#include "gpu/implicit_polygoniser.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "vk/timer.h"

#include "shaders/implicit_polygonise.spv.h"

#include <algorithm>

namespace lantern::gpu {

ImplicitPolygoniser::ImplicitPolygoniser(vk::Context& ctx)
    : ctx_(ctx), pipeline_(std::make_unique<vk::ComputePipeline>(
                     ctx, lantern_spv_implicit_polygonise, sizeof(lantern_spv_implicit_polygonise),
                     IMPLICIT_BINDING_COUNT, sizeof(shader::ImplicitParams), "implicit_polygonise")) {}

ImplicitPolygoniser::~ImplicitPolygoniser() = default;

TriangleMesh ImplicitPolygoniser::run(const ImplicitSurface& surface, const ImplicitPlan& plan,
                                      const std::string& source, double* kernel_ms) {
    if (kernel_ms) *kernel_ms = 0.0;
    const VkDeviceSize range = ctx_.properties().limits.maxStorageBufferRange;
    auto check_range = [&](VkDeviceSize bytes, const char* what) {
        if (bytes > range)
            throw DeviceError("the polygonisation of '" + surface.name + "' needs " + what + " of " +
                              std::to_string(bytes) + " bytes, more than this device's storage-buffer range of " +
                              std::to_string(range) + "; lower its resolution");
    };
    vk::Buffer balls = vk::make_buffer(ctx_, plan.balls, "the implicit balls");
    vk::Buffer radii = vk::make_buffer(ctx_, plan.radii, "the implicit radii");
    vk::Buffer counter(ctx_, 16, "the octree counter");
    const uint64_t per_dispatch = uint64_t(vk::max_groups_per_dispatch(ctx_)) * IMPLICIT_GROUP_SIZE;
    vk::GpuTimer timer(ctx_);
    double device_ms = 0.0;
    vk::Buffer dummy(ctx_, 16, "unused");
    auto dispatch = [&](uint32_t mode, uint64_t count, uint32_t span, vk::Buffer& cells, vk::Buffer& next,
                        vk::Buffer& counts, vk::Buffer& vertices, vk::Buffer& values) {
        pipeline_->bind({&balls, &radii, &cells, &next, &counts, &vertices, &counter, &values});
        ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
            timer.record_begin(cmd);
            for (uint64_t begin = 0; begin < count; begin += per_dispatch) {
                shader::ImplicitParams p{};
                p.shape = plan.shape;
                p.mode = mode;
                p.begin = uint32_t(begin);
                p.count = uint32_t(std::min(per_dispatch, count - begin));
                p.span = span;
                pipeline_->record_dispatch(cmd, (p.count + IMPLICIT_GROUP_SIZE - 1) / IMPLICIT_GROUP_SIZE, 1, 1, &p);
            }
            timer.record_end(cmd);
        });
        device_ms += timer.elapsed_ms();
    };
    // The octree, level by level: the whole cube, then each level's kept children.
    std::vector<glm::uvec4> level_cells{glm::uvec4(0u)};
    vk::Buffer cells = vk::make_buffer(ctx_, level_cells, "the octree cells");
    uint64_t count = 1;
    for (uint32_t level = 1; level <= plan.depth && count > 0; ++level) {
        const uint64_t capacity = 8 * count;
        check_memory_budget(capacity * sizeof(glm::uvec4), "the octree of '" + surface.name + "' (" +
                                                               std::to_string(capacity) + " cells)", source);
        check_range(capacity * sizeof(glm::uvec4), "a level of its octree");
        vk::Buffer next(ctx_, capacity * sizeof(glm::uvec4), "the octree's next level");
        counter.fill_zero();
        dispatch(IMPLICIT_MODE_REFINE, count, 1u << (plan.depth - level), cells, next, dummy, dummy,
                 dummy);
        count = counter.download_vector<uint32_t>(1)[0];
        cells = std::move(next);
    }
    // The leaves in a fixed order (the atomic appends' order varies run to run).
    std::vector<glm::uvec4> leaves = sort_cells(cells.download_vector<glm::uvec4>(count));
    if (leaves.empty()) return implicit_mesh(surface, {});
    cells = vk::make_buffer(ctx_, leaves, "the octree's leaves");
    check_range(leaves.size() * 4, "its leaf counts");
    vk::Buffer counts(ctx_, leaves.size() * 4, "the leaves' triangle counts");
    // Each leaf's corner values, so that EMIT does not sum the balls at them again.
    check_memory_budget(leaves.size() * 32, "the corner values of '" + surface.name + "' (" +
                                                std::to_string(leaves.size()) + " leaves)", source);
    check_range(leaves.size() * 32, "its leaves' corner values");
    vk::Buffer values(ctx_, leaves.size() * 32, "the leaves' corner values");
    dispatch(IMPLICIT_MODE_COUNT, leaves.size(), 1, cells, dummy, counts, dummy, values);
    std::vector<uint32_t> first = counts.download_vector<uint32_t>(leaves.size());
    uint64_t triangles = 0;
    for (uint32_t& n : first) {
        const uint32_t here = n;
        n = uint32_t(triangles);
        triangles += here;
    }
    check_memory_budget(triangles * 3 * (sizeof(shader::GpuTessVertex) + 28),
                        "the polygonisation of '" + surface.name + "' (" + std::to_string(triangles) +
                            " triangles)", source);
    check_range(triangles * 3 * sizeof(shader::GpuTessVertex), "its vertices");
    counts.upload_vector(first);
    vk::Buffer vertices(ctx_, std::max<uint64_t>(triangles, 1) * 3 * sizeof(shader::GpuTessVertex),
                        "the implicit surface's vertices");
    dispatch(IMPLICIT_MODE_EMIT, leaves.size(), 1, cells, dummy, counts, vertices, values);
    if (kernel_ms) *kernel_ms = device_ms;
    return implicit_mesh(surface, vertices.download_vector<shader::GpuTessVertex>(triangles * 3));
}

} // namespace lantern::gpu
