// Rendering helpers for the GPU-vs-Embree tests.
#pragma once

#include "core/render.h"
#include "io/image.h"
#include "scene/scene.h"
#include "shared/scene_data.h"

#include <vector>

namespace lantern::test {

Image render_gpu(const Scene& scene, uint32_t spp, uint32_t sample_offset = 0);
Image render_embree(const Scene& scene, uint32_t spp, uint32_t sample_offset = 0);

struct HitAgreement {
    size_t rays = 0;
    size_t same_prim = 0;      // both missed, or both hit the same primitive
    size_t hits = 0;           // rays that hit on both sides
    double max_rel_t_error = 0; // over rays that hit the same primitive
    double same_fraction() const { return rays ? double(same_prim) / double(rays) : 0.0; }
};

// Primary rays through pixel centres, traced on the GPU and by Embree.
HitAgreement compare_primary_hits(const Scene& scene);

} // namespace lantern::test
