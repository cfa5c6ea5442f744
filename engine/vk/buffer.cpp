#include "vk/buffer.h"

#include "core/error.h"
#include "vk/check.h"

#include <cstring>
#include <string>

namespace lantern::vk {

namespace {

struct RawBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
};

RawBuffer create_raw(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                     VkMemoryPropertyFlags wanted, VkMemoryPropertyFlags fallback,
                     const char* label) {
    RawBuffer raw;
    VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bi.size = size;
    bi.usage = usage;
    bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    check(vkCreateBuffer(ctx.device(), &bi, nullptr, &raw.buffer), "vkCreateBuffer");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device(), raw.buffer, &req);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = ctx.find_memory_type(req.memoryTypeBits, wanted, fallback);
    VkResult r = ctx.take_injected_fault(InjectedFault::out_of_device_memory);
    if (r == VK_SUCCESS) r = vkAllocateMemory(ctx.device(), &ai, nullptr, &raw.memory);
    if (r != VK_SUCCESS) {
        vkDestroyBuffer(ctx.device(), raw.buffer, nullptr);
        throw DeviceError("allocating " + std::to_string(size) + " bytes (" +
                          format_bytes(size) + ") for " + label + " failed: " + result_name(r) +
                          " (the scene or image does not fit in the device's memory; a smaller "
                          "--res or scene may)");
    }
    check(vkBindBufferMemory(ctx.device(), raw.buffer, raw.memory, 0), "vkBindBufferMemory");
    return raw;
}

void destroy_raw(Context& ctx, RawBuffer& raw) {
    if (raw.buffer) vkDestroyBuffer(ctx.device(), raw.buffer, nullptr);
    if (raw.memory) vkFreeMemory(ctx.device(), raw.memory, nullptr);
    raw = RawBuffer{};
}

// A host-visible buffer for one transfer, freed when it goes out of scope.
struct Staging {
    Context& ctx;
    RawBuffer raw;
    void* mapped = nullptr;
    Staging(Context& c, VkDeviceSize size) : ctx(c) {
        raw = create_raw(c, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
                             VK_MEMORY_PROPERTY_HOST_CACHED_BIT,
                         VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                         "a staging buffer");
        check(vkMapMemory(c.device(), raw.memory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory");
    }
    ~Staging() {
        vkUnmapMemory(ctx.device(), raw.memory);
        destroy_raw(ctx, raw);
    }
};

void check_range(VkDeviceSize offset, VkDeviceSize bytes, VkDeviceSize size) {
    if (offset + bytes > size)
        throw std::out_of_range("buffer transfer of " + std::to_string(bytes) + " bytes at " +
                                std::to_string(offset) + " exceeds its size " + std::to_string(size));
}

} // namespace

Buffer::Buffer(Context& ctx, VkDeviceSize size, const char* label) : ctx_(&ctx) {
    size_ = size == 0 ? 16 : size;
    VkDeviceSize limit = ctx.properties().limits.maxStorageBufferRange;
    if (size_ > limit)
        throw DeviceError(std::string(label) + " needs " + std::to_string(size_) + " bytes (" +
                          format_bytes(size_) + "), beyond this device's storage-buffer limit "
                          "(maxStorageBufferRange) of " + std::to_string(limit) + " bytes (" +
                          format_bytes(limit) + "); a smaller --res or scene fits");
    RawBuffer raw = create_raw(ctx, size_,
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                   VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT |
                                   VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
                               VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, label);
    buffer_ = raw.buffer;
    memory_ = raw.memory;
}

Buffer::~Buffer() { release(); }

void Buffer::release() {
    if (ctx_) {
        RawBuffer raw{buffer_, memory_};
        destroy_raw(*ctx_, raw);
    }
    buffer_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
}

Buffer::Buffer(Buffer&& o) noexcept
    : ctx_(o.ctx_), buffer_(o.buffer_), memory_(o.memory_), size_(o.size_) {
    o.buffer_ = VK_NULL_HANDLE;
    o.memory_ = VK_NULL_HANDLE;
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
    if (this != &o) {
        release();
        ctx_ = o.ctx_;
        buffer_ = o.buffer_;
        memory_ = o.memory_;
        size_ = o.size_;
        o.buffer_ = VK_NULL_HANDLE;
        o.memory_ = VK_NULL_HANDLE;
    }
    return *this;
}

void Buffer::upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
    check_range(offset, bytes, size_);
    Staging staging(*ctx_, bytes);
    std::memcpy(staging.mapped, data, bytes);
    ctx_->submit_and_wait([&](VkCommandBuffer cmd) {
        VkBufferCopy copy{0, offset, bytes};
        vkCmdCopyBuffer(cmd, staging.raw.buffer, buffer_, 1, &copy);
    });
}

void Buffer::download(void* data, VkDeviceSize bytes, VkDeviceSize offset) const {
    check_range(offset, bytes, size_);
    Staging staging(*ctx_, bytes);
    ctx_->submit_and_wait([&](VkCommandBuffer cmd) {
        VkBufferCopy copy{offset, 0, bytes};
        vkCmdCopyBuffer(cmd, buffer_, staging.raw.buffer, 1, &copy);
    });
    std::memcpy(data, staging.mapped, bytes);
}

void Buffer::fill_zero() {
    ctx_->submit_and_wait(
        [&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, buffer_, 0, VK_WHOLE_SIZE, 0); });
}

} // namespace lantern::vk
