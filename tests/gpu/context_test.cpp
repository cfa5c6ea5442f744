#include "gpu_support.h"

#include "core/error.h"
#include "support.h"
#include "vk/buffer.h"

#include <cstdlib>

using namespace lantern;

TEST_CASE("a compute device is found and the validation layer is on") {
    vk::Context& ctx = test::gpu_context();
    CHECK(ctx.validation_enabled());
    CHECK_FALSE(ctx.info().name.empty());
    auto devices = vk::Context::list_devices();
    REQUIRE_FALSE(devices.empty());
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("buffers round-trip through staging") {
    vk::Context& ctx = test::gpu_context();
    std::vector<uint32_t> data(100000);
    for (size_t i = 0; i < data.size(); ++i) data[i] = uint32_t(i * 2654435761u);
    vk::Buffer b = vk::make_buffer(ctx, data, "test data");
    CHECK(b.download_vector<uint32_t>(data.size()) == data);
    b.fill_zero();
    CHECK(b.download_vector<uint32_t>(3) == std::vector<uint32_t>{0, 0, 0});
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("an unknown --device is a clear input error") {
    vk::ContextOptions o;
    o.device = "no-such-gpu-anywhere";
    try {
        vk::Context ctx(o);
        FAIL("expected an error");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Catch::Contains("no-such-gpu-anywhere"));
        CHECK_THAT(e.what(), Catch::Contains("available"));
    }
    o.device = "0";
    vk::Context by_index(o);
    CHECK(by_index.info().index == 0);
}

TEST_CASE("a --device gpu:K past the last GPU says how many there are") {
    std::vector<uint32_t> gpus;
    for (const vk::DeviceInfo& d : vk::Context::list_devices())
        if (d.has_compute && d.type != "cpu") gpus.push_back(d.index);
    vk::ContextOptions o;
    o.device = "gpu:" + std::to_string(gpus.size()); // one past the last GPU
    try {
        vk::Context ctx(o);
        FAIL("expected an error");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Catch::Contains(gpus.empty() ? "there is no GPU among the Vulkan devices"
                                                          : "GPUs among the Vulkan devices"));
    }
    o.device = "gpu:x";
    CHECK_THROWS_AS(vk::Context(o), InputError);
}

TEST_CASE("a --device gpu:0 is a GPU, not the CPU device") {
    bool any = false;
    for (const vk::DeviceInfo& d : vk::Context::list_devices())
        any = any || (d.has_compute && d.type != "cpu");
    if (!any) LANTERN_SKIP("no GPU here (lavapipe is a CPU device)");
    vk::ContextOptions o;
    o.device = "gpu:0";
    vk::Context first(o);
    CHECK(first.info().type != "cpu");
}
