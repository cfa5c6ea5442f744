// A compute pipeline over N buffer bindings (0..N-1) and a push-constant block, with its
// own descriptor set. Bindings are storage buffers, except those the kernel declares as
// texel buffers (vk/spirv_bindings.h), which get an RGBA32UI view of the buffer bound there.
#pragma once

#include "vk/buffer.h"

#include <cstdint>
#include <vector>

namespace lantern::vk {

// A barrier between everything before and everything after (transfers and dispatches).
void full_barrier(VkCommandBuffer cmd);

class ComputePipeline {
  public:
    ComputePipeline(Context& ctx, const uint32_t* spirv, size_t spirv_bytes, uint32_t binding_count,
                    uint32_t push_constant_bytes, const char* name);
    ~ComputePipeline();
    ComputePipeline(const ComputePipeline&) = delete;
    ComputePipeline& operator=(const ComputePipeline&) = delete;

    // Binds buffers[i] to binding i.
    void bind(const std::vector<const Buffer*>& buffers);

    // Records binding, push constants and the dispatch (with barriers around it). The
    // group counts must be within the device's limits (the drivers split their work).
    void record_dispatch(VkCommandBuffer cmd, uint32_t groups_x, uint32_t groups_y,
                         uint32_t groups_z, const void* push_constants) const;

    // The same with the group counts read by the device from `args` at `offset` (a
    // VkDispatchIndirectCommand that an earlier dispatch wrote; within the device's limits).
    void record_dispatch_indirect(VkCommandBuffer cmd, const Buffer& args, VkDeviceSize offset,
                                  const void* push_constants) const;

    const char* name() const { return name_; }

  private:
    // A barrier, then the pipeline, its descriptor set and the push constants bound.
    void record_bind(VkCommandBuffer cmd, const void* push_constants) const;

    Context& ctx_;
    const char* name_;
    uint32_t binding_count_;
    uint32_t push_constant_bytes_;
    VkShaderModule module_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    std::vector<VkDescriptorType> types_;  // per binding
    std::vector<VkBufferView> views_;      // of the texel bindings, from the last bind()
};

// Splits `count` work groups into dispatches the device accepts.
uint32_t max_groups_per_dispatch(const Context& ctx);

} // namespace lantern::vk
