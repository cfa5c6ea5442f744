#include "vk/pipeline.h"

#include "vk/check.h"
#include "vk/spirv_bindings.h"

#include <algorithm>
#include <stdexcept>

namespace lantern::vk {

void full_barrier(VkCommandBuffer cmd) {
    VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    b.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                      VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT |
                      VK_ACCESS_INDIRECT_COMMAND_READ_BIT;
    vkCmdPipelineBarrier(cmd,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                             VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT,
                         0, 1, &b, 0, nullptr, 0, nullptr);
}

ComputePipeline::ComputePipeline(Context& ctx, const uint32_t* spirv, size_t spirv_bytes,
                                 uint32_t binding_count, uint32_t push_constant_bytes,
                                 const char* name)
    : ctx_(ctx), name_(name), binding_count_(binding_count),
      push_constant_bytes_(push_constant_bytes) {
    VkDevice dev = ctx.device();
    VkShaderModuleCreateInfo mi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    mi.codeSize = spirv_bytes;
    mi.pCode = spirv;
    check(vkCreateShaderModule(dev, &mi, nullptr, &module_), "vkCreateShaderModule");

    types_ = binding_descriptor_types(spirv, spirv_bytes, binding_count);
    std::vector<VkDescriptorSetLayoutBinding> bindings(binding_count);
    for (uint32_t i = 0; i < binding_count; ++i) {
        bindings[i] = {};
        bindings[i].binding = i;
        bindings[i].descriptorType = types_[i];
        bindings[i].descriptorCount = 1;
        bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    li.bindingCount = binding_count;
    li.pBindings = bindings.data();
    check(vkCreateDescriptorSetLayout(dev, &li, nullptr, &set_layout_),
          "vkCreateDescriptorSetLayout");

    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_bytes};
    VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pli.setLayoutCount = 1;
    pli.pSetLayouts = &set_layout_;
    pli.pushConstantRangeCount = push_constant_bytes ? 1 : 0;
    pli.pPushConstantRanges = &range;
    check(vkCreatePipelineLayout(dev, &pli, nullptr, &layout_), "vkCreatePipelineLayout");

    VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    ci.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    ci.stage.module = module_;
    ci.stage.pName = "main";
    ci.layout = layout_;
    check(vkCreateComputePipelines(dev, ctx.pipeline_cache(), 1, &ci, nullptr, &pipeline_),
          "vkCreateComputePipelines");

    std::vector<VkDescriptorPoolSize> ps;
    for (VkDescriptorType t :
         {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER}) {
        uint32_t n = uint32_t(std::count(types_.begin(), types_.end(), t));
        if (n) ps.push_back({t, n});
    }
    VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpi.maxSets = 1;
    dpi.poolSizeCount = uint32_t(ps.size());
    dpi.pPoolSizes = ps.data();
    check(vkCreateDescriptorPool(dev, &dpi, nullptr, &pool_), "vkCreateDescriptorPool");
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = pool_;
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &set_layout_;
    check(vkAllocateDescriptorSets(dev, &ai, &set_), "vkAllocateDescriptorSets");
}

ComputePipeline::~ComputePipeline() {
    VkDevice dev = ctx_.device();
    for (VkBufferView v : views_) vkDestroyBufferView(dev, v, nullptr);
    if (pool_) vkDestroyDescriptorPool(dev, pool_, nullptr);
    if (pipeline_) vkDestroyPipeline(dev, pipeline_, nullptr);
    if (layout_) vkDestroyPipelineLayout(dev, layout_, nullptr);
    if (set_layout_) vkDestroyDescriptorSetLayout(dev, set_layout_, nullptr);
    if (module_) vkDestroyShaderModule(dev, module_, nullptr);
}

void ComputePipeline::bind(const std::vector<const Buffer*>& buffers) {
    if (buffers.size() != binding_count_)
        throw std::logic_error(std::string(name_) + ": expected " +
                               std::to_string(binding_count_) + " buffers");
    // Earlier views are no longer in use: every submission waits for its completion.
    for (VkBufferView v : views_) vkDestroyBufferView(ctx_.device(), v, nullptr);
    views_.assign(buffers.size(), VK_NULL_HANDLE);
    std::vector<VkDescriptorBufferInfo> infos(buffers.size());
    std::vector<VkWriteDescriptorSet> writes(buffers.size());
    for (size_t i = 0; i < buffers.size(); ++i) {
        infos[i] = {buffers[i]->handle(), 0, VK_WHOLE_SIZE};
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = set_;
        writes[i].dstBinding = uint32_t(i);
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = types_[i];
        writes[i].pBufferInfo = &infos[i];
        if (types_[i] == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER) {
            const VkDeviceSize texel = 16; // RGBA32UI
            VkDeviceSize limit =
                VkDeviceSize(ctx_.properties().limits.maxTexelBufferElements) * texel;
            VkBufferViewCreateInfo vi{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
            vi.buffer = buffers[i]->handle();
            vi.format = VK_FORMAT_R32G32B32A32_UINT;
            vi.range = std::min(buffers[i]->size(), limit) / texel * texel;
            check(vkCreateBufferView(ctx_.device(), &vi, nullptr, &views_[i]),
                  "vkCreateBufferView");
            writes[i].pBufferInfo = nullptr;
            writes[i].pTexelBufferView = &views_[i];
        }
    }
    vkUpdateDescriptorSets(ctx_.device(), uint32_t(writes.size()), writes.data(), 0, nullptr);
}

void ComputePipeline::record_bind(VkCommandBuffer cmd, const void* push_constants) const {
    full_barrier(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
    if (push_constant_bytes_)
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_bytes_,
                           push_constants);
}

void ComputePipeline::record_dispatch(VkCommandBuffer cmd, uint32_t gx, uint32_t gy, uint32_t gz,
                                      const void* push_constants) const {
    const auto& limits = ctx_.properties().limits;
    if (gx > limits.maxComputeWorkGroupCount[0] || gy > limits.maxComputeWorkGroupCount[1] ||
        gz > limits.maxComputeWorkGroupCount[2])
        throw std::logic_error(std::string(name_) + ": dispatch exceeds the device's group limits");
    record_bind(cmd, push_constants);
    vkCmdDispatch(cmd, gx, gy, gz);
    full_barrier(cmd);
}

void ComputePipeline::record_dispatch_indirect(VkCommandBuffer cmd, const Buffer& args,
                                               VkDeviceSize offset,
                                               const void* push_constants) const {
    record_bind(cmd, push_constants);
    vkCmdDispatchIndirect(cmd, args.handle(), offset);
    full_barrier(cmd);
}

uint32_t max_groups_per_dispatch(const Context& ctx) {
    return ctx.properties().limits.maxComputeWorkGroupCount[0];
}

} // namespace lantern::vk
