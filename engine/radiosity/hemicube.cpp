#include "radiosity/hemicube.h"

#include "radiosity/mesh.h"
#include "shared/math/form_factor.h"

namespace lantern::radiosity {

std::vector<float> hemicube_delta_form_factors(uint32_t resolution) {
    uint32_t pixels = shader::hemicube_pixel_count(resolution);
    std::vector<float> delta(pixels);
    for (uint32_t p = 0; p < pixels; ++p) {
        glm::vec3 dir;
        shader::hemicube_pixel(p, resolution, dir, delta[p]);
    }
    return delta;
}

void hemicube_rows(const std::vector<uint32_t>& ids, uint32_t row_count, uint32_t resolution,
                   uint32_t n, std::vector<float>& out) {
    const std::vector<float> delta = hemicube_delta_form_factors(resolution);
    const uint32_t pixels = uint32_t(delta.size());
    out.assign(size_t(row_count) * n, 0.0f);
    for (uint32_t r = 0; r < row_count; ++r) {
        float* row = out.data() + size_t(r) * n;
        const uint32_t* seen = ids.data() + size_t(r) * pixels;
        for (uint32_t p = 0; p < pixels; ++p)
            if (seen[p] < n) row[seen[p]] += delta[p];
    }
}

void rows_to_columns(const std::vector<uint32_t>& ids,
                     const std::vector<shader::GpuElement>& elements, std::vector<float>& out) {
    const size_t n = elements.size();
    for (size_t r = 0; r < ids.size(); ++r) {
        const float a_i = elements[ids[r]].p0.w;
        for (size_t j = 0; j < n; ++j)
            out[r * n + j] *= a_i / elements[j].p0.w;
    }
}

} // namespace lantern::radiosity
