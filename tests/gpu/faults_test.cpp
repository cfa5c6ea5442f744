// GPU faults and limits at the driver level: crops, dispatch bounds, device loss, memory
// exhaustion (injected: neither can be caused on demand) and the storage-buffer range.
#include "gpu_support.h"
#include "support.h"

#include "core/error.h"
#include "cpu/path_tracer.h"
#include "gpu/path_tracer.h"
#include "scene/loader.h"
#include "vk/buffer.h"

using namespace lantern;

namespace {

Scene small_box(uint32_t w, uint32_t h) {
    Scene scene = builtin_cornell_box();
    scene.film.width = w;
    scene.film.height = h;
    return scene;
}

Image crop_of(const Image& full, PixelRect r) {
    Image out = make_image(r.width, r.height);
    for (uint32_t y = 0; y < r.height; ++y)
        for (uint32_t x = 0; x < r.width; ++x)
            out.set(x, y, full.at(r.x + x, r.y + y));
    return out;
}

} // namespace

TEST_CASE("a crop renders exactly the pixels of the full frame, on both backends") {
    Scene scene = small_box(40, 28);
    RenderOptions o;
    o.spp = 3;
    RenderOptions c = o;
    c.crop = PixelRect{9, 4, 17, 13};
    gpu::PreparedScene gpu_tracer_scene(test::gpu_context(), scene);
    gpu::PathTracer gpu_tracer(gpu_tracer_scene);
    RenderStats stats;
    Image gpu_crop = gpu_tracer.render(c, &stats);
    CHECK(stats.window == c.crop);
    CHECK(gpu_crop.width == 17);
    CHECK(gpu_crop.rgb == crop_of(gpu_tracer.render(o), c.crop).rgb);
    cpu::PreparedScene cpu_tracer_scene(scene);
    cpu::PathTracer cpu_tracer(cpu_tracer_scene);
    CHECK(cpu_tracer.render(c).rgb == crop_of(cpu_tracer.render(o), c.crop).rgb);
    c.crop = PixelRect{30, 0, 11, 1};
    CHECK_THROWS_AS(gpu_tracer.render(c), InputError);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("the pass plan is tuned per device and keeps every dispatch within its limits") {
    const vk::Context& ctx = test::gpu_context();
    const uint64_t budget = gpu::dispatch_budget_for(ctx);
    CHECK(budget >= kDefaultDispatchBudget);
    if (ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU)
        CHECK(budget == kDefaultDispatchBudget);
    // A tile is at most kTileSize² pixels, so a pass of budget / tile samples stays in budget.
    for (uint32_t side : {1u, 37u, 512u, 4000u}) {
        uint32_t per_pass = samples_per_pass(side, side, 1u << 20, budget);
        uint64_t tile = uint64_t(std::min(side, kTileSize)) * std::min(side, kTileSize);
        CHECK(per_pass >= 1);
        CHECK((per_pass == 1 || tile * per_pass <= budget));
    }
    CHECK(kTileSize / 8 <= ctx.properties().limits.maxComputeWorkGroupCount[0]);
    CHECK(kTileSize / 8 <= ctx.properties().limits.maxComputeWorkGroupCount[1]);
}

TEST_CASE("an injected device loss during a pass is a DeviceError naming the pass and sizes") {
    vk::Context& ctx = test::gpu_context();
    const Scene scene = small_box(24, 16);
    gpu::PreparedScene tracer_scene(ctx, scene);
    gpu::PathTracer tracer(tracer_scene);
    RenderOptions o;
    o.spp = 12;
    o.samples_per_pass = 2;
    // The accumulation buffers' clears are submissions too: skipping 4 lands in one of the
    // six passes.
    ctx.inject_fault(vk::InjectedFault::device_lost, 4);
    try {
        tracer.render(o);
        FAIL("expected a DeviceError");
    } catch (const DeviceError& e) {
        std::string m = e.what();
        CHECK_THAT(m, Catch::Contains("VK_ERROR_DEVICE_LOST"));
        CHECK_THAT(m, Catch::Contains("during pass"));
        CHECK_THAT(m, Catch::Contains("of 24x16 pixels"));
        CHECK_THAT(m, Catch::Contains("x 2 samples"));
    }
    // One-shot: the context works again afterwards.
    RenderStats s;
    tracer.render(o, &s);
    CHECK(s.samples_per_pixel == 12);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("an injected out-of-memory names the allocation and its size") {
    vk::Context& ctx = test::gpu_context();
    ctx.inject_fault(vk::InjectedFault::out_of_device_memory);
    try {
        vk::Buffer b(ctx, 4096, "the test buffer");
        FAIL("expected a DeviceError");
    } catch (const DeviceError& e) {
        CHECK_THAT(e.what(), Catch::Contains("allocating 4096 bytes"));
        CHECK_THAT(e.what(), Catch::Contains("the test buffer"));
        CHECK_THAT(e.what(), Catch::Contains("VK_ERROR_OUT_OF_DEVICE_MEMORY"));
    }
    vk::Buffer fine(ctx, 4096, "the next buffer");
    CHECK(fine.size() == 4096);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("a buffer beyond the storage-buffer range fails with both sizes, not a crash") {
    vk::Context& ctx = test::gpu_context();
    const uint64_t limit = ctx.properties().limits.maxStorageBufferRange;
    try {
        vk::Buffer b(ctx, limit + 16, "the oversized buffer");
        FAIL("expected a DeviceError");
    } catch (const DeviceError& e) {
        CHECK_THAT(e.what(), Catch::Contains(std::to_string(limit + 16) + " bytes"));
        CHECK_THAT(e.what(), Catch::Contains(std::to_string(limit) + " bytes"));
        CHECK_THAT(e.what(), Catch::Contains("storage-buffer limit"));
    }
    CHECK_NO_VALIDATION_MESSAGES();
}
