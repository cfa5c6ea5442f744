#include "experiments/photon_kdtree.h"

#include <algorithm>
#include <numeric>

namespace lantern::cpu {

PhotonKdTree::PhotonKdTree(const std::vector<shader::GpuPhoton>& photons)
    : photons_(photons), index_(photons.size()), axis_(photons.size(), 0) {
    std::iota(index_.begin(), index_.end(), 0u);
    build(0, uint32_t(index_.size()));
}

void PhotonKdTree::build(uint32_t begin, uint32_t end) {
    // Iterative over an explicit stack: a million photons make a tree about 20 deep, but
    // recursion depth is not worth the risk in a reference structure.
    struct Range {
        uint32_t begin, end;
    };
    std::vector<Range> stack{{begin, end}};
    while (!stack.empty()) {
        Range r = stack.back();
        stack.pop_back();
        if (r.end - r.begin < 2) continue;
        glm::vec3 lo(photons_[index_[r.begin]].position), hi = lo;
        for (uint32_t i = r.begin; i < r.end; ++i) {
            lo = glm::min(lo, glm::vec3(photons_[index_[i]].position));
            hi = glm::max(hi, glm::vec3(photons_[index_[i]].position));
        }
        const glm::vec3 ext = hi - lo;
        const int a = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
        const uint32_t mid = r.begin + (r.end - r.begin) / 2;
        std::nth_element(index_.begin() + r.begin, index_.begin() + mid, index_.begin() + r.end,
                         [&](uint32_t x, uint32_t y) {
                             return photons_[x].position[a] < photons_[y].position[a];
                         });
        axis_[mid] = uint8_t(a);
        stack.push_back({r.begin, mid});
        stack.push_back({mid + 1, r.end});
    }
}

} // namespace lantern::cpu
