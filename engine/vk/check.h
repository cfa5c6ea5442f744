// VkResult checking: failures become DeviceError with the call and the result's name.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

namespace lantern::vk {

const char* result_name(VkResult r);

// "1.5 MiB", "128 MiB", "12 bytes": sizes in messages a person reads.
std::string format_bytes(uint64_t bytes);

// Throws DeviceError("<what>: VK_ERROR_..." + a hint for device loss and memory errors).
void check(VkResult r, const char* what);

} // namespace lantern::vk
