#include "core/render.h"

#include <algorithm>

namespace lantern {

uint32_t samples_per_pass(uint32_t width, uint32_t height, uint32_t spp, uint64_t budget) {
    uint64_t tile_pixels = uint64_t(std::min(width, kTileSize)) * std::min(height, kTileSize);
    return uint32_t(std::clamp<uint64_t>(budget / std::max<uint64_t>(tile_pixels, 1), 1,
                                         std::max(spp, 1u)));
}

} // namespace lantern
