#include "gpu/bezier_tessellator.h"

#include "core/error.h"
#include "vk/pipeline.h"
#include "vk/timer.h"

#include "shaders/bezier_tessellate.spv.h"

#include <algorithm>

namespace lantern::gpu {

BezierTessellator::BezierTessellator(vk::Context& ctx)
    : ctx_(ctx), pipeline_(std::make_unique<vk::ComputePipeline>(
                     ctx, lantern_spv_bezier_tessellate, sizeof(lantern_spv_bezier_tessellate),
                     TESS_BINDING_COUNT, sizeof(shader::TessParams), "bezier_tessellate")) {}

BezierTessellator::~BezierTessellator() = default;

TriangleMesh tessellate_on_gpu(vk::Context& ctx, const BezierPatchSet& set,
                               const TessellationPlan& plan, double* kernel_ms) {
    return BezierTessellator(ctx).run(set, plan, kernel_ms);
}

TriangleMesh BezierTessellator::run(const BezierPatchSet& set, const TessellationPlan& plan,
                                    double* kernel_ms) {
    vk::Context& ctx = ctx_;
    vk::ComputePipeline& pipeline = *pipeline_;
    if (kernel_ms) *kernel_ms = 0.0;
    if (plan.patches.empty()) return tessellated_mesh(set, {}, {});
    const VkDeviceSize vertex_bytes = plan.vertex_count * sizeof(shader::GpuTessVertex);
    const VkDeviceSize index_bytes = plan.triangle_count * 3 * sizeof(uint32_t);
    const VkDeviceSize range = ctx.properties().limits.maxStorageBufferRange;
    if (std::max(vertex_bytes, index_bytes) > range)
        throw DeviceError("the tessellation of '" + set.name + "' needs a buffer of " +
                          std::to_string(std::max(vertex_bytes, index_bytes)) +
                          " bytes, more than this device's storage-buffer range of " +
                          std::to_string(range) + "; lower its segments or tolerance");

    std::vector<glm::vec4> control(set.control_points.size());
    for (size_t i = 0; i < control.size(); ++i)
        control[i] = glm::vec4(set.control_points[i], 1.0f);
    vk::Buffer patches = vk::make_buffer(ctx, plan.patches, "the patch plan");
    vk::Buffer control_buffer = vk::make_buffer(ctx, control, "the control points");
    vk::Buffer vertices(ctx, vertex_bytes, "the tessellated vertices");
    vk::Buffer indices(ctx, index_bytes, "the tessellated indices");

    pipeline.bind({&patches, &control_buffer, &vertices, &indices});
    const uint64_t per_dispatch = uint64_t(vk::max_groups_per_dispatch(ctx)) * TESS_GROUP_SIZE;
    vk::GpuTimer timer(ctx);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        timer.record_begin(cmd);
        auto dispatch = [&](uint32_t mode, uint64_t count) {
            for (uint64_t begin = 0; begin < count; begin += per_dispatch) {
                shader::TessParams p{};
                p.mode = mode;
                p.begin = uint32_t(begin);
                p.count = uint32_t(std::min(per_dispatch, count - begin));
                p.patch_count = uint32_t(plan.patches.size());
                pipeline.record_dispatch(cmd, (p.count + TESS_GROUP_SIZE - 1) / TESS_GROUP_SIZE,
                                         1, 1, &p);
            }
        };
        dispatch(TESS_MODE_VERTICES, plan.vertex_count);
        dispatch(TESS_MODE_QUADS, plan.quad_count);
        dispatch(TESS_MODE_STRIPS, 4 * uint64_t(plan.patches.size()));
        timer.record_end(cmd);
    });
    if (kernel_ms) *kernel_ms = timer.elapsed_ms();
    return tessellated_mesh(set,
                            vertices.download_vector<shader::GpuTessVertex>(plan.vertex_count),
                            indices.download_vector<uint32_t>(plan.triangle_count * 3));
}

} // namespace lantern::gpu
