// The scene on the device: the BVH nodes of one layout (kDefaultBvhLayout unless asked),
// primitives in that layout's leaf order, materials, emitters, point lights, the frame
// parameters and the shading data, bound at the bindings of shared/data/bindings.h.
#pragma once

#include "bvh/gpu_layout.h"
#include "render/flat_scene.h"
#include "bvh/scene_bvh.h"
#include "vk/shader_compiler.h"
#include "vk/buffer.h"

#include <vector>

namespace lantern::gpu {

struct BvhStats {
    BvhLayout layout = kDefaultBvhLayout;
    size_t canonical_nodes = 0;
    size_t gpu_nodes = 0;
    size_t node_bytes = 0;
    uint32_t depth = 0;
    double sah_cost = 0.0;
    double build_ms = 0.0;   // the canonical binned-SAH build
    double convert_ms = 0.0; // conversion to the GPU layout
};

class SceneBuffers {
  public:
    SceneBuffers(vk::Context& ctx, const Scene& scene, const FlatScene& flat,
                 BvhLayout layout = kDefaultBvhLayout);
    // With a canonical BVH built elsewhere (the benchmark builds one for every layout).
    SceneBuffers(vk::Context& ctx, const Scene& scene, const FlatScene& flat, const Bvh& bvh,
                 BvhLayout layout);

    // Buffers for bindings 0 .. SCENE_BINDING_COUNT-1, in order.
    std::vector<const vk::Buffer*> bindings() const;
    const shader::FrameParams& frame() const { return frame_; }
    const BvhStats& bvh_stats() const { return stats_; }
    BvhLayout layout() const { return stats_.layout; }
    // The generated files the scene's kernels compile with for its features (alpha-tested
    // triangles; engine/gpu/scene_kernel.h), SDF objects aside; empty for most scenes.
    const std::vector<vk::ShaderFile>& kernel_files() const { return kernel_files_; }

  private:
    void upload(vk::Context& ctx, const FlatScene& flat, const SceneBvh& bvh, BvhLayout layout);

    shader::FrameParams frame_;
    BvhStats stats_;
    vk::Buffer nodes_, primitives_, materials_, emitters_, point_lights_, frame_buffer_;
    vk::Buffer textures_, texels_, shading_, env_cdf_;
    std::vector<vk::ShaderFile> kernel_files_;
};

} // namespace lantern::gpu
