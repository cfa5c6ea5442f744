#include "film/accumulation.h"

#include <glm/glm.hpp>

namespace lantern {

Image image_from_sums(const glm::vec4* first, size_t row_stride, uint32_t width, uint32_t height) {
    Image image = make_image(width, height);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            glm::vec4 s = first[size_t(y) * row_stride + x];
            image.set(x, y, s.w > 0.0f ? glm::vec3(s) / s.w : glm::vec3(0.0f));
        }
    return image;
}

} // namespace lantern
