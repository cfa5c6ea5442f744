#include "io/sanitize.h"

#include <cmath>

namespace lantern {

size_t sanitize_nonfinite(std::vector<float>& data) {
    size_t replaced = 0;
    for (float& v : data) {
        if (!std::isfinite(v)) {
            v = 0.0f;
            ++replaced;
        }
    }
    return replaced;
}

size_t count_nonfinite(const std::vector<float>& data) {
    size_t count = 0;
    for (float v : data) count += std::isfinite(v) ? 0 : 1;
    return count;
}

} // namespace lantern
