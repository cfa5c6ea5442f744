#include "gpu/radiosity_form_factors.h"

#include "gpu/scene_kernel.h"
#include "radiosity/hemicube.h"
#include "shared/math/form_factor.h"
#include "shared/data/radiosity_bindings.h"
#include "vk/timer.h"

#include "shaders/radiosity_form_factors.spv.h"
#include "shaders/radiosity_hemicube.spv.h"

#include <algorithm>

namespace lantern::gpu {

RadiosityFormFactors::RadiosityFormFactors(vk::Context& ctx, const SceneBuffers& buffers,
                                           const RadiositySettings& settings, uint32_t seed)
    : ctx_(ctx), buffers_(buffers), settings_(settings), seed_(seed) {
    // Only the kernel the method needs is built (pipeline creation is slow on CPU devices).
    // Alpha-tested triangles need the kernels compiled with the scene's features.
    if (settings.form_factors == FormFactorMethod::hemicube)
        hemicube_pipeline_ = make_scene_kernel(
            ctx, buffers.kernel_files(),
            KernelSpec{"kernels/radiosity_hemicube.comp", lantern_spv_radiosity_hemicube,
                       sizeof(lantern_spv_radiosity_hemicube), RAD_HEMICUBE_BINDING_COUNT,
                       sizeof(shader::HemicubeParams), "radiosity_hemicube"});
    else
        form_factor_pipeline_ = make_scene_kernel(
            ctx, buffers.kernel_files(),
            KernelSpec{"kernels/radiosity_form_factors.comp", lantern_spv_radiosity_form_factors,
                       sizeof(lantern_spv_radiosity_form_factors), RAD_FORM_FACTOR_BINDING_COUNT,
                       sizeof(shader::FormFactorParams), "radiosity_form_factors"});
}

RadiosityFormFactors::~RadiosityFormFactors() = default;

void RadiosityFormFactors::set_mesh(const radiosity::PatchMesh& mesh) {
    elements_host_ = radiosity::gpu_elements(mesh);
    elements_ = vk::make_buffer(ctx_, elements_host_, "the radiosity elements");
    patch_nodes_ = vk::make_buffer(ctx_, radiosity::gpu_patch_nodes(mesh), "the patch trees");
    patch_roots_ = vk::make_buffer(ctx_, mesh.root_node_of_prim, "the patch roots");
}

uint32_t RadiosityFormFactors::preferred_batch() const {
    // Rows whose results fit in 32 MiB (the read-back of one call).
    const uint64_t per_row =
        std::max<uint64_t>(settings_.form_factors == FormFactorMethod::hemicube
                               ? shader::hemicube_pixel_count(settings_.hemicube_resolution)
                               : elements_host_.size(),
                           1);
    return uint32_t(std::clamp<uint64_t>((uint64_t(8) << 20) / per_row, 1, 65535));
}

vk::Buffer& RadiosityFormFactors::scratch(vk::Buffer& buffer, VkDeviceSize bytes,
                                          const char* label) {
    if (buffer.handle() == VK_NULL_HANDLE || buffer.size() < bytes)
        buffer = vk::Buffer(ctx_, bytes, label);
    return buffer;
}

void RadiosityFormFactors::query(const std::vector<uint32_t>& rows, Query query,
                                 std::vector<float>& out) {
    const uint32_t n = uint32_t(elements_host_.size());
    const uint32_t count = uint32_t(rows.size());
    out.assign(size_t(count) * n, 0.0f);
    if (count == 0 || n == 0) return;
    scratch(row_ids_, count * sizeof(uint32_t), "the form-factor rows").upload_vector(rows);
    const bool hemicube = settings_.form_factors == FormFactorMethod::hemicube;
    const uint32_t pixels = shader::hemicube_pixel_count(settings_.hemicube_resolution);
    // Per row: the columns (or pixels) and the rays each one casts.
    const uint64_t width = hemicube ? pixels : n;
    const uint64_t rays_per_row = width * (hemicube ? 1 : settings_.samples);
    scratch(out_, VkDeviceSize(count) * width * 4, "the form factors");
    vk::ComputePipeline& pipeline = hemicube ? *hemicube_pipeline_ : *form_factor_pipeline_;
    auto bindings = buffers_.bindings();
    bindings.push_back(&elements_);
    bindings.push_back(&row_ids_);
    bindings.push_back(&out_);
    if (hemicube) {
        bindings.push_back(&patch_nodes_);
        bindings.push_back(&patch_roots_);
    }
    pipeline.bind(bindings);

    const uint64_t max_groups = vk::max_groups_per_dispatch(ctx_);
    const uint32_t column_chunk = uint32_t(std::min<uint64_t>(width, max_groups * RAD_GROUP_SIZE));
    const uint32_t rows_per_submit =
        uint32_t(std::clamp<uint64_t>(rays_per_submit / std::max<uint64_t>(rays_per_row, 1), 1,
                                      std::min<uint64_t>(max_groups, count)));
    vk::GpuTimer timer(ctx_);
    for (uint32_t begin = 0; begin < count; begin += rows_per_submit) {
        const uint32_t block = std::min(rows_per_submit, count - begin);
        ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
            timer.record_begin(cmd);
            for (uint32_t c = 0; c < width; c += column_chunk) {
                const uint32_t columns = std::min<uint32_t>(column_chunk, uint32_t(width) - c);
                const uint32_t groups = (columns + RAD_GROUP_SIZE - 1) / RAD_GROUP_SIZE;
                if (hemicube) {
                    shader::HemicubeParams p{begin, block, settings_.hemicube_resolution, pixels};
                    pipeline.record_dispatch(cmd, groups, block, 1, &p);
                } else {
                    shader::FormFactorParams p{};
                    p.row_begin = begin;
                    p.row_count = block;
                    p.column_begin = c;
                    p.column_count = columns;
                    p.samples = settings_.samples;
                    p.method = settings_.form_factors == FormFactorMethod::monte_carlo
                                   ? shader::FORM_FACTOR_MONTE_CARLO
                                   : shader::FORM_FACTOR_CONTOUR;
                    p.seed = seed_;
                    p.element_count = n;
                    p.mode = uint32_t(query); // Query and FF_* share their numbers
                    pipeline.record_dispatch(cmd, groups, block, 1, &p);
                }
            }
            timer.record_end(cmd);
        });
        device_ms_ += timer.elapsed_ms();
    }
    if (hemicube) {
        std::vector<uint32_t> items = out_.download_vector<uint32_t>(size_t(count) * pixels);
        radiosity::hemicube_rows(items, count, settings_.hemicube_resolution, n, out);
        if (query == Query::columns) radiosity::rows_to_columns(rows, elements_host_, out);
    } else {
        out_.download(out.data(), out.size() * sizeof(float));
    }
}

} // namespace lantern::gpu
