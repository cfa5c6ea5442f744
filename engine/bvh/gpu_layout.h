// Conversion of the canonical BVH to GPU node formats (tagged by BvhLayout), with the
// primitives reordered into leaf order.
#pragma once

#include "bvh/bvh.h"
#include "shared/bvh_node.h"
#include "shared/scene_data.h"

#include <string>
#include <vector>

namespace lantern {

enum class BvhLayout { bvh2 };

const char* layout_name(BvhLayout layout);

std::vector<Aabb> primitive_bounds(const std::vector<shader::GpuPrimitive>& prims);

struct GpuBvh {
    BvhLayout layout = BvhLayout::bvh2;
    std::vector<shader::GpuBvhNode> nodes;
    std::vector<shader::GpuPrimitive> primitives; // in leaf order
};

GpuBvh make_gpu_bvh2(const Bvh& bvh, const std::vector<shader::GpuPrimitive>& prims);

} // namespace lantern
