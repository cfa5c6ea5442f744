// Device buffers with staging upload and read-back.
#pragma once

#include "vk/context.h"

#include <vector>

namespace lantern::vk {

class Buffer {
  public:
    Buffer() = default;
    // A storage buffer in device-local memory (host-visible fallback), usable as a transfer
    // source and destination. Sizes of 0 are rounded up to 16 bytes (Vulkan forbids 0).
    Buffer(Context& ctx, VkDeviceSize size, const char* label);
    ~Buffer();
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }

    void upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
    void download(void* data, VkDeviceSize bytes, VkDeviceSize offset = 0) const;
    void fill_zero();

    template <class T> void upload_vector(const std::vector<T>& v) {
        if (!v.empty()) upload(v.data(), v.size() * sizeof(T));
    }
    template <class T> std::vector<T> download_vector(size_t count) const {
        std::vector<T> v(count);
        if (count) download(v.data(), count * sizeof(T));
        return v;
    }

  private:
    void release();
    Context* ctx_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
};

// A buffer created and filled from a vector (at least one element's worth of space).
template <class T> Buffer make_buffer(Context& ctx, const std::vector<T>& v, const char* label) {
    Buffer b(ctx, v.empty() ? sizeof(T) : v.size() * sizeof(T), label);
    b.upload_vector(v);
    return b;
}

} // namespace lantern::vk
