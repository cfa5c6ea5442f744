// A balanced kd-tree over a photon map (the notes' suggestion, after Jensen): the
// alternative to the hashed grid that `lantern bench` measures the grid against
// (docs/photon-mapping.md says why the grid was chosen). Built by median splits on the
// widest axis, stored implicitly: the median of index[begin, end) sits at its middle.
#pragma once

#include "shared/data/photon_data.h"

#include <vector>

namespace lantern::cpu {

class PhotonKdTree {
  public:
    explicit PhotonKdTree(const std::vector<shader::GpuPhoton>& photons);
    // Calls visit(photon index) for every photon closer than `radius` to p.
    template <class F> void within(glm::vec3 p, float radius, F&& visit) const;

  private:
    void build(uint32_t begin, uint32_t end);

    const std::vector<shader::GpuPhoton>& photons_;
    std::vector<uint32_t> index_;
    std::vector<uint8_t> axis_; // split axis of the node whose median is index_[i]
};

template <class F> void PhotonKdTree::within(glm::vec3 p, float radius, F&& visit) const {
    const float r2 = radius * radius;
    struct Range {
        uint32_t begin, end;
    };
    Range stack[64];
    int top = 0;
    stack[top++] = {0, uint32_t(index_.size())};
    while (top > 0) {
        Range r = stack[--top];
        if (r.begin >= r.end) continue;
        const uint32_t mid = r.begin + (r.end - r.begin) / 2;
        const glm::vec3 q(photons_[index_[mid]].position);
        const glm::vec3 d = q - p;
        if (glm::dot(d, d) < r2) visit(index_[mid]);
        const int a = axis_[mid];
        const float delta = p[a] - q[a];
        // the near side always; the far one when the sphere crosses the splitting plane
        const Range near = delta < 0.0f ? Range{r.begin, mid} : Range{mid + 1, r.end};
        const Range far = delta < 0.0f ? Range{mid + 1, r.end} : Range{r.begin, mid};
        if (delta * delta < r2) stack[top++] = far;
        stack[top++] = near;
    }
}

} // namespace lantern::cpu
