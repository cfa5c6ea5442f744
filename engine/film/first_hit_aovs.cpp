#include "film/first_hit_aovs.h"

#include "io/aov.h"

#include <glm/glm.hpp>

namespace lantern {

std::vector<ImageLayer> first_hit_aov_layers(const std::vector<glm::vec4>& radiance_sums,
                                             const std::vector<glm::vec4>& aov_sums,
                                             bool sdf_steps) {
    const size_t n = radiance_sums.size();
    ImageLayer albedo = make_aov_layer(Aov::albedo, n);
    ImageLayer normal = make_aov_layer(Aov::normal, n);
    ImageLayer depth = make_aov_layer(Aov::depth, n);
    ImageLayer steps = make_aov_layer(Aov::steps, sdf_steps ? n : 0);
    for (size_t i = 0; i < n; ++i) {
        float count = radiance_sums[i].w;
        if (!(count > 0.0f)) continue;
        glm::vec3 a = glm::vec3(aov_sums[2 * i]) / count;
        glm::vec3 nrm = glm::vec3(aov_sums[2 * i + 1]);
        float len = glm::length(nrm);
        if (len > 0.0f) nrm /= len; // the mean direction
        for (int c = 0; c < 3; ++c) {
            albedo.data[3 * i + c] = a[c];
            normal.data[3 * i + c] = nrm[c];
        }
        depth.data[i] = aov_sums[2 * i + 1].w / count;
        if (sdf_steps) steps.data[i] = aov_sums[2 * i].w / count;
    }
    if (sdf_steps) return {albedo, normal, depth, steps};
    return {albedo, normal, depth};
}

} // namespace lantern
