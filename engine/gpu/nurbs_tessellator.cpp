#include "gpu/nurbs_tessellator.h"

#include "core/error.h"
#include "vk/pipeline.h"
#include "vk/timer.h"

#include "shaders/nurbs_tessellate.spv.h"

#include <algorithm>

namespace lantern::gpu {

NurbsTessellator::NurbsTessellator(vk::Context& ctx)
    : ctx_(ctx), pipeline_(std::make_unique<vk::ComputePipeline>(
                     ctx, lantern_spv_nurbs_tessellate, sizeof(lantern_spv_nurbs_tessellate),
                     NURBS_BINDING_COUNT, sizeof(shader::NurbsTessParams), "nurbs_tessellate")) {}

NurbsTessellator::~NurbsTessellator() = default;

TriangleMesh tessellate_nurbs_on_gpu(vk::Context& ctx, const NurbsSurface& surface,
                                     const NurbsPlan& plan, double* kernel_ms) {
    return NurbsTessellator(ctx).run(surface, plan, kernel_ms);
}

TriangleMesh NurbsTessellator::run(const NurbsSurface& surface, const NurbsPlan& plan,
                                   double* kernel_ms) {
    vk::Context& ctx = ctx_;
    vk::ComputePipeline& pipeline = *pipeline_;
    if (kernel_ms) *kernel_ms = 0.0;
    const VkDeviceSize vertex_bytes = plan.vertex_count * sizeof(shader::GpuTessVertex);
    const VkDeviceSize index_bytes = plan.quad_count * 6 * sizeof(uint32_t);
    const VkDeviceSize range = ctx.properties().limits.maxStorageBufferRange;
    if (std::max(vertex_bytes, index_bytes) > range)
        throw DeviceError("the tessellation of '" + surface.name + "' needs a buffer of " +
                          std::to_string(std::max(vertex_bytes, index_bytes)) +
                          " bytes, more than this device's storage-buffer range of " +
                          std::to_string(range) + "; lower its segments or tolerance");
    vk::Buffer knots = vk::make_buffer(ctx, plan.knots, "the knots");
    vk::Buffer control = vk::make_buffer(ctx, surface.control_points, "the control points");
    vk::Buffer params = vk::make_buffer(ctx, plan.grid, "the grid parameters");
    vk::Buffer vertices(ctx, vertex_bytes, "the tessellated vertices");
    vk::Buffer indices(ctx, index_bytes, "the tessellated indices");
    pipeline.bind({&knots, &control, &params, &vertices, &indices});
    const uint64_t per_dispatch = uint64_t(vk::max_groups_per_dispatch(ctx)) * NURBS_GROUP_SIZE;
    vk::GpuTimer timer(ctx);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        timer.record_begin(cmd);
        auto dispatch = [&](uint32_t mode, uint64_t count) {
            for (uint64_t begin = 0; begin < count; begin += per_dispatch) {
                shader::NurbsTessParams p = plan.params;
                p.mode = mode;
                p.begin = uint32_t(begin);
                p.count = uint32_t(std::min(per_dispatch, count - begin));
                pipeline.record_dispatch(cmd, (p.count + NURBS_GROUP_SIZE - 1) / NURBS_GROUP_SIZE,
                                         1, 1, &p);
            }
        };
        dispatch(NURBS_MODE_VERTICES, plan.vertex_count);
        dispatch(NURBS_MODE_QUADS, plan.quad_count);
        timer.record_end(cmd);
    });
    if (kernel_ms) *kernel_ms = timer.elapsed_ms();
    return nurbs_mesh(surface,
                      vertices.download_vector<shader::GpuTessVertex>(plan.vertex_count),
                      indices.download_vector<uint32_t>(plan.quad_count * 6));
}

} // namespace lantern::gpu
