#include "vk/spirv_bindings.h"

#include <unordered_map>

namespace lantern::vk {

namespace {

// The few SPIR-V opcodes and enumerants this needs (SPIR-V specification, 3.32 and 3.x).
constexpr uint32_t kOpTypeImage = 25;
constexpr uint32_t kOpTypeSampledImage = 27;
constexpr uint32_t kOpTypePointer = 32;
constexpr uint32_t kOpVariable = 59;
constexpr uint32_t kOpDecorate = 71;
constexpr uint32_t kDecorationBinding = 33;
constexpr uint32_t kDimBuffer = 5;
constexpr uint32_t kHeaderWords = 5;

} // namespace

std::vector<VkDescriptorType> binding_descriptor_types(const uint32_t* spirv, size_t spirv_bytes,
                                                       uint32_t binding_count) {
    std::vector<VkDescriptorType> types(binding_count, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    const size_t words = spirv_bytes / 4;
    std::unordered_map<uint32_t, uint32_t> binding_of; // variable id → binding
    std::unordered_map<uint32_t, uint32_t> pointee;    // pointer type id → pointee type id
    std::unordered_map<uint32_t, uint32_t> sampled_of; // sampled-image type id → image type
    std::unordered_map<uint32_t, bool> buffer_image;   // image type id → sampled buffer image
    std::unordered_map<uint32_t, uint32_t> type_of;    // variable id → pointer type id
    for (size_t i = kHeaderWords; i < words;) {
        uint32_t count = spirv[i] >> 16, op = spirv[i] & 0xffffu;
        if (count == 0 || i + count > words) break;
        const uint32_t* w = spirv + i;
        if (op == kOpDecorate && count >= 4 && w[2] == kDecorationBinding) binding_of[w[1]] = w[3];
        if (op == kOpTypePointer && count >= 4) pointee[w[1]] = w[3];
        if (op == kOpTypeSampledImage && count >= 3) sampled_of[w[1]] = w[2];
        if (op == kOpTypeImage && count >= 9) buffer_image[w[1]] = w[3] == kDimBuffer && w[7] == 1;
        if (op == kOpVariable && count >= 4) type_of[w[2]] = w[1];
        i += count;
    }
    for (const auto& [var, binding] : binding_of) {
        if (binding >= binding_count) continue;
        auto t = type_of.find(var);
        if (t == type_of.end()) continue;
        auto p = pointee.find(t->second);
        if (p == pointee.end()) continue;
        auto s = sampled_of.find(p->second);
        if (s == sampled_of.end()) continue;
        auto b = buffer_image.find(s->second);
        if (b != buffer_image.end() && b->second)
            types[binding] = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
    }
    return types;
}

} // namespace lantern::vk
