// GPU timestamps around recorded work (kernel time, without transfers).
#pragma once

#include "vk/context.h"

namespace lantern::vk {

class GpuTimer {
  public:
    explicit GpuTimer(Context& ctx);
    ~GpuTimer();
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;

    bool supported() const { return supported_; }
    void record_begin(VkCommandBuffer cmd);
    void record_end(VkCommandBuffer cmd);
    // Milliseconds between the last begin and end, after the submission finished.
    double elapsed_ms() const;

  private:
    Context& ctx_;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    bool supported_ = false;
};

} // namespace lantern::vk
