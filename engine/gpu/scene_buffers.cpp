#include "gpu/scene_buffers.h"

#include "gpu/scene_kernel.h"

#include <chrono>

namespace lantern::gpu {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

SceneBuffers::SceneBuffers(vk::Context& ctx, const Scene& scene, const FlatScene& flat,
                           BvhLayout layout)
    : frame_(make_frame_params(scene, flat)) {
    auto t0 = std::chrono::steady_clock::now();
    SceneBvh bvh = build_scene_bvh(flat);
    stats_.build_ms = ms_since(t0);
    upload(ctx, flat, bvh, layout);
}

SceneBuffers::SceneBuffers(vk::Context& ctx, const Scene& scene, const FlatScene& flat,
                           const Bvh& bvh, BvhLayout layout)
    : frame_(make_frame_params(scene, flat)) {
    upload(ctx, flat, scene_bvh_with_top(flat, bvh), layout);
}

void SceneBuffers::upload(vk::Context& ctx, const FlatScene& flat, const SceneBvh& bvh,
                          BvhLayout layout) {
    auto t0 = std::chrono::steady_clock::now();
    kernel_files_ = scene_kernel_files(flat, false);
    GpuBvh gpu_bvh = make_gpu_scene_bvh(layout, bvh, flat);
    stats_.convert_ms = ms_since(t0);
    stats_.layout = layout;
    stats_.canonical_nodes = bvh.node_count();
    stats_.gpu_nodes = gpu_bvh.node_count();
    stats_.node_bytes = gpu_bvh.node_bytes();
    stats_.depth = bvh.depth();
    stats_.sah_cost = bvh.sah_cost();

    // bvh8q's texel copy of the primitives is the only one on the device: the shading reads
    // it too (traced_primitive in common/bvh8q_traverse.glsl), so the primitive array is a
    // placeholder there.
    if (layout == BvhLayout::bvh2) {
        nodes_ = vk::make_buffer(ctx, gpu_bvh.nodes, "the BVH nodes");
        primitives_ = vk::make_buffer(ctx, gpu_bvh.primitives, "the primitives");
    } else {
        nodes_ = vk::make_buffer(ctx, bvh8q_texels(gpu_bvh), "the BVH nodes and primitives");
        primitives_ = vk::make_buffer(ctx, std::vector<shader::GpuPrimitive>{}, "no primitives");
    }
    materials_ = vk::make_buffer(ctx, flat.materials, "the materials");
    emitters_ = vk::make_buffer(ctx, flat.emitters, "the emitters");
    point_lights_ = vk::make_buffer(ctx, flat.point_lights, "the point lights");
    frame_buffer_ = vk::make_buffer(ctx, std::vector<shader::FrameParams>{frame_}, "the frame");
    textures_ = vk::make_buffer(ctx, flat.textures, "the texture descriptors");
    texels_ = vk::make_buffer(ctx, flat.texels, "the texels");
    shading_ = vk::make_buffer(ctx, flat.shading, "the triangle shading attributes");
    env_cdf_ = vk::make_buffer(ctx, flat.env_cdf, "the environment sampling tables");
}

std::vector<const vk::Buffer*> SceneBuffers::bindings() const {
    return {&nodes_,        &primitives_, &materials_, &emitters_, &point_lights_,
            &frame_buffer_, &textures_,   &texels_,    &shading_,  &env_cdf_};
}

} // namespace lantern::gpu
