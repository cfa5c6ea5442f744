// The pass loop both backends share: sample ranges, cancellation and the time limit.
#include "core/error.h"
#include "core/render.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

using namespace lantern;

TEST_CASE("passes cover the sample range in order, from the sample offset") {
    RenderOptions o;
    o.spp = 10;
    o.sample_offset = 100;
    o.samples_per_pass = 4;
    std::vector<std::pair<uint32_t, uint32_t>> seen;
    std::vector<uint32_t> progress;
    o.progress = [&](uint32_t done, uint32_t total) {
        CHECK(total == 10);
        progress.push_back(done);
    };
    RenderStats s;
    run_passes(
        o, 64, 64,
        [&](uint32_t begin, uint32_t count, uint32_t index) {
            CHECK(index == seen.size());
            seen.push_back({begin, count});
        },
        s);
    CHECK(seen == std::vector<std::pair<uint32_t, uint32_t>>{{100, 4}, {104, 4}, {108, 2}});
    CHECK(progress == std::vector<uint32_t>{4, 8, 10});
    CHECK(s.samples_per_pixel == 10);
    CHECK(s.passes == 3);
    CHECK(s.samples_per_pass == 4);
    CHECK_FALSE(s.cancelled);
    CHECK_FALSE(s.timed_out);
}

TEST_CASE("the default plan bounds the path samples of a pass by the budget") {
    RenderOptions o;
    o.spp = 1000;
    o.dispatch_budget = 1 << 16;
    RenderStats s;
    run_passes(
        o, 128, 128, [](uint32_t, uint32_t, uint32_t) {}, s);
    CHECK(s.samples_per_pass == 4); // 65536 / (128·128)
    CHECK(s.passes == 250);
    // Big frames are tiled: the budget applies to one tile of kTileSize².
    CHECK(samples_per_pass(4096, 4096, 1000, uint64_t(kTileSize) * kTileSize * 3) == 3);
}

TEST_CASE("cancelling stops after the current pass") {
    std::atomic<bool> cancel{false};
    RenderOptions o;
    o.spp = 100;
    o.samples_per_pass = 1;
    o.cancel = &cancel;
    RenderStats s;
    run_passes(
        o, 8, 8,
        [&](uint32_t, uint32_t, uint32_t index) {
            if (index == 4) cancel = true;
        },
        s);
    CHECK(s.samples_per_pixel == 5);
    CHECK(s.cancelled);
}

TEST_CASE("the time limit ends the render before a pass that would overrun it") {
    RenderOptions o;
    o.spp = 1000;
    o.samples_per_pass = 1;
    o.time_limit_s = 0.25;
    RenderStats s;
    auto t0 = std::chrono::steady_clock::now();
    run_passes(
        o, 8, 8,
        [](uint32_t, uint32_t, uint32_t) {
            std::this_thread::sleep_for(std::chrono::milliseconds(40));
        },
        s);
    double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(s.timed_out);
    CHECK(s.samples_per_pixel >= 2);
    CHECK(s.samples_per_pixel <= 6);
    CHECK(elapsed <= 0.25 + 0.1);
    // At least one pass runs, however short the limit.
    o.time_limit_s = 1e-9;
    RenderStats one;
    run_passes(
        o, 8, 8, [](uint32_t, uint32_t, uint32_t) {}, one);
    CHECK(one.samples_per_pixel == 1);
}

TEST_CASE("a crop must lie inside the frame") {
    RenderOptions o;
    CHECK(resolve_crop(o, 10, 5) == PixelRect{0, 0, 10, 5});
    o.crop = PixelRect{2, 1, 8, 4};
    CHECK(resolve_crop(o, 10, 5) == o.crop);
    o.crop = PixelRect{3, 1, 8, 4};
    CHECK_THROWS_AS(resolve_crop(o, 10, 5), InputError);
}

TEST_CASE("with a time limit and no fixed pass size, passes grow from one sample to fit it") {
    RenderOptions o;
    o.spp = 100000;
    o.time_limit_s = 0.3;
    o.dispatch_budget = uint64_t(64) * 64 * 50; // planned: 50 samples per pass
    std::vector<uint32_t> counts;
    RenderStats s;
    auto t0 = std::chrono::steady_clock::now();
    run_passes(
        o, 64, 64,
        [&](uint32_t, uint32_t count, uint32_t) {
            counts.push_back(count);
            std::this_thread::sleep_for(std::chrono::milliseconds(2) * count);
        },
        s);
    double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    REQUIRE(counts.size() >= 2);
    CHECK(counts.front() == 1);
    CHECK(*std::max_element(counts.begin(), counts.end()) > 1);
    CHECK(*std::max_element(counts.begin(), counts.end()) <= 50);
    CHECK(s.timed_out);
    CHECK(elapsed <= 0.3 + 0.1);
    CHECK(elapsed >= 0.15);
}
