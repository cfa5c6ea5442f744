#include "film/ao_frame.h"

#include "io/aov.h"

#include <cmath>
#include <stdexcept>

namespace lantern {

double ao_mean(const AoFrame& f) {
    double sum = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < f.ao.size(); ++i)
        if (f.hit[i]) {
            sum += f.ao[i];
            n++;
        }
    return n ? sum / double(n) : 1.0;
}

double ao_mean_abs_error(const AoFrame& a, const AoFrame& b) {
    if (a.width != b.width || a.height != b.height || a.ao.size() != b.ao.size())
        throw std::invalid_argument("ao_mean_abs_error: the AO frames differ in size");
    double sum = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < a.ao.size(); ++i)
        if (a.hit[i] && b.hit[i]) {
            sum += std::abs(double(a.ao[i]) - double(b.ao[i]));
            n++;
        }
    return n ? sum / double(n) : 0.0;
}

void ao_render_output(const AoFrame& f, PixelRect window, Image& beauty,
                      std::vector<ImageLayer>& layers) {
    beauty = make_image(window.width, window.height);
    ImageLayer layer = make_aov_layer(Aov::ao, window.pixel_count());
    for (uint32_t y = 0; y < window.height; ++y)
        for (uint32_t x = 0; x < window.width; ++x) {
            float v = f.ao[size_t(window.y + y) * f.width + window.x + x];
            beauty.set(x, y, glm::vec3(v));
            layer.data[size_t(y) * window.width + x] = v;
        }
    layers.push_back(std::move(layer));
}

} // namespace lantern
