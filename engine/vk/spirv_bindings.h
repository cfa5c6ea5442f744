// The descriptor type of every binding of a compute kernel, read from its SPIR-V: a binding
// declared as a `usamplerBuffer`/`samplerBuffer` (a sampled image of dimension Buffer) is a
// uniform texel buffer, everything else a storage buffer. This lets ComputePipeline serve
// kernels that read a large read-only array through texel fetches (which CPU Vulkan
// drivers turn into vector gathers) without their host drivers having to say so.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lantern::vk {

std::vector<VkDescriptorType> binding_descriptor_types(const uint32_t* spirv, size_t spirv_bytes,
                                                       uint32_t binding_count);

} // namespace lantern::vk
