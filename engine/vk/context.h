// The thin Vulkan layer's root: instance, the chosen physical device, a logical device with
// one compute queue, a command pool, and (when asked) the Khronos validation layer with a
// debug-utils messenger that records every warning and error it reports.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace lantern::vk {

struct DeviceInfo {
    uint32_t index = 0;
    std::string name;
    std::string type; // "discrete", "integrated", "virtual", "cpu", "other"
    std::string driver;
    std::string api_version;
    bool has_compute = false;
};

// Failures a test can ask for, since a real device loss or exhaustion of device memory
// cannot be produced on demand (see Context::inject_fault).
enum class InjectedFault { none, device_lost, out_of_device_memory };

struct ContextOptions {
    // "" → $LANTERN_DEVICE → the best device (discrete > integrated > virtual > CPU).
    // A number picks by index (as listed by `lantern devices`), "gpu:K" the K-th GPU by
    // PCI address (CPU devices aside; the numbering of nvidia-smi and of the
    // CUDA_VISIBLE_DEVICES Slurm sets), other text by name substring.
    std::string device;
    // Enable the validation layer. Also enabled by LANTERN_VALIDATION=1.
    bool validation = false;
};

class Context {
  public:
    explicit Context(const ContextOptions& options = {});
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    // Every device the loader sees, without creating a logical device.
    static std::vector<DeviceInfo> list_devices();

    VkDevice device() const { return device_; }
    VkPhysicalDevice physical_device() const { return physical_; }
    VkQueue queue() const { return queue_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_; }
    const DeviceInfo& info() const { return info_; }
    // shaderBufferInt64Atomics is on (the device has it).
    bool int64_atomics() const { return int64_atomics_; }
    bool validation_enabled() const { return validation_; }

    // The pipeline cache every pipeline is created with: read at creation from
    // cache_directory("pipelines") (a file per device and driver), written back at
    // destruction when pipelines were added. Thread-safe (drivers synchronise the cache).
    VkPipelineCache pipeline_cache();

    uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags wanted,
                              VkMemoryPropertyFlags fallback) const;

    // Records commands into a fresh command buffer, submits them and waits.
    void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

    // Testing hook: after `skip` more submissions (device_lost) or memory allocations
    // (out_of_device_memory) succeed, the next one fails once with that VkResult, through
    // the same error path as a real failure. The environment variable
    // LANTERN_INJECT_FAULT=device-lost[:SKIP] or out-of-memory[:SKIP] sets it at creation,
    // so that the CLI's reporting can be tested end to end.
    void inject_fault(InjectedFault fault, uint32_t skip = 0);
    // The injected result for one operation of that kind, or VK_SUCCESS.
    VkResult take_injected_fault(InjectedFault kind);

    // Validation messages (warnings and errors) seen so far; info/verbose are ignored.
    std::vector<std::string> validation_messages() const;
    void clear_validation_messages();
    void add_validation_message(const std::string& message);

  private:
    void release();
    void open_pipeline_cache();
    void save_pipeline_cache();

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queue_family_ = 0;
    VkCommandPool command_pool_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    DeviceInfo info_;
    bool int64_atomics_ = false;
    VkPipelineCache pipeline_cache_ = VK_NULL_HANDLE;
    std::string pipeline_cache_file_; // "" when caching is off
    size_t pipeline_cache_size_ = 0;  // bytes read at creation
    std::atomic<uint32_t> pipelines_created_{0};
    bool validation_ = false;
    InjectedFault fault_ = InjectedFault::none;
    uint32_t fault_skip_ = 0;
    mutable std::mutex messages_mutex_;
    std::vector<std::string> messages_;
};

} // namespace lantern::vk
