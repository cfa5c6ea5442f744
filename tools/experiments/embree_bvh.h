// Embree's own BVH builders (rtcBuildBVH) run over our primitive boxes and returned as a
// canonical Bvh, so that our builder's trees can be compared with Embree's on the same
// SAH metric (bvh_sah_cost) and even traversed by our GPU layouts.
#pragma once

#include "bvh/bvh.h"
#include "shared/data/scene_data.h"

#include <vector>

namespace lantern::cpu {

struct EmbreeBvhOptions {
    bool high_quality = true; // RTC_BUILD_QUALITY_HIGH with spatial splits, else MEDIUM
    uint32_t max_leaf_size = 4;
    float traversal_cost = 1.0f;
    float intersection_cost = 1.0f;
};

// A binary BVH by Embree's builder. With spatial splits a primitive may appear in more than
// one leaf, so prim_order can be longer than `prims`.
Bvh build_embree_bvh(const std::vector<shader::GpuPrimitive>& prims,
                     const EmbreeBvhOptions& options = {});

} // namespace lantern::cpu
