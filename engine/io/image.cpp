#include "io/image.h"

#include <stdexcept>

namespace lantern {

Image make_image(uint32_t width, uint32_t height) {
    Image image;
    image.width = width;
    image.height = height;
    image.rgb.assign(image.pixel_count() * 3, 0.0f);
    return image;
}

void check_image(const Image& image, const std::string& what) {
    if (image.rgb.size() != image.pixel_count() * 3) {
        throw std::invalid_argument(what + ": " + std::to_string(image.width) + "x" +
                                    std::to_string(image.height) + " image holds " +
                                    std::to_string(image.rgb.size()) + " floats, expected " +
                                    std::to_string(image.pixel_count() * 3));
    }
}

} // namespace lantern
