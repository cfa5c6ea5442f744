// One Vulkan context per test process, with the Khronos validation layer on: any warning
// or error it reports fails the test that caused it.
#pragma once

#include "vk/context.h"

#include <catch2/catch.hpp>

namespace lantern::test {

vk::Context& gpu_context();

} // namespace lantern::test

#define CHECK_NO_VALIDATION_MESSAGES()                                                     \
    do {                                                                                   \
        auto messages_ = lantern::test::gpu_context().validation_messages();               \
        for (const auto& m_ : messages_) UNSCOPED_INFO("validation: " << m_);              \
        CHECK(messages_.empty());                                                          \
        lantern::test::gpu_context().clear_validation_messages();                          \
    } while (0)
