// The images the renderers hand to the writers: a linear RGB film plus optional extra
// layers (albedo, normals, depth) that travel with it into the EXR.
#pragma once

#include "io/metadata.h"

#include <glm/vec3.hpp>

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lantern {

// Linear, scene-referred RGB. Kept as a plain aggregate so that renderers can fill `rgb`
// directly from a readback buffer without an extra copy.
struct Image {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgb; // 3 floats per pixel, row-major, row 0 = top

    size_t pixel_count() const { return size_t(width) * height; }

    glm::vec3 at(uint32_t x, uint32_t y) const {
        assert(x < width && y < height);
        const float* p = &rgb[(size_t(y) * width + x) * 3];
        return {p[0], p[1], p[2]};
    }

    void set(uint32_t x, uint32_t y, glm::vec3 value) {
        assert(x < width && y < height);
        float* p = &rgb[(size_t(y) * width + x) * 3];
        p[0] = value.x;
        p[1] = value.y;
        p[2] = value.z;
    }
};

// A width×height black image.
Image make_image(uint32_t width, uint32_t height);

// Throws std::invalid_argument unless rgb.size() == 3·width·height; `what` names the image
// in the message. Writers call it so that a mis-sized buffer never reaches a file.
void check_image(const Image& image, const std::string& what);

// Extra per-pixel data stored alongside the main RGB, same size as it.
struct ImageLayer {
    std::string name;                  // e.g. "albedo"; "" for top-level channels like "Z"
    std::vector<std::string> channels; // e.g. {"R","G","B"}, {"X","Y","Z"} or {"Z"}
    std::vector<float> data;           // interleaved, channels.size() floats per pixel
};

} // namespace lantern
