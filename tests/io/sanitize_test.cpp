#include "io/sanitize.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace lantern;

TEST_CASE("sanitize_nonfinite replaces NaN and Inf by 0 and counts them") {
    const float inf = std::numeric_limits<float>::infinity();
    const float tiny = std::numeric_limits<float>::denorm_min();
    const float big = std::numeric_limits<float>::max();
    std::vector<float> data = {1.0f, std::nanf(""), inf, -inf, -0.0f, tiny, big, -2.5f};
    CHECK(count_nonfinite(data) == 3);
    CHECK(sanitize_nonfinite(data) == 3);
    CHECK(data == std::vector<float>{1.0f, 0.0f, 0.0f, 0.0f, -0.0f, tiny, big, -2.5f});
    CHECK(std::signbit(data[4])); // finite values are left exactly as they were
    CHECK(sanitize_nonfinite(data) == 0);
    std::vector<float> empty;
    CHECK(sanitize_nonfinite(empty) == 0);
}
