#include "render/environment_cdf.h"

#include "shared/math/constants.h"

#include <cmath>
#include <stdexcept>

namespace lantern {

void build_environment_cdf(FlatScene& flat, uint32_t texture_id) {
    if (texture_id >= flat.textures.size()) throw std::out_of_range("environment texture id");
    const shader::GpuTexture& t = flat.textures[texture_id];
    const uint32_t first = glm::floatBitsToUint(t.info.y);
    const uint32_t w = glm::floatBitsToUint(t.info.z);
    const uint32_t h = glm::floatBitsToUint(t.info.w);
    std::vector<float>& cdf = flat.env_cdf;
    cdf.assign(size_t(h + 1) + size_t(h) * (w + 1) + 2, 0.0f);
    // The radiance is interpolated bilinearly, so it can be positive in a black texel next
    // to a bright one: every texel's density gets a floor of 1 % of the mean luminance, so
    // that photon emission (which has no other strategy) misses none of it.
    double mean_luminance = 0.0;
    for (size_t i = 0; i < size_t(w) * h; ++i)
        mean_luminance += shader::luminance(glm::vec3(flat.texels[first + i]));
    mean_luminance /= double(w) * h;
    const float floor_luminance = float(0.01 * mean_luminance);
    std::vector<double> row_sum(h, 0.0);
    double total = 0.0;
    for (uint32_t y = 0; y < h; ++y) {
        double sin_theta = std::sin((y + 0.5) / h * M_PI);
        size_t row = size_t(h + 1) + size_t(y) * (w + 1);
        double acc = 0.0;
        for (uint32_t x = 0; x < w; ++x) {
            acc += (shader::luminance(glm::vec3(flat.texels[first + size_t(y) * w + x])) +
                    floor_luminance) *
                   sin_theta;
            cdf[row + x + 1] = float(acc);
        }
        row_sum[y] = acc;
        total += acc;
        for (uint32_t x = 1; x <= w; ++x)
            cdf[row + x] = acc > 0.0 ? float(cdf[row + x] / acc) : float(x) / w;
        cdf[row + w] = 1.0f;
    }
    double acc = 0.0;
    for (uint32_t y = 0; y < h; ++y) {
        acc += row_sum[y];
        cdf[y + 1] = total > 0.0 ? float(acc / total) : float(y + 1) / h;
    }
    cdf[h] = 1.0f;
    cdf[cdf.size() - 2] = float(total / (double(w) * h));
    cdf.back() = floor_luminance;
    flat.env_cdf_width = w;
    flat.env_cdf_height = h;
}

} // namespace lantern
