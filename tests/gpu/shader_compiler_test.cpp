// Load-time kernel compilation (vk/shader_compiler.h): the same SPIR-V as the build, files
// replaced by the caller, errors that name the file, the caches, and a kernel that runs.
#include "gpu_support.h"
#include "support.h"

#include "vk/buffer.h"
#include "vk/pipeline.h"
#include "vk/shader_compiler.h"

#include "shaders/pathtrace.spv.h"
#include "shaders/trace_rays_bvh8q.spv.h"

#include <cstdlib>
#include <filesystem>

using namespace lantern;

namespace {

std::vector<uint32_t> words_of(const uint32_t* spirv, size_t bytes) {
    return std::vector<uint32_t>(spirv, spirv + bytes / sizeof(uint32_t));
}

const char* scale_kernel = R"(#version 460
#extension GL_GOOGLE_include_directive : require
#include "test/scale_factor.glsl"
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Values { float values[]; };
layout(push_constant) uniform Push { uint count; } push;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < push.count) values[i] = scale(values[i]);
}
)";

} // namespace

TEST_CASE("a kernel compiled at load time is the kernel compiled at build time",
          "[shader_compiler]") {
    CHECK(vk::compile_kernel("kernels/pathtrace.comp") ==
          words_of(lantern_spv_pathtrace, sizeof(lantern_spv_pathtrace)));
    CHECK(vk::compile_kernel("kernels/trace_rays_bvh8q.comp") ==
          words_of(lantern_spv_trace_rays_bvh8q, sizeof(lantern_spv_trace_rays_bvh8q)));
}

TEST_CASE("replaced and added files take part, and errors name the file", "[shader_compiler]") {
    std::vector<uint32_t> a = vk::compile_kernel(
        "test/scale.comp", {{"test/scale.comp", scale_kernel},
                            {"test/scale_factor.glsl", "float scale(float x) { return 2.0 * x; }"}});
    std::vector<uint32_t> b = vk::compile_kernel(
        "test/scale.comp", {{"test/scale.comp", scale_kernel},
                            {"test/scale_factor.glsl", "float scale(float x) { return 3.0 * x; }"}});
    CHECK(!a.empty());
    CHECK(a != b);
    try {
        vk::compile_kernel("test/scale.comp",
                           {{"test/scale.comp", scale_kernel},
                            {"test/scale_factor.glsl", "float scale(float x) { return x * ; }"}});
        FAIL("a syntax error compiled");
    } catch (const std::runtime_error& e) {
        std::string what = e.what();
        INFO(what);
        CHECK(what.find("test/scale_factor.glsl") != std::string::npos);
    }
    CHECK_THROWS_AS(vk::compile_kernel("kernels/no_such_kernel.comp"), std::runtime_error);
    // A missing include is an error, not an empty file.
    CHECK_THROWS_AS(vk::compile_kernel("test/scale.comp", {{"test/scale.comp", scale_kernel}}),
                    std::runtime_error);
}

TEST_CASE("compiled kernels are cached in memory and on disk", "[shader_compiler]") {
    std::string dir = test::temp_dir("shader_cache");
    setenv("LANTERN_SHADER_CACHE", dir.c_str(), 1);
    std::vector<vk::ShaderFile> files = {
        {"test/scale.comp", scale_kernel},
        {"test/scale_factor.glsl", "float scale(float x) { return x + 0.25; }"}};
    vk::ShaderCompilerStats before = vk::shader_compiler_stats();
    std::vector<uint32_t> first = vk::compile_kernel("test/scale.comp", files);
    std::vector<uint32_t> second = vk::compile_kernel("test/scale.comp", files);
    vk::ShaderCompilerStats after = vk::shader_compiler_stats();
    unsetenv("LANTERN_SHADER_CACHE");
    CHECK(first == second);
    CHECK(after.compiled + after.disk_hits == before.compiled + before.disk_hits + 1);
    CHECK(after.memory_hits == before.memory_hits + 1);
    size_t cached = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        CHECK(entry.path().extension() == ".spv");
        CHECK(entry.file_size() == first.size() * sizeof(uint32_t));
        ++cached;
    }
    CHECK(cached == 1);
}

TEST_CASE("a kernel compiled at load time runs", "[shader_compiler]") {
    vk::Context& ctx = test::gpu_context();
    std::vector<uint32_t> spirv = vk::compile_kernel(
        "test/scale.comp", {{"test/scale.comp", scale_kernel},
                            {"test/scale_factor.glsl", "float scale(float x) { return x * x - 1.0; }"}});
    const uint32_t count = 1000;
    std::vector<float> values(count);
    for (uint32_t i = 0; i < count; ++i) values[i] = 0.01f * float(i);
    vk::Buffer buffer(ctx, count * sizeof(float), "values");
    buffer.upload_vector(values);
    vk::ComputePipeline pipeline(ctx, spirv.data(), spirv.size() * sizeof(uint32_t), 1,
                                 sizeof(uint32_t), "scale");
    pipeline.bind({&buffer});
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        pipeline.record_dispatch(cmd, (count + 63) / 64, 1, 1, &count);
    });
    std::vector<float> out = buffer.download_vector<float>(count);
    for (uint32_t i = 0; i < count; i += 37) CHECK(out[i] == Approx(values[i] * values[i] - 1.0f));
    CHECK_NO_VALIDATION_MESSAGES();
}
