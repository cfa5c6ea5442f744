#include "gpu_support.h"

#include "core/error.h"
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
