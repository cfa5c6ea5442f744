#include "io/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lantern {

ImageDiff compare_images(const Image& a, const Image& b) {
    check_image(a, "compared image");
    check_image(b, "reference image");
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("cannot compare a " + std::to_string(a.width) + "x" +
                                    std::to_string(a.height) + " image with a " +
                                    std::to_string(b.width) + "x" + std::to_string(b.height) +
                                    " reference");
    }
    ImageDiff diff;
    diff.pixels = a.pixel_count();
    if (diff.pixels == 0) return diff;

    double sum_sq = 0.0, sum_rel = 0.0, sum_a = 0.0, sum_b = 0.0, max_abs = 0.0;
    bool saw_nan = false;
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        const double va = a.rgb[i], vb = b.rgb[i];
        const double d = va - vb;
        sum_sq += d * d;
        sum_rel += d * d / (vb * vb + 1e-2);
        sum_a += va;
        sum_b += vb;
        // std::max would drop a NaN depending on argument order.
        if (std::isnan(d)) saw_nan = true;
        else max_abs = std::max(max_abs, std::abs(d));
    }
    const double n = double(a.rgb.size());
    diff.rmse = std::sqrt(sum_sq / n);
    diff.relative_mse = sum_rel / n;
    diff.max_abs_error = saw_nan ? std::numeric_limits<double>::quiet_NaN() : max_abs;
    diff.mean_a = sum_a / n;
    diff.mean_b = sum_b / n;
    return diff;
}

glm::dvec3 mean_rgb(const Image& image) {
    check_image(image, "image");
    glm::dvec3 sum(0.0);
    const size_t pixels = image.pixel_count();
    if (pixels == 0) return sum;
    for (size_t i = 0; i < pixels; ++i) {
        sum += glm::dvec3(image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]);
    }
    return sum / double(pixels);
}

} // namespace lantern
